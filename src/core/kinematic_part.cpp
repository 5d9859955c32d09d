#include "core/kinematic_part.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace spudsim {

LinearMotion::LinearMotion(Pose start, Vec3 velocity, double from, double until)
    : start_(start), velocity_(velocity), from_(from), until_(until) {
  if (!(from >= 0.0) || !(until >= from))
    throw std::invalid_argument("LinearMotion: expected 0 <= from <= until, got from " + std::to_string(from) +
                                " s, until " + std::to_string(until) + " s");
}

double LinearMotion::moving_time(double t) const { return std::clamp(t, from_, until_) - from_; }

Pose LinearMotion::pose_at(double t) const {
  Pose p = start_;
  p.position += velocity_ * moving_time(t);
  return p;
}

Twist LinearMotion::twist_at(double t) const {
  const bool moving = t >= from_ && t < until_;
  return Twist{moving ? velocity_ : Vec3::Zero(), Vec3::Zero(), pose_at(t).position};
}

RotatingMotion::RotatingMotion(Pose start, Vec3 pivot, Vec3 axis, double rate)
    : start_(start), pivot_(pivot), axis_(axis.normalized()), rate_(rate) {
  if (!(axis.norm() > 0.0)) throw std::invalid_argument("RotatingMotion: axis must be non-zero");
}

Pose RotatingMotion::pose_at(double t) const {
  const Quat turn(Eigen::AngleAxisd(rate_ * t, axis_));
  Pose p;
  p.position = pivot_ + turn * (start_.position - pivot_);
  p.orientation = (turn * start_.orientation).normalized();
  return p;
}

Twist RotatingMotion::twist_at(double) const { return Twist{Vec3::Zero(), rate_ * axis_, pivot_}; }

TriangleMesh make_box_mesh(const Vec3& lo, const Vec3& hi) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
  // Two triangles per face, counter-clockwise seen from outside.
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

TriangleMesh make_rectangle_mesh(double size_x, double size_y, int nx, int ny) {
  if (nx < 1 || ny < 1) throw std::invalid_argument("make_rectangle_mesh: nx and ny must be >= 1");
  TriangleMesh m;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i)
      m.vertices.emplace_back(size_x * (double(i) / nx - 0.5), size_y * (double(j) / ny - 0.5), 0.0);
  auto at = [nx](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return m;
}

TriangleMesh make_tube_mesh(double radius, double height, int segments) {
  if (!(radius > 0.0) || !(height > 0.0) || segments < 3)
    throw std::invalid_argument("make_tube_mesh: expected radius > 0, height > 0 and segments >= 3");
  TriangleMesh m;
  for (int k = 0; k < segments; ++k) {
    const double a = 2.0 * M_PI * k / segments;
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), 0.0);
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), height);
  }
  for (int k = 0; k < segments; ++k) {
    const int b0 = 2 * k, t0 = 2 * k + 1, b1 = 2 * ((k + 1) % segments), t1 = b1 + 1;
    m.triangles.push_back({b0, b1, t1});  // counter-clockwise seen from outside
    m.triangles.push_back({b0, t1, t0});
  }
  return m;
}

}  // namespace spudsim
