#pragma once
// Contact-force stage: applies the contact law to every contact found by collision detection, with the
// lever arms and surface velocities of the bodies, and accumulates forces and torques on clumps and
// parts. Also adds gravity. Owns nothing: all inputs and outputs are passed in.
#include <vector>

#include "core/clump_template.h"
#include "core/contact_history.h"
#include "core/contact_law.h"
#include "core/contact_list.h"
#include "core/friction_variability.h"
#include "core/kinematic_part.h"
#include "core/particle_state.h"
#include "core/thread_pool.h"

namespace spudsim {

// Pair coefficients for every pair of materials, row-major: at(a, b).
struct PairTable {
  std::size_t materials = 0;
  std::vector<PairCoefficients> entries;
  const PairCoefficients& at(int a, int b) const { return entries[std::size_t(a) * materials + std::size_t(b)]; }
};
PairTable make_pair_table(const MaterialTable& materials);

struct ContactForceInputs {
  const std::vector<ClumpTemplate>& templates;
  const std::vector<KinematicPart>& parts;
  const PairTable& pairs;
  const ContactLawOptions& options;
  Vec3 gravity;  // m/s^2
  double dt;     // s
  // Per-clump factors on the pairs' friction, in clump order (friction_variability.h); nullptr: off.
  const FrictionFactors* friction_factors;
};

// What one contact adds to its bodies, computed in parallel and then added to them in contact order,
// so that every sum is formed in the same order whatever the number of threads.
struct PairEffect {
  Vec3 force_on_a;      // N
  Vec3 torque_a;        // N m, lever_a x force on a
  Vec3 torque_b;        // N m, lever_b x force on a (subtracted from b)
  Vec3 rolling_torque;  // N m, on a (the opposite on b): the LIGGGHTS variant
  double resistance_a;  // N m, mu_r F_n^s |lever_a|: the EDEM variant
  double resistance_b;
  Vec3 displacement;  // m, the tangential history after this step
};
struct WallEffect {
  Vec3 force_on_sphere;  // N
  Vec3 torque;           // N m, lever x force, on the clump
  Vec3 part_torque;      // N m, (point - part position) x force (subtracted from the part)
  Vec3 rolling_torque;   // N m, the LIGGGHTS variant
  double resistance;     // N m, the EDEM variant
  Vec3 displacement;     // m
};

// Buffers kept from step to step (no allocation per step): one effect per contact.
struct ContactForceScratch {
  std::vector<PairEffect> pairs;
  std::vector<WallEffect> walls;
};

// Zeroes the accumulators, then adds gravity and every contact's force and torques. `history` is
// replaced by the histories of this step's contacts. The contacts' forces are computed on `pool`'s
// threads, each into its own slot, then added to the bodies in contact order on the caller's thread:
// the same bits for any number of threads.
void compute_contact_forces(const ContactForceInputs& in, const ContactList& contacts, const SphereArrays& spheres,
                            ParticleState& particles, std::vector<PartState>& part_states, ContactHistory& history,
                            ThreadPool& pool, ContactForceScratch& scratch);
// The same on the caller's thread alone, with buffers of its own (tests, one-off uses).
void compute_contact_forces(const ContactForceInputs& in, const ContactList& contacts, const SphereArrays& spheres,
                            ParticleState& particles, std::vector<PartState>& part_states, ContactHistory& history);

}  // namespace spudsim
