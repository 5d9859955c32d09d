#pragma once
// Tangential displacement histories, keyed by the touching pair of spheres (or sphere and part).
//
// Bullet 3.24 clears sphere-sphere manifolds every step, so histories cannot live in Bullet's
// m_userPersistentData; they live here. Both lists are sorted by key; a history is erased the first
// step its contact is gone. A sphere may touch one part at several genuine points (inside a concave
// spoon): those entries share a key and are told apart by their normals, so a contact that slides from
// one triangle to the next keeps its history and friction does not depend on mesh resolution.
#include <cstdint>
#include <vector>

#include "core/math_types.h"

namespace spudsim {

struct PairHistory {
  std::uint64_t key = 0;             // SphereSphereContact::key()
  Vec3 displacement = Vec3::Zero();  // m, xi of Eq 12
};

struct WallHistory {
  std::uint64_t key = 0;             // SphereWallContact::key()
  Vec3 normal = Vec3::UnitZ();       // contact normal when last seen, to match several contacts of one key
  Vec3 displacement = Vec3::Zero();  // m
};

struct ContactHistory {
  std::vector<PairHistory> pairs;  // sorted by key
  std::vector<WallHistory> walls;  // sorted by key
};

}  // namespace spudsim
