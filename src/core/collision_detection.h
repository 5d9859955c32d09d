#pragma once
// Collision detection stage: Bullet finds candidate pairs, spudsim finds the exact sphere contacts.
//
// Every clump is a btCollisionObject whose shape is a btCompoundShape of btSphereShape children (one
// compound per template, shared); every part is a btBvhTriangleMeshShape. Bullet's dbvt broadphase
// gives the overlapping (clump, clump) and (clump, part) pairs. Bullet's own narrowphase is never run:
// its generic compound-compound algorithm cost 5-6 ms per step on a 310-potato bed, and its
// sphere-sphere manifolds are cleared every step, so they cannot carry the tangential history. Instead,
// each clump pair is tested sphere by sphere (culled by bounding spheres), and each sphere near a part
// queries the part's triangle BVH (Bullet's processAllTriangles) and keeps one contact per genuine
// touching region (see merge rule in collision_detection.cpp).
#include <memory>
#include <vector>

#include "core/clump_template.h"
#include "core/contact_list.h"
#include "core/kinematic_part.h"
#include "core/particle_state.h"

namespace spudsim {

class CollisionDetection {
 public:
  // broadphase_margin (m): how far a proxy's box is fattened so it is not re-inserted every step.
  explicit CollisionDetection(double broadphase_margin);
  ~CollisionDetection();
  CollisionDetection(const CollisionDetection&) = delete;
  CollisionDetection& operator=(const CollisionDetection&) = delete;

  // Clumps must be added in the order of ParticleState, parts in the order of Model::parts.
  void add_clump(const ClumpTemplate& shape, int template_id);
  void add_part(const TriangleMesh& mesh);

  // Finds all contacts at the current poses. `out` is cleared and refilled, sorted by key.
  void detect(const ParticleState& particles, const SphereArrays& spheres,
              const std::vector<ClumpTemplate>& templates, const std::vector<PartState>& parts,
              ContactList& out);

 private:
  struct Bullet;
  std::unique_ptr<Bullet> bullet_;
  void clump_clump(int a, int b, const ParticleState& particles, const SphereArrays& spheres,
                   const std::vector<ClumpTemplate>& templates, ContactList& out) const;
  void clump_part(int clump, int part, const SphereArrays& spheres, const PartState& part_state,
                  ContactList& out) const;
};

}  // namespace spudsim
