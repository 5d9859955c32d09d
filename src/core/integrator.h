#pragma once
// Integration stage: rigid clumps, translation and rotation with the full inertia tensor.
//
// Symplectic (semi-implicit) Euler, as LIGGGHTS' nve in effect: v += F/m dt, x += v dt. Rotation is
// advanced through the world-frame angular momentum L (dL/dt = torque holds exactly in the world frame,
// so no gyroscopic term is needed): omega = R I^-1 R^T L, q <- exp(omega dt) q.
//
// Rolling-resistance limiter. Eq 6 gives a torque of constant size against the rotation, which on a
// resting body flips sign every step and makes it jitter or creep. The summed rolling torque of each
// body is therefore scaled by s in [0, 1] so that, on its own, it can at most bring the angular velocity
// to the point of the line omega + s * I^-1 tau_r dt nearest zero: it never reverses the rotation within
// a step. A rolling torque that would speed the body up (possible only with the relative-velocity
// variant) is applied unchanged.
#include <vector>

#include "core/clump_template.h"
#include "core/particle_state.h"

namespace spudsim {

void integrate_clumps(const std::vector<ClumpTemplate>& templates, double dt, ParticleState& particles);

// omega = R I^-1 R^T L for one clump.
Vec3 angular_velocity_from_momentum(const ClumpTemplate& t, const Quat& orientation, const Vec3& momentum);
// L = R I R^T omega for one clump.
Vec3 angular_momentum_from_velocity(const ClumpTemplate& t, const Quat& orientation, const Vec3& omega);

}  // namespace spudsim
