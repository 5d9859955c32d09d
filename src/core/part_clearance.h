#pragma once
// Which spheres would overlap a part's surface: the parts' triangles near a region, at their current
// poses in a World, binned in a uniform grid. For insertion (packing.h), which must not create a clump
// inside a wall or a moving spoon.
#include <array>
#include <vector>

#include "core/world.h"

namespace spudsim {

class PartClearance {
 public:
  // The triangles of every part (at world.parts() poses) whose bounding boxes meet the box lo..hi, in
  // cells about `cell` wide (at most 256 per axis).
  PartClearance(const World& world, const Vec3& lo, const Vec3& hi, double cell);

  // True when a sphere (centre, radius) inside lo..hi overlaps a triangle: distance < radius (touching
  // is clear, as for spheres in packing.h).
  bool overlaps(const Vec3& centre, double radius) const;
  // True when the vertical line down from `point` meets a triangle below it (one the box lo..hi holds):
  // the point lies over a floor, not under it or outside the walls' footprint.
  bool over_a_triangle(const Vec3& point) const;
  std::size_t triangles() const { return triangles_.size(); }

 private:
  std::array<int, 3> coords(const Vec3& p) const;
  std::size_t cell_index(int i, int j, int k) const;

  Vec3 origin_;
  std::array<int, 3> dims_{};
  std::array<double, 3> cell_size_{};
  std::vector<std::array<Vec3, 3>> triangles_;
  std::vector<std::vector<int>> cells_;  // triangle indices per cell
};

}  // namespace spudsim
