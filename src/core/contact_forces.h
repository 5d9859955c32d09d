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

// Zeroes the accumulators, then adds gravity and every contact's force and torques. `history` is
// replaced by the histories of this step's contacts.
void compute_contact_forces(const ContactForceInputs& in, const ContactList& contacts, const SphereArrays& spheres,
                            ParticleState& particles, std::vector<PartState>& part_states, ContactHistory& history);

}  // namespace spudsim
