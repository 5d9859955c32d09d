#pragma once
// Prescribed forces on single clumps (LIGGGHTS fix addforce, EDEM's particle body force): the pull of the
// sliding-friction device (paper Fig 4, Eq 17), whose bucket fills with water so the wire's tension grows
// slowly until the potato slides. A load is a force of fixed direction whose size grows linearly from
// `from` at `rate` up to `max_force`, applied at a point fixed in the body; it adds its force and its
// lever torque to the clump's accumulators after the contact forces of the step. A function of time
// only, so a restart continues it exactly.
#include <cstdint>
#include <limits>
#include <vector>

#include "core/math_types.h"
#include "core/particle_state.h"

namespace spudsim {

struct ExternalLoad {
  std::uint64_t clump_id = 0;      // persistent id (ParticleState::id); a removed clump is skipped
  Vec3 direction = Vec3::UnitX();  // unit, world frame
  double rate = 0.0;               // N/s, >= 0
  double from = 0.0;               // s: the force is 0 before
  double initial_force = 0.0;      // N at `from`, >= 0
  double max_force = std::numeric_limits<double>::infinity();  // N, the size stops growing here
  Vec3 body_point = Vec3::Zero();  // m, where it acts: body frame (centre of mass, principal axes)
  // Instead of body_point: the force acts on the vertical line through the centre of mass at this world
  // height z (m), wherever the body has turned: a wire pulled at a fixed height (the sliding device pulls
  // at the plate so that the pull does not tip the potato; a pull at the centre of mass rolls a potato
  // that rests on one sphere, F / G ~ mu_r r / h, long before it slides).
  bool at_world_height = false;
  double world_height = 0.0;  // m

  // N: 0 before `from`, then min(initial_force + rate (t - from), max_force).
  double magnitude_at(double time) const;
};

// Adds every load's force and lever torque (R body_point) x F to its clump's force and torque.
void apply_external_loads(const std::vector<ExternalLoad>& loads, double time, ParticleState& particles);

}  // namespace spudsim
