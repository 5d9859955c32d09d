#pragma once
// The geometric contacts found by collision detection in one step: input to the contact-force stage.
#include <cstdint>
#include <vector>

#include "core/contact_key.h"
#include "core/math_types.h"

namespace spudsim {

// Two spheres of different clumps that overlap. sphere_a < sphere_b (global sphere indices).
struct SphereSphereContact {
  int sphere_a = 0, sphere_b = 0;
  Vec3 normal;         // unit, from b's centre towards a's
  double overlap = 0;  // m, r_a + r_b - |c_a - c_b| > 0
  Vec3 point;          // m, the middle of the overlap, on the line of centres

  std::uint64_t key() const { return pair_key(std::uint64_t(sphere_a), std::uint64_t(sphere_b)); }
};

// A sphere overlapping a part's surface (two-sided: either face of a triangle pushes the sphere away).
struct SphereWallContact {
  int sphere = 0, part = 0;
  Vec3 normal;         // unit, from the surface towards the sphere centre
  double overlap = 0;  // m, r - distance from centre to surface > 0
  Vec3 point;          // m, middle of the overlap: surface point - normal * overlap / 2

  std::uint64_t key() const { return pair_key(std::uint64_t(sphere), std::uint64_t(part)); }
};

struct ContactList {
  std::vector<SphereSphereContact> sphere_sphere;  // sorted by key()
  std::vector<SphereWallContact> sphere_wall;      // sorted by key(), stable within a key

  void clear() {
    sphere_sphere.clear();
    sphere_wall.clear();
  }
};

}  // namespace spudsim
