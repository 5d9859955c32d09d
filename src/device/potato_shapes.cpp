#include "device/potato_shapes.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace spudsim {

// ---- the shapes and their dimensions ----
//
// The paper measured 500 seeds (mean L x W x T = 89.5 x 74 x 63 mm) and sorted them by the shape index
// f = L^2 / (W T) x 100 (Eq. 16) into round : oval : irregular = 238 : 233 : 29, citing Sang et al. (2008),
// Jia et al. (2011) and Gu et al. (2013) for the classes, but it gives neither the class limits nor each
// type's dimensions. Class limits used here: f <= 160 round, 160 < f <= 240 oval (long-oval), f > 240 long,
// the limits of the Chinese potato-planter literature that uses this index (recalled, not checked against
// those papers here: treat them as an assumption). The mean seed itself has f = 171.8, oval by those
// limits, which is consistent with a mix of near-half round and near-half oval seeds.
//
// Choice: the irregular seeds (5.8 %) are told apart by their outline, not by f, so they get the mean
// dimensions themselves (89.5 x 74 x 63 mm, f = 171.8); then the round and oval types must average to the
// mean too, weighted 238 : 233. The round type is picked near the middle of its class (f = 137, L/W 1.09,
// a typical round seed), and the oval type follows from the mean (rounded to 0.1 mm): f = 213.6, L/W 1.34,
// a typical oval seed. Mix-weighted mean: 89.518 x 74.015 x 63.020 mm (within 0.02 mm of the paper's).
PotatoDimensions paper_shape_dimensions(PotatoShape shape) {
  switch (shape) {
    case PotatoShape::kRound:
      // L 82, W 75.5, T 65 mm: f = 82^2 / (75.5 x 65) x 100 = 137.0 (round: f <= 160); 210.7 cm^3 as an
      // ellipsoid.
      return {0.082, 0.0755, 0.065};
    case PotatoShape::kOval:
      // L 97.2, W 72.5, T 61.0 mm = (500 x mean - 238 x round - 29 x irregular) / 233, rounded to 0.1 mm:
      // f = 213.6 (oval: 160 < f <= 240).
      return {0.0972, 0.0725, 0.0610};
    case PotatoShape::kIrregular:
      // L 89.5, W 74, T 63 mm: the paper's mean seed, f = 171.8 (see above: not a class of f).
      return {0.0895, 0.074, 0.063};
  }
  throw std::invalid_argument("paper_shape_dimensions: unknown potato shape");
}

ShapeIndexRange shape_index_class(PotatoShape shape) {
  switch (shape) {
    case PotatoShape::kRound:
      return {0.0, 160.0};
    case PotatoShape::kOval:
      return {160.0, 240.0};
    case PotatoShape::kIrregular:
      return {160.0, 240.0};  // where its (mean-seed) dimensions were chosen
  }
  throw std::invalid_argument("shape_index_class: unknown potato shape");
}

const char* potato_shape_name(PotatoShape shape) {
  switch (shape) {
    case PotatoShape::kRound:
      return "round";
    case PotatoShape::kOval:
      return "oval";
    case PotatoShape::kIrregular:
      return "irregular";
  }
  return "unknown";
}

double shape_index(const PotatoDimensions& d) { return d.length * d.length / (d.width * d.thickness) * 100.0; }

