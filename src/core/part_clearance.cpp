#include "core/part_clearance.h"

#include <algorithm>
#include <cmath>

#include "core/sphere_triangle.h"

namespace spudsim {

PartClearance::PartClearance(const World& world, const Vec3& lo, const Vec3& hi, double cell) : origin_(lo) {
  const Vec3 extent = hi - lo;
  for (int a = 0; a < 3; ++a) {
    dims_[a] = std::clamp(int(std::ceil(extent[a] / cell)), 1, 256);
    cell_size_[a] = extent[a] / dims_[a];
  }
  cells_.resize(std::size_t(dims_[0]) * std::size_t(dims_[1]) * std::size_t(dims_[2]));
  for (std::size_t p = 0; p < world.model().parts.size(); ++p) {
    const TriangleMesh& mesh = world.model().parts[p].mesh;
    const Pose& pose = world.parts()[p].pose;
    std::vector<Vec3> v;
    v.reserve(mesh.vertices.size());
    for (const Vec3& x : mesh.vertices) v.push_back(pose.to_world(x));
    for (const auto& t : mesh.triangles) {
      const Vec3 &a = v[std::size_t(t[0])], &b = v[std::size_t(t[1])], &c = v[std::size_t(t[2])];
      const Vec3 tlo = a.cwiseMin(b).cwiseMin(c), thi = a.cwiseMax(b).cwiseMax(c);
      if ((thi.array() < lo.array()).any() || (tlo.array() > hi.array()).any()) continue;
      const int index = int(triangles_.size());
      triangles_.push_back({a, b, c});
      const auto clo = coords(tlo), chi = coords(thi);
      for (int k = clo[2]; k <= chi[2]; ++k)
        for (int j = clo[1]; j <= chi[1]; ++j)
          for (int i = clo[0]; i <= chi[0]; ++i) cells_[cell_index(i, j, k)].push_back(index);
    }
  }
}

bool PartClearance::overlaps(const Vec3& centre, double radius) const {
  if (triangles_.empty()) return false;
  const auto clo = coords(centre - Vec3::Constant(radius)), chi = coords(centre + Vec3::Constant(radius));
  for (int k = clo[2]; k <= chi[2]; ++k)
    for (int j = clo[1]; j <= chi[1]; ++j)
      for (int i = clo[0]; i <= chi[0]; ++i)
        for (const int t : cells_[cell_index(i, j, k)]) {
          const std::array<Vec3, 3>& tri = triangles_[std::size_t(t)];
          const Vec3 closest = closest_point_on_triangle(centre, tri[0], tri[1], tri[2]).point;
          if ((closest - centre).squaredNorm() < radius * radius) return true;
        }
  return false;
}

bool PartClearance::over_a_triangle(const Vec3& point) const {
  if (triangles_.empty()) return false;
  const auto c = coords(point);
  for (int k = 0; k <= c[2]; ++k)
    for (const int t : cells_[cell_index(c[0], c[1], k)]) {
      const std::array<Vec3, 3>& tri = triangles_[std::size_t(t)];
      // Barycentric coordinates of (x, y) in the triangle's projection on the x-y plane; a wall (no
      // projected area) is skipped.
      const Vec3 e1 = tri[1] - tri[0], e2 = tri[2] - tri[0];
      const double det = e1.x() * e2.y() - e1.y() * e2.x();
      if (std::abs(det) < 1e-14) continue;
      const double dx = point.x() - tri[0].x(), dy = point.y() - tri[0].y();
      const double u = (dx * e2.y() - dy * e2.x()) / det, v = (e1.x() * dy - e1.y() * dx) / det;
      if (u < 0.0 || v < 0.0 || u + v > 1.0) continue;
      if (tri[0].z() + u * e1.z() + v * e2.z() < point.z()) return true;
    }
  return false;
}

std::array<int, 3> PartClearance::coords(const Vec3& p) const {
  std::array<int, 3> c{};
  for (int a = 0; a < 3; ++a) c[a] = std::clamp(int(std::floor((p[a] - origin_[a]) / cell_size_[a])), 0, dims_[a] - 1);
  return c;
}

std::size_t PartClearance::cell_index(int i, int j, int k) const {
  return (std::size_t(k) * std::size_t(dims_[1]) + std::size_t(j)) * std::size_t(dims_[0]) + std::size_t(i);
}

}  // namespace spudsim
