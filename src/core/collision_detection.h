#pragma once
// Collision detection stage: Bullet finds candidate pairs, spudsim finds the exact sphere contacts.
//
// Every clump is a btCollisionObject whose shape is a btCompoundShape of btSphereShape children (one per
// template, shared), with half the skin as its margin; every part is a btBvhTriangleMeshShape. Bullet's own
// narrowphase is never run: its generic compound-compound algorithm cost 5-6 ms per step on a 310-potato
// bed, and its sphere-sphere manifolds are cleared every step, so they cannot carry the tangential
// history.
//
// Verlet lists (as LIGGGHTS' neighbor lists with `skin`): when a list is rebuilt, Bullet's dbvt
// broadphase gives the (clump, clump) and (clump, part) pairs, and spudsim keeps every sphere pair, and
// every (sphere, part) pair, that is closer than the skin (surface to surface), as sorted keys. Every
// step then tests only those, in key order (so `out` is sorted without a sort). A clump's pairs are
// rebuilt as soon as one of its spheres has moved more than skin / 2 since its last rebuild (the others
// keep theirs: see rebuild_moved_clumps), a part's as soon as its surface has: until then no pair outside
// the lists can touch, so the contacts are exactly those of an all-pairs test. When a list is rebuilt,
// each sphere near a part queries the part's triangle BVH (Bullet's processAllTriangles) and keeps the
// triangles closer than the skin; each step tests only those, and keeps one contact per genuine touching
// region (see merge rule in collision_detection.cpp).
#include <cstdint>
#include <memory>
#include <vector>

#include "core/clump_template.h"
#include "core/contact_list.h"
#include "core/kinematic_part.h"
#include "core/particle_state.h"
#include "core/thread_pool.h"

namespace spudsim {

// What the collision stage did, summed since construction (LIGGGHTS prints the first as "Neighbor list
// builds"). For benchmarks and tests: the work per step is the tests, the work per rebuild is Bullet's.
struct CollisionCounters {
  std::uint64_t rebuilds = 0;           // full rebuilds of the candidate lists
  std::uint64_t partial_rebuilds = 0;   // rebuilds of only the moved clumps' lists
  std::uint64_t clumps_rebuilt = 0;     // clumps whose lists those rebuilt
  std::uint64_t part_refreshes = 0;     // rebuilds of only the moved parts' (sphere, part) lists
  std::uint64_t sphere_pair_tests = 0;  // sphere pairs tested, over all steps
  std::uint64_t wall_pair_tests = 0;    // (sphere, part) pairs tested, over all steps
  std::uint64_t triangle_tests = 0;     // (sphere, triangle) closest-point tests, over all steps
};

class CollisionDetection {
 public:
  // broadphase_margin (m): the Verlet skin, and how far Bullet fattens a proxy's box.
  explicit CollisionDetection(double broadphase_margin);
  ~CollisionDetection();
  CollisionDetection(const CollisionDetection&) = delete;
  CollisionDetection& operator=(const CollisionDetection&) = delete;

  // Clumps must be added in the order of ParticleState, parts in the order of Model::parts.
  void add_clump(const ClumpTemplate& shape, int template_id);
  void add_part(const TriangleMesh& mesh);
  // Removes the clumps with keep[c] == false (a sink); the others keep their order. Lists are rebuilt.
  void remove_clumps(const std::vector<bool>& keep);

  // Finds all contacts at the current poses. `out` is cleared and refilled, sorted by key. The lists'
  // upkeep runs on the caller's thread; the exact tests of the listed pairs on `pool`'s, each chunk into
  // a list of its own, joined in chunk order: the same contacts in the same order for any thread count.
  void detect(const ParticleState& particles, const SphereArrays& spheres, const std::vector<ClumpTemplate>& templates,
              const std::vector<PartState>& parts, ContactList& out, ThreadPool& pool);
  void detect(const ParticleState& particles, const SphereArrays& spheres, const std::vector<ClumpTemplate>& templates,
              const std::vector<PartState>& parts, ContactList& out);

  const CollisionCounters& counters() const { return counters_; }

 private:
  struct Bullet;
  std::unique_ptr<Bullet> bullet_;
  double skin_;
  // Verlet lists: sphere pairs and (sphere, part) pairs that may touch before a check fires, sorted keys.
  // A clump's pairs are rebuilt when one of its spheres has moved more than skin / 2, a part's when its
  // surface has.
  // A (sphere, part) pair with its triangles closer than the skin: wall_triangles_[first, first + count).
  struct NearWall {
    std::uint64_t key;  // pair_key(sphere, part)
    std::uint32_t first;
    std::uint32_t count;
  };
  std::vector<std::uint64_t> near_pairs_;
  std::vector<NearWall> near_walls_;  // sorted by key
  std::vector<int> wall_triangles_;
  std::vector<Vec3> reference_centres_;     // each clump's spheres at its last rebuild
  std::vector<double> clump_displacement_;  // scratch: each clump's largest sphere displacement since then
  std::vector<Pose> reference_part_poses_;
  bool lists_valid_ = false;
  CollisionCounters counters_;

  bool lists_match(const SphereArrays& spheres, std::size_t parts) const;
  void update_broadphase(const ParticleState& particles, const std::vector<PartState>& parts);
  void rebuild_moved_clumps(const ParticleState& particles, const SphereArrays& spheres,
                            const std::vector<ClumpTemplate>& templates, const std::vector<PartState>& parts);
  void refresh_moved_parts(const ParticleState& particles, const SphereArrays& spheres,
                           const std::vector<ClumpTemplate>& templates, const std::vector<PartState>& parts);
  void rebuild_lists(const ParticleState& particles, const SphereArrays& spheres,
                     const std::vector<ClumpTemplate>& templates, const std::vector<PartState>& parts);
  void near_clump_clump(int a, int b, const ParticleState& particles, const SphereArrays& spheres,
                        const std::vector<ClumpTemplate>& templates, double reach);
  // (sphere, part) pairs of the clump closer than `skin`, surface to surface.
  void near_clump_part(int clump, int part, const SphereArrays& spheres, const PartState& part_state, double skin);
  void sphere_sphere(int i, int j, const SphereArrays& spheres, ContactList& out) const;
  template <typename Predicate>
  void drop_walls_if(Predicate drop);
  void sort_new_walls(std::size_t sorted);
  // The contacts of a listed (sphere, part) pair; `scratch` is the chunk's candidate buffer,
  // `triangle_tests` its counter.
  struct Candidates;
  void sphere_part(const NearWall& wall, const SphereArrays& spheres, const std::vector<PartState>& parts,
                   ContactList& out, Candidates& scratch, std::uint64_t& triangle_tests) const;
  std::vector<ContactList> chunk_contacts_;          // per thread chunk: its contacts before they are joined
  std::vector<std::uint64_t> chunk_triangle_tests_;  // per thread chunk: its triangle tests this step
};

}  // namespace spudsim