namespace {

// Egg shape of the oval type: the half-width at x = a t is scaled by (1 + kEggSkew t), so the +x end is
// the fuller one: the widest section sits at t = 0.144 (7.0 mm toward +x for L = 97.2 mm), and at
// t = +-0.7 the +x end is 1.35 times as wide as the -x end. The whole is then rescaled to its L x W x T box.
constexpr double kEggSkew = 0.15;

// Irregular type: the ellipsoid's radius is multiplied by 1 + sum_k A_k exp((u . d_k - 1) / s_k^2), u the
// unit direction of the mesh parameter (so each term is a smooth bump of angular width about s_k rad
// centred on d_k), then the whole is rescaled to its L x W x T box. A fixed, documented set: two knobs at
// the ends, a shoulder, and a flattened dent on one side.
struct Bump {
  double dx, dy, dz;  // direction (normalised on use)
  double amplitude;   // relative change of the radius at the bump's centre
  double width;       // rad
};
constexpr Bump kIrregularBumps[] = {
    {0.80, 0.50, 0.30, +0.12, 0.45},    // a knob on the +x end, up and to one side
    {-0.75, -0.30, 0.55, +0.09, 0.40},  // a smaller knob on the -x end
    {0.05, -0.85, -0.50, -0.08, 0.40},  // a flattened dent on the -y side
    {-0.20, 0.90, -0.40, +0.06, 0.50},  // a shoulder on the +y side
};

Vec3 unit_ellipsoid_point(PotatoShape shape, double theta, double phi) {
  const double t = std::cos(theta), s = std::sin(theta);
  const Vec3 u(t, s * std::cos(phi), s * std::sin(phi));
  switch (shape) {
    case PotatoShape::kRound:
      return u;
    case PotatoShape::kOval:
      return Vec3(u.x(), u.y() * (1.0 + kEggSkew * t), u.z() * (1.0 + kEggSkew * t));
    case PotatoShape::kIrregular: {
      double rho = 1.0;
      for (const Bump& b : kIrregularBumps) {
        const Vec3 d = Vec3(b.dx, b.dy, b.dz).normalized();
        rho += b.amplitude * std::exp((u.dot(d) - 1.0) / (b.width * b.width));
      }
      return rho * u;
    }
  }
  return u;
}

void check_dimension(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw std::invalid_argument(std::string("make_potato_mesh: ") + name + " must be finite and > 0, got " +
                                std::to_string(value));
}

}  // namespace

TriangleMesh make_potato_mesh(PotatoShape shape, const PotatoDimensions& dimensions, int resolution) {
  check_dimension(dimensions.length, "length");
  check_dimension(dimensions.width, "width");
  check_dimension(dimensions.thickness, "thickness");
  if (resolution < 2)
    throw std::invalid_argument("make_potato_mesh: resolution must be >= 2, got " + std::to_string(resolution));
  const int n_lat = 2 * resolution, n_lon = 4 * resolution;  // bands pole to pole; segments around
  // Rings at theta = pi i / n_lat, i = 1 .. n_lat - 1, and phi = 2 pi j / n_lon: with n_lat even and n_lon
  // a multiple of 4, the plain ellipsoid's six extreme points are vertices.
  TriangleMesh m;
  m.vertices.reserve(std::size_t((n_lat - 1) * n_lon + 2));
  m.vertices.push_back(unit_ellipsoid_point(shape, 0.0, 0.0));  // 0: the +x pole
  for (int i = 1; i < n_lat; ++i)
    for (int j = 0; j < n_lon; ++j)
      m.vertices.push_back(unit_ellipsoid_point(shape, M_PI * i / n_lat, 2.0 * M_PI * j / n_lon));
  m.vertices.push_back(unit_ellipsoid_point(shape, M_PI, 0.0));  // last: the -x pole
  const int south = int(m.vertices.size()) - 1;
  auto ring = [n_lon](int i, int j) { return 1 + (i - 1) * n_lon + (j % n_lon); };

  // Outward winding: d/dtheta x d/dphi points out, so (i, j) -> (i + 1, j) -> (i + 1, j + 1).
  for (int j = 0; j < n_lon; ++j) m.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
  for (int i = 1; i < n_lat - 1; ++i)
    for (int j = 0; j < n_lon; ++j) {
      m.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      m.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  for (int j = 0; j < n_lon; ++j) m.triangles.push_back({ring(n_lat - 1, j), south, ring(n_lat - 1, j + 1)});

  // Scale each axis so the vertices' box is exactly L x W x T about the origin (for the plain ellipsoid
  // this is the identity to rounding: its extreme points are vertices).
  Vec3 lo = m.vertices.front(), hi = m.vertices.front();
  for (const Vec3& v : m.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Vec3 size(dimensions.length, dimensions.width, dimensions.thickness);
  const Vec3 mid = 0.5 * (lo + hi), scale = size.cwiseQuotient(hi - lo);
  for (Vec3& v : m.vertices) {
    v = (v - mid).cwiseProduct(scale);
    for (int k = 0; k < 3; ++k) {  // pin the extremes exactly (no rounding in the box)
      if (std::abs(v[k] - 0.5 * size[k]) < 1e-12 * size[k]) v[k] = 0.5 * size[k];
      if (std::abs(v[k] + 0.5 * size[k]) < 1e-12 * size[k]) v[k] = -0.5 * size[k];
    }
  }
  return m;
}

// ---- mesh utilities ----

std::string manifold_defect(const TriangleMesh& mesh) {
  if (mesh.triangles.empty()) return "mesh has no triangles";
  const int n = int(mesh.vertices.size());
  // Undirected edge (lo, hi) -> (uses lo -> hi, uses hi -> lo).
  std::map<std::pair<int, int>, std::pair<int, int>> edges;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      if (tri[k] < 0 || tri[k] >= n)
        return "triangle " + std::to_string(t) + " has vertex index " + std::to_string(tri[k]) + " outside [0, " +
               std::to_string(n) + ")";
    }
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0])
      return "triangle " + std::to_string(t) + " repeats a vertex";
    for (int k = 0; k < 3; ++k) {
      const int a = tri[k], b = tri[(k + 1) % 3];
      auto& use = edges[{std::min(a, b), std::max(a, b)}];
      (a < b ? use.first : use.second) += 1;
    }
  }
  for (const auto& [edge, use] : edges)
    if (use.first != 1 || use.second != 1)
      return "edge (" + std::to_string(edge.first) + ", " + std::to_string(edge.second) + ") is used by " +
             std::to_string(use.first) + " triangle(s) in that direction and " + std::to_string(use.second) +
             " in the other (a closed, consistently wound mesh has 1 and 1)";
  return "";
}

