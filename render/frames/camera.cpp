#include "render/frames/camera.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "render/render_error.h"

namespace spudsim {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMargin = 1.06;  // the framed box fills 1/1.06 of the image's limiting dimension

// Unit vector from the target towards the eye for each preset.
Vec3 eye_direction(View view) {
  switch (view) {
    case View::kMain:
      return Vec3(0, -1, 0);
    case View::kSide:
      return Vec3(1, 0, 0);
    case View::kLeft:
      return Vec3(-0.5, -1.0, 0.6).normalized();
  }
  return Vec3(0, -1, 0);
}

// The camera's right, up and backward (towards the eye) unit vectors.
struct Basis {
  Vec3 right, up, back;
};
Basis basis(const Camera& c) {
  const Vec3 forward = (c.target - c.eye).normalized();
  const Vec3 right = forward.cross(c.up).normalized();
  return {right, right.cross(forward), -forward};
}

std::vector<Vec3> corners(const Eigen::AlignedBox3d& box) {
  std::vector<Vec3> out;
  for (int k = 0; k < 8; ++k) out.push_back(box.corner(Eigen::AlignedBox3d::CornerType(k)));
  return out;
}

Vec3 parse_vec3(const std::string& text, const std::string& field, const std::string& whole) {
  std::istringstream in(text);
  Vec3 v;
  char comma1 = 0, comma2 = 0;
  if (!(in >> v.x() >> comma1 >> v.y() >> comma2 >> v.z()) || comma1 != ',' || comma2 != ',' ||
      !(in >> std::ws).eof() || !v.allFinite())
    throw RenderError("--camera \"" + whole + "\": " + field + " expects x,y,z (m), got \"" + text + "\"");
  return v;
}

double parse_number(const std::string& text, const std::string& field, const std::string& whole) {
  std::istringstream in(text);
  double x = 0.0;
  if (!(in >> x) || !(in >> std::ws).eof() || !std::isfinite(x) || x <= 0.0)
    throw RenderError("--camera \"" + whole + "\": " + field + " expects a number > 0, got \"" + text + "\"");
  return x;
}

std::string trimmed(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  const auto b = s.find_last_not_of(" \t");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

}  // namespace

View parse_view(const std::string& word) {
  if (word == "main") return View::kMain;
  if (word == "side") return View::kSide;
  if (word == "left") return View::kLeft;
  throw RenderError("--view " + word + ": expected main, side or left");
}

Camera framed_camera(View view, const Eigen::AlignedBox3d& box, double aspect, bool orthographic) {
  Camera c;
  c.orthographic = orthographic;
  c.target = box.center();
  const Vec3 back = eye_direction(view);
  c.eye = c.target + back;  // provisional: fixes the basis; the distance follows
  const Basis b = basis(c);
  const double tan_v = std::tan(0.5 * c.fov * kPi / 180.0);
  const double tan_h = tan_v * aspect;
  double distance = 0.0, height = 0.0, radius = 0.0;
  for (const Vec3& p : corners(box)) {
    const Vec3 q = p - c.target;
    const double x = kMargin * std::abs(q.dot(b.right)), y = kMargin * std::abs(q.dot(b.up)), z = q.dot(b.back);
    // Perspective: a corner at (x, y) and height z towards the eye is in view when x <= (D - z) tan_h.
    distance = std::max({distance, z + x / tan_h, z + y / tan_v});
    height = std::max({height, 2.0 * y, 2.0 * x / aspect});
    radius = std::max(radius, q.norm());
  }
  c.ortho_height = std::max(height, 1e-6);
  c.eye = c.target + back * (orthographic ? 2.0 * radius + 1e-3 : std::max(distance, 1e-3));
  return c;
}

Camera parse_camera(const std::string& text) {
  Camera c;
  bool eye = false, target = false;
  std::istringstream fields(text);
  std::string field;
  while (std::getline(fields, field, ';')) {
    field = trimmed(field);
    if (field.empty()) continue;
    const auto eq = field.find('=');
    const std::string key = trimmed(field.substr(0, eq));
    const std::string value = eq == std::string::npos ? std::string() : trimmed(field.substr(eq + 1));
    if (key == "eye") {
      c.eye = parse_vec3(value, key, text);
      eye = true;
    } else if (key == "target") {
      c.target = parse_vec3(value, key, text);
      target = true;
    } else if (key == "up") {
      c.up = parse_vec3(value, key, text);
    } else if (key == "fov") {
      c.fov = parse_number(value, key, text);
      if (c.fov >= 179.0) throw RenderError("--camera \"" + text + "\": fov expects degrees below 179");
    } else if (key == "ortho") {
      c.orthographic = true;
      c.ortho_height = parse_number(value, key, text);
    } else {
      throw RenderError("--camera \"" + text + "\": unknown field \"" + key +
                        "\"; expected eye, target, up, fov or ortho");
    }
  }
  if (!eye || !target) throw RenderError("--camera \"" + text + "\": expected at least eye=x,y,z;target=x,y,z");
  const Vec3 forward = c.target - c.eye;
  if (forward.norm() < 1e-9) throw RenderError("--camera \"" + text + "\": eye and target coincide");
  if (forward.normalized().cross(c.up.normalized()).norm() < 1e-6)
    throw RenderError("--camera \"" + text + "\": up is parallel to the view direction");
  return c;
}

ClipRange clip_range(const Camera& camera, const Eigen::AlignedBox3d& box) {
  const Basis b = basis(camera);
  double lo = 1e300, hi = -1e300;
  for (const Vec3& p : corners(box)) {
    const double depth = (p - camera.eye).dot(-b.back);
    lo = std::min(lo, depth);
    hi = std::max(hi, depth);
  }
  ClipRange r;
  r.far = std::max(hi * 1.05, 1e-3);
  // Perspective needs near > 0; a near plane far below the scene wastes depth precision.
  r.near = camera.orthographic ? lo - 0.05 * std::abs(lo) - 1e-3 : std::max(0.95 * lo, 1e-3 * r.far);
  return r;
}

Mat4 view_matrix(const Camera& camera) {
  const Basis b = basis(camera);
  Mat4 m = Mat4::Identity();
  m.block<1, 3>(0, 0) = b.right.transpose();
  m.block<1, 3>(1, 0) = b.up.transpose();
  m.block<1, 3>(2, 0) = b.back.transpose();
  m.block<3, 1>(0, 3) = -m.block<3, 3>(0, 0) * camera.eye;
  return m;
}

Mat4 projection_matrix(const Camera& camera, double aspect, const ClipRange& clip) {
  const double n = clip.near, f = clip.far;
  Mat4 m = Mat4::Zero();
  if (camera.orthographic) {
    const double h = camera.ortho_height, w = h * aspect;
    m(0, 0) = 2.0 / w;
    m(1, 1) = 2.0 / h;
    m(2, 2) = -2.0 / (f - n);
    m(2, 3) = -(f + n) / (f - n);
    m(3, 3) = 1.0;
  } else {
    const double g = 1.0 / std::tan(0.5 * camera.fov * kPi / 180.0);
    m(0, 0) = g / aspect;
    m(1, 1) = g;
    m(2, 2) = (f + n) / (n - f);
    m(2, 3) = 2.0 * f * n / (n - f);
    m(3, 2) = -1.0;
  }
  return m;
}

double pixels_per_metre(const Camera& camera, int height, const Vec3& p) {
  if (camera.orthographic) return height / camera.ortho_height;
  const double depth = std::max((p - camera.eye).dot((camera.target - camera.eye).normalized()), 1e-9);
  return 0.5 * height / (std::tan(0.5 * camera.fov * kPi / 180.0) * depth);
}

Eigen::Vector2d project_to_pixel(const Camera& camera, const ClipRange& clip, int width, int height, const Vec3& p) {
  const Eigen::Vector4d c =
      projection_matrix(camera, double(width) / height, clip) * view_matrix(camera) * p.homogeneous();
  const double x = c.x() / c.w(), y = c.y() / c.w();  // normalised device coordinates, -1..1, y up
  return {0.5 * (x + 1.0) * width, 0.5 * (1.0 - y) * height};
}

}  // namespace spudsim
