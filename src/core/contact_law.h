#pragma once
// Hertz-Mindlin (no slip) contact law of the paper (Shi et al., Eqs 1-3, 10-15) and the constant
// directional torque rolling resistance (Eq 6), as plain functions of one contact: no world, no bodies.
#include "core/material.h"
#include "core/math_types.h"

namespace spudsim {

// Where the Coulomb limit (Eq 3) acts. The paper's Eq 3 is ambiguous between the two.
enum class CoulombCap {
  kTangentialSpring,  // default, as LIGGGHTS: |k_t xi| <= mu Fn; while sliding the damper is dropped and
                      // the stored displacement is rescaled to the limit.
  kTotalTangential,   // |spring + damper| <= mu Fn; the stored displacement is rescaled so the spring alone
                      // carries the capped force.
};

// Which angular velocity and lever arm the rolling torque of Eq 6 uses.
enum class RollingModel {
  kEdemOwnAngularVelocity,  // default, as EDEM 2017 (the paper's code): each body's own omega, r = distance
                            // from its centre of mass to the contact point.
  kLiggghtsRelative,        // LIGGGHTS 'cdt': relative angular velocity omega_a - omega_b, r = R*.
};

// Which normal force loads the Coulomb limit.
enum class FrictionLoad {
  kCompressiveOnly,  // default: mu * max(Fn, 0); no friction while the normal force is attractive
  kAbsoluteNormal,   // LIGGGHTS 3.8: mu * |Fn|, so an attractive damper force near separation still loads
                     // friction (about 7 % of the tangential impulse at grazing impacts)
};

struct ContactLawOptions {
  CoulombCap coulomb_cap = CoulombCap::kTangentialSpring;
  FrictionLoad friction_load = FrictionLoad::kCompressiveOnly;
  // Clip the total normal force at zero near separation. Off by default: then the achieved restitution
  // equals the input e; clipping turns e = 0.15 into about 0.29.
  bool clip_attractive_normal = false;
  RollingModel rolling_model = RollingModel::kEdemOwnAngularVelocity;
};

// Constants of one material pair, derived once (not per step).
struct PairCoefficients {
  double effective_youngs = 0.0;         // Pa, E* (Eq 11): 1/E* = (1 - nu_a^2)/E_a + (1 - nu_b^2)/E_b
  double effective_shear = 0.0;          // Pa, G* (Eq 13): 1/G* = (2 - nu_a)/G_a + (2 - nu_b)/G_b
  double damping_ratio = 0.0;            // -, beta = ln e / sqrt(ln^2 e + pi^2) (Eq 15, <= 0)
  double static_friction = 0.0;          // -, mu_s
  double rolling_friction = 0.0;         // -, mu_r
  double cohesion_energy_density = 0.0;  // J/m^3, k (Interaction); 0: no cohesion

  static PairCoefficients from(const Material& a, const Material& b, const Interaction& pair);
};

// The geometry and relative motion of one contact, as seen by body a.
struct ContactKinematics {
  double overlap = 0.0;                   // m, delta_n > 0
  Vec3 normal = Vec3::UnitZ();            // unit, pointing from b towards a
  Vec3 relative_velocity = Vec3::Zero();  // m/s, velocity of a's material minus b's at the contact point
  double effective_radius = 0.0;          // m, R* (Eq 5); a wall counts as infinite radius
  double effective_mass = 0.0;            // kg, m* (Eq 15); a kinematic wall counts as infinite mass
};

struct ContactForce {
  Vec3 force_on_a = Vec3::Zero();  // N, normal + tangential + cohesion; b receives the opposite
  double normal_spring = 0.0;      // N, F_n^s >= 0 (Eq 10), the load of the rolling torque (Eq 6)
  double normal_total = 0.0;       // N, F_n^s + F_n^d, signed (negative = attractive)
  bool sliding = false;            // the Coulomb limit was reached this step
};

// Evaluates Eqs 1-3, 10-15 for one contact, plus the cohesion -k A n when the pair has one: the simplified
// JKR model (LIGGGHTS `cohesion sjkr`) with A the area of the overlap's circle to first order in the
// overlap, A = 2 pi R* delta_n (exact for a sphere on a wall up to the delta^2 term). The cohesion is an
// extra attraction along the normal only: it loads neither the Coulomb limit nor the rolling torque
// (LIGGGHTS' tangential_reduce on), so friction stays that of the pair as calibrated. It acts only while
// the bodies overlap: no pull-off range.
// Evaluates Eqs 1-3, 10-15 for one contact and advances the tangential displacement history `xi` (m) by
// one step of length dt (s). `xi` is the history of this contact: zero when the contact is new.
// Every step it is first rotated into the current tangent plane (magnitude kept), then incremented by
// the tangential relative velocity times dt.
ContactForce hertz_mindlin(const ContactKinematics& c, const PairCoefficients& p, const ContactLawOptions& o, double dt,
                           Vec3& xi);

// Eq 6: M_r = -mu_r * F_n^s * r * omega_hat; returns the torque (N m) on the body whose relevant angular
// velocity is `omega` (rad/s). Zero when omega is zero. The limiter that keeps the torque from reversing
// a body's rotation within a step acts per body in the integrator (see integrator.h), since it needs the
// sum over all of that body's contacts.
Vec3 rolling_resistance_torque(double rolling_friction, double normal_spring, double lever_arm, const Vec3& omega);

}  // namespace spudsim
