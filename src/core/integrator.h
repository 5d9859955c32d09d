#pragma once
// Integration stage: rigid clumps, translation and rotation with the full inertia tensor.
//
// Symplectic (semi-implicit) Euler, as LIGGGHTS' nve in effect: v += F/m dt, x += v dt. Rotation is
// advanced through the world-frame angular momentum L (dL/dt = torque holds exactly in the world frame,
// so no gyroscopic term is needed): omega = R I^-1 R^T L, q <- exp(omega dt) q.
//
// Rolling resistance and its limiter. Eq 6 gives a torque of constant size against the rotation, which
// on a resting body flips sign every step: it jitters, and since the torque vanishes in the steps where
// omega happens to be zero, the body creeps downhill at half the rate one step of the driving torque
// gives (17 um/s for a 40 mm sphere on a 4 degree slope with dt 2e-5 s, measured before this limiter).
// So the rolling torque is applied here, after the contact torques:
//  - EDEM variant (default): the summed magnitude M = sum mu_r F_n^s r acts along -omega_trial_hat, where
//    omega_trial is the angular velocity the contact torques alone would give at the end of the step;
//  - LIGGGHTS variant: the summed per-contact torques, with the directions of the relative rotations,
//    each already limited in contact_forces.cpp so it cannot reverse its pair's relative rotation.
// The rolling torque is scaled by s in [0, 1] so that on its own it can at most bring omega_trial to the
// point of the line omega_trial + s I^-1 tau_r dt nearest zero: it never reverses the rotation within a
// step, and a body whose driving torque is below the resistance stays exactly at rest. A rolling torque
// that would speed the body up (possible only with the relative variant) is applied unchanged.
#include <vector>

#include "core/clump_template.h"
#include "core/particle_state.h"
#include "core/thread_pool.h"

namespace spudsim {

void integrate_clumps(const std::vector<ClumpTemplate>& templates, double dt, ParticleState& particles);
// The same over `pool`'s threads: each clump is independent of the others, so the bits do not change.
void integrate_clumps(const std::vector<ClumpTemplate>& templates, double dt, ParticleState& particles,
                      ThreadPool& pool);

// omega = R I^-1 R^T L for one clump.
Vec3 angular_velocity_from_momentum(const ClumpTemplate& t, const Quat& orientation, const Vec3& momentum);
// L = R I R^T omega for one clump.
Vec3 angular_momentum_from_velocity(const ClumpTemplate& t, const Quat& orientation, const Vec3& omega);

}  // namespace spudsim
