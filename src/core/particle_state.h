#pragma once
// The mutable state of all clumps (structure of arrays, one entry per clump) and the per-sphere arrays
// derived from it. The immutable shapes are in ClumpTemplate.
#include <cstdint>
#include <vector>

#include "core/clump_template.h"
#include "core/math_types.h"

namespace spudsim {

struct ParticleState {
  std::vector<int> template_id;        // index into Model::templates
  std::vector<std::uint64_t> id;       // persistent particle id, unique over a run
  std::vector<Vec3> position;          // m, centre of mass
  std::vector<Quat> orientation;       // body (principal) frame -> world
  std::vector<Vec3> velocity;          // m/s, of the centre of mass
  std::vector<Vec3> angular_momentum;  // kg m^2/s, world frame, about the centre of mass
  std::vector<Vec3> angular_velocity;  // rad/s, world frame; derived: R I^-1 R^T L
  // Accumulators, zeroed at the start of every step's force stage.
  std::vector<Vec3> force;                 // N
  std::vector<Vec3> torque;                // N m, contact lever torques about the centre of mass
  std::vector<Vec3> rolling_torque;        // N m, Eq 6 torques with their own direction (LIGGGHTS variant)
  std::vector<double> rolling_resistance;  // N m, sum of mu_r F_n^s r (EDEM variant): applied against the
                                           // body's rotation by the integrator (see integrator.h)

  std::size_t size() const { return position.size(); }
};

// How a field of ParticleState lives from step to step.
struct ClumpField {
  const char* name;  // as the checkpoint's messages and the results file's datasets name it
  const char* unit;  // SI, "-" for none
  bool saved;        // carried over from step to step: a checkpoint stores it; else an accumulator
  bool in_frames;    // written to every results frame
};

// Every per-clump field of ParticleState, once, in declaration order: add_clump, remove_clumps, the
// checkpoint and the results writer all walk this list, so none of them can miss a field. `visit` is
// called as visit(const ClumpField&, std::vector<T> ParticleState::*member).
template <typename Visit>
void for_each_clump_field(Visit&& visit) {
  visit(ClumpField{"template_id", "-", true, true}, &ParticleState::template_id);
  visit(ClumpField{"id", "-", true, true}, &ParticleState::id);
  visit(ClumpField{"position", "m", true, true}, &ParticleState::position);
  visit(ClumpField{"orientation", "-", true, true}, &ParticleState::orientation);
  visit(ClumpField{"velocity", "m/s", true, true}, &ParticleState::velocity);
  // Saved, though derivable, so a restart continues bit for bit; the frames carry the angular velocity.
  visit(ClumpField{"angular_momentum", "kg m^2/s", true, false}, &ParticleState::angular_momentum);
  visit(ClumpField{"angular_velocity", "rad/s", true, true}, &ParticleState::angular_velocity);
  visit(ClumpField{"force", "N", false, false}, &ParticleState::force);
  visit(ClumpField{"torque", "N m", false, false}, &ParticleState::torque);
  visit(ClumpField{"rolling_torque", "N m", false, false}, &ParticleState::rolling_torque);
  visit(ClumpField{"rolling_resistance", "N m", false, false}, &ParticleState::rolling_resistance);
}

// World-space spheres of every clump, rebuilt each step from the clump poses. A clump's spheres are
// contiguous: clump c owns spheres [first_sphere[c], first_sphere[c+1]).
struct SphereArrays {
  std::vector<int> first_sphere;  // size = clumps + 1
  std::vector<int> body;          // owning clump of each sphere
  std::vector<double> radius;     // m
  std::vector<Vec3> centre;       // m, world

  std::size_t size() const { return radius.size(); }
};

}  // namespace spudsim