bool is_closed_manifold(const TriangleMesh& mesh) { return manifold_defect(mesh).empty(); }

MeshMassProperties mesh_mass_properties(const TriangleMesh& mesh) {
  const std::string defect = manifold_defect(mesh);
  if (!defect.empty()) throw std::invalid_argument("mesh_mass_properties: mesh is not closed: " + defect);
  // Tetrahedra from a reference point o inside the box (keeps the sums well conditioned). For the
  // tetrahedron (o, a, b, c), with a, b, c relative to o: 6V = a . (b x c), its first moment V (a + b + c) / 4
  // and second moment integral of r r^T = V / 20 (a a^T + b b^T + c c^T + s s^T), s = a + b + c.
  Vec3 lo = mesh.vertices.front(), hi = mesh.vertices.front();
  for (const Vec3& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Vec3 o = 0.5 * (lo + hi);
  double six_volume = 0.0;
  Vec3 first = Vec3::Zero();   // x 24
  Mat3 second = Mat3::Zero();  // x 120
  for (const auto& tri : mesh.triangles) {
    const Vec3 a = mesh.vertices[std::size_t(tri[0])] - o, b = mesh.vertices[std::size_t(tri[1])] - o,
               c = mesh.vertices[std::size_t(tri[2])] - o;
    const double v6 = a.dot(b.cross(c));
    const Vec3 s = a + b + c;
    six_volume += v6;
    first += v6 * s;
    second += v6 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  MeshMassProperties mp;
  mp.volume = six_volume / 6.0;
  const Vec3 c = first / 24.0 / mp.volume;
  mp.centroid = o + c;
  const Mat3 about_centroid = second / 120.0 - mp.volume * c * c.transpose();
  mp.inertia_per_density = about_centroid.trace() * Mat3::Identity() - about_centroid;
  return mp;
}

Vec3 principal_moments(const Mat3& inertia) {
  Eigen::SelfAdjointEigenSolver<Mat3> eig(inertia, Eigen::EigenvaluesOnly);
  return eig.eigenvalues();  // ascending
}

namespace {

// Which side of the directed edge a -> b (projected on the y-z plane) the point (py, pz) lies:
// sign of (b - a) x (p - a). Evaluated for the edge in one canonical direction (lower vertex index first)
// and negated for the other, so the two triangles sharing an edge always agree. Where it is exactly 0 the
// point is moved symbolically to (py + eps, pz + eps^2), which decides by the edge's direction alone.
int edge_side(const TriangleMesh& mesh, int ia, int ib, double py, double pz) {
  const bool flip = ia > ib;
  const Vec3& a = mesh.vertices[std::size_t(flip ? ib : ia)];
  const Vec3& b = mesh.vertices[std::size_t(flip ? ia : ib)];
  const double e = (b.y() - a.y()) * (pz - a.z()) - (b.z() - a.z()) * (py - a.y());
  int side;
  if (e > 0.0)
    side = 1;
  else if (e < 0.0)
    side = -1;
  else if (b.z() != a.z())
    side = a.z() > b.z() ? 1 : -1;  // the eps term: -(b.z - a.z) eps
  else if (b.y() != a.y())
    side = b.y() > a.y() ? 1 : -1;  // the eps^2 term: (b.y - a.y) eps^2
  else
    side = 0;  // the edge projects to a point
  return flip ? -side : side;
}

double edge_value(const Vec3& a, const Vec3& b, double py, double pz) {
  return (b.y() - a.y()) * (pz - a.z()) - (b.z() - a.z()) * (py - a.y());
}

}  // namespace

std::vector<LineCrossing> crossings_along_x(const TriangleMesh& mesh, double y, double z) {
  std::vector<LineCrossing> out;
  for (const auto& tri : mesh.triangles) {
    const Vec3& a = mesh.vertices[std::size_t(tri[0])];
    const Vec3& b = mesh.vertices[std::size_t(tri[1])];
    const Vec3& c = mesh.vertices[std::size_t(tri[2])];
    if (y < std::min({a.y(), b.y(), c.y()}) || y > std::max({a.y(), b.y(), c.y()}) ||
        z < std::min({a.z(), b.z(), c.z()}) || z > std::max({a.z(), b.z(), c.z()}))
      continue;
    const int s0 = edge_side(mesh, tri[1], tri[2], y, z);  // opposite a
    if (s0 == 0) continue;
    if (edge_side(mesh, tri[2], tri[0], y, z) != s0 || edge_side(mesh, tri[0], tri[1], y, z) != s0) continue;
    // Barycentric weights from the (unperturbed) edge values; on an edge or vertex some are 0.
    const double wa = edge_value(b, c, y, z), wb = edge_value(c, a, y, z), wc = edge_value(a, b, y, z);
    const double sum = wa + wb + wc;  // twice the projected area, signed
    const double x = sum != 0.0 ? (wa * a.x() + wb * b.x() + wc * c.x()) / sum : (a.x() + b.x() + c.x()) / 3.0;
    out.push_back({x, s0});
  }
  return out;
}

bool point_in_mesh(const TriangleMesh& mesh, const Vec3& point) {
  int winding = 0;
  for (const LineCrossing& c : crossings_along_x(mesh, point.y(), point.z()))
    if (c.x > point.x()) winding += c.sign;
  return winding != 0;
}

// ---- files ----

void write_obj(const std::string& path, const TriangleMesh& mesh, const std::string& comment) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("write_obj: cannot open " + path + " for writing");
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  out << "# unit: mm (load with unit mm, i.e. metres_per_unit 1e-3)\n";
  out << "# " << mesh.vertices.size() << " vertices, " << mesh.triangles.size() << " triangles\n";
  char buf[128];
  for (const Vec3& v : mesh.vertices) {
    std::snprintf(buf, sizeof buf, "v %.6f %.6f %.6f\n", 1e3 * v.x(), 1e3 * v.y(), 1e3 * v.z());
    out << buf;
  }
  for (const auto& t : mesh.triangles) out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  if (!out) throw std::runtime_error("write_obj: writing " + path + " failed");
}

void write_potato_models(const std::string& folder, int resolution) {
  std::filesystem::create_directories(folder);
  for (PotatoShape shape : kPotatoShapes) {
    const PotatoDimensions d = paper_shape_dimensions(shape);
    const TriangleMesh mesh = make_potato_mesh(shape, d, resolution);
    const MeshMassProperties mp = mesh_mass_properties(mesh);
    const Vec3 centroid_mm = (1e3 * mp.centroid).unaryExpr([](double x) { return std::abs(x) < 5e-4 ? 0.0 : x; });
    char text[512];
    std::snprintf(text, sizeof text,
                  "spudsim potato model: %s (Shi et al. shape types round : oval : irregular = 238 : 233 : 29)\n"
                  "made by spudsim::write_potato_models (src/device/potato_shapes.cpp), resolution %d\n"
                  "L x W x T = %.1f x %.1f x %.1f mm along x, y, z; shape index f = L^2/(W T) x 100 = %.1f\n"
                  "bounding box centred at the origin; volume %.2f cm^3, centroid (%.3f, %.3f, %.3f) mm",
                  potato_shape_name(shape), resolution, 1e3 * d.length, 1e3 * d.width, 1e3 * d.thickness,
                  shape_index(d), 1e6 * mp.volume, centroid_mm.x(), centroid_mm.y(), centroid_mm.z());
    write_obj((std::filesystem::path(folder) / (std::string("potato_") + potato_shape_name(shape) + ".obj")).string(),
              mesh, text);
  }
}

}  // namespace spudsim
