#include "core/contact_law.h"

#include <algorithm>
#include <cmath>

namespace spudsim {

namespace {
// 2 sqrt(5/6), the damping prefactor of Eqs 14-15.
const double kDampingPrefactor = 2.0 * std::sqrt(5.0 / 6.0);
}  // namespace

PairCoefficients PairCoefficients::from(const Material& a, const Material& b, const Interaction& pair) {
  PairCoefficients p;
  const double Ea = a.youngs_modulus(), Eb = b.youngs_modulus();
  p.effective_youngs =
      1.0 / ((1.0 - a.poisson_ratio * a.poisson_ratio) / Ea + (1.0 - b.poisson_ratio * b.poisson_ratio) / Eb);  // Eq 11
  p.effective_shear =
      1.0 / ((2.0 - a.poisson_ratio) / a.shear_modulus + (2.0 - b.poisson_ratio) / b.shear_modulus);  // Eq 13
  const double log_e = std::log(pair.restitution);
  p.damping_ratio = log_e / std::sqrt(log_e * log_e + M_PI * M_PI);  // Eq 15
  p.static_friction = pair.static_friction;
  p.rolling_friction = pair.rolling_friction;
  p.cohesion_energy_density = pair.cohesion_energy_density;
  return p;
}

ContactForce hertz_mindlin(const ContactKinematics& c, const PairCoefficients& p, const ContactLawOptions& o, double dt,
                           Vec3& xi) {
  ContactForce out;
  const Vec3& n = c.normal;
  const double radius_overlap = std::sqrt(c.effective_radius * c.overlap);  // sqrt(R* dn)

  // Normal: spring (Eq 10 in its dimensionally correct form F = 4/3 E* sqrt(R*) dn^1.5) and damper
  // (Eq 14) with the tangent stiffness S_n = 2 E* sqrt(R* dn) (Eq 11).
  const double normal_stiffness = 2.0 * p.effective_youngs * radius_overlap;                   // S_n, N/m
  const double normal_spring = (4.0 / 3.0) * p.effective_youngs * radius_overlap * c.overlap;  // N
  const double normal_speed = c.relative_velocity.dot(n);                                      // < 0 closing
  const double normal_damping_coeff =
      -kDampingPrefactor * p.damping_ratio * std::sqrt(normal_stiffness * c.effective_mass);  // >= 0
  double normal_total = normal_spring - normal_damping_coeff * normal_speed;
  if (o.clip_attractive_normal) normal_total = std::max(normal_total, 0.0);

  // Tangential: spring on the displacement history (Eqs 12-13, S_t = 8 G* sqrt(R* dn)) and damper (Eq 15).
  const Vec3 tangential_velocity = c.relative_velocity - normal_speed * n;
  const double xi_norm_before = xi.norm();
  xi -= xi.dot(n) * n;  // rotate into the current tangent plane ...
  const double xi_norm_projected = xi.norm();
  if (xi_norm_projected > 0.0) xi *= xi_norm_before / xi_norm_projected;  // ... keeping its length
  xi += tangential_velocity * dt;

  const double tangential_stiffness = 8.0 * p.effective_shear * radius_overlap;  // S_t, N/m
  const double tangential_damping_coeff =
      -kDampingPrefactor * p.damping_ratio * std::sqrt(tangential_stiffness * c.effective_mass);
  const Vec3 spring = -tangential_stiffness * xi;
  const Vec3 damper = -tangential_damping_coeff * tangential_velocity;

  // Coulomb limit (Eq 3).
  const double load =
      o.friction_load == FrictionLoad::kCompressiveOnly ? std::max(normal_total, 0.0) : std::abs(normal_total);
  const double limit = p.static_friction * load;
  Vec3 tangential;
  if (o.coulomb_cap == CoulombCap::kTangentialSpring) {
    const double spring_norm = spring.norm();
    if (spring_norm > limit) {
      out.sliding = true;
      tangential = spring_norm > 0.0 ? Vec3(spring * (limit / spring_norm)) : Vec3::Zero();
      xi = -tangential / tangential_stiffness;  // rescale the stored displacement to the limit
    } else {
      tangential = spring + damper;
    }
  } else {
    const Vec3 total = spring + damper;
    const double total_norm = total.norm();
    if (total_norm > limit) {
      out.sliding = true;
      tangential = total_norm > 0.0 ? Vec3(total * (limit / total_norm)) : Vec3::Zero();
      xi = -tangential / tangential_stiffness;
    } else {
      tangential = total;
    }
  }

  out.force_on_a = normal_total * n + tangential;
  if (p.cohesion_energy_density > 0.0)
    out.force_on_a -= p.cohesion_energy_density * (2.0 * M_PI * c.effective_radius * c.overlap) * n;  // SJKR
  out.normal_spring = normal_spring;
  out.normal_total = normal_total;
  return out;
}

Vec3 rolling_resistance_torque(double rolling_friction, double normal_spring, double lever_arm, const Vec3& omega) {
  const double omega_norm = omega.norm();
  if (omega_norm == 0.0 || rolling_friction == 0.0) return Vec3::Zero();
  return (-rolling_friction * normal_spring * lever_arm / omega_norm) * omega;  // Eq 6
}

}  // namespace spudsim
