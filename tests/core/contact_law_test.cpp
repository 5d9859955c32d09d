// Unit tests of the contact law as a plain function (no world): Eqs 1-3, 10-15 of Shi et al.
#include "core/contact_law.h"

#include <gtest/gtest.h>

#include <cmath>

namespace spudsim {
namespace {

PairCoefficients test_pair(double e = 0.5, double mu = 0.3, double mu_r = 0.0) {
  const Material m = Material::from_youngs("m", 1000.0, 1.0e7, 0.3);
  return PairCoefficients::from(m, m, Interaction{e, mu, mu_r});
}

ContactKinematics at_rest(double overlap) {
  ContactKinematics k;
  k.overlap = overlap;
  k.normal = Vec3::UnitZ();
  k.effective_radius = 0.01;
  k.effective_mass = 0.02;
  return k;
}

TEST(PairCoefficients, EffectiveModuliFollowEqs11And13) {
  const Material a = Material::from_youngs("a", 1000, 1.0e7, 0.3);
  const Material b = Material::from_youngs("b", 7800, 2.0e11, 0.25);
  const PairCoefficients p = PairCoefficients::from(a, b, Interaction{0.5, 0.3, 0.0});
  EXPECT_NEAR(p.effective_youngs, 1.0 / ((1 - 0.09) / 1.0e7 + (1 - 0.0625) / 2.0e11), 1e-6);
  EXPECT_NEAR(p.effective_shear, 1.0 / ((2 - 0.3) / a.shear_modulus + (2 - 0.25) / b.shear_modulus), 1e-6);
  EXPECT_NEAR(p.damping_ratio, std::log(0.5) / std::sqrt(std::log(0.5) * std::log(0.5) + M_PI * M_PI), 1e-15);
}

TEST(PairCoefficients, PerfectRestitutionHasNoDamping) { EXPECT_EQ(test_pair(1.0).damping_ratio, 0.0); }

TEST(HertzMindlin, StaticNormalForceIsHertzSpring) {
  const PairCoefficients p = test_pair();
  Vec3 xi = Vec3::Zero();
  const double overlap = 1e-4;
  const ContactForce f = hertz_mindlin(at_rest(overlap), p, {}, 1e-6, xi);
  const double expected = 4.0 / 3.0 * p.effective_youngs * std::sqrt(0.01) * std::pow(overlap, 1.5);
  EXPECT_NEAR(f.force_on_a.z(), expected, 1e-12 * expected);
  EXPECT_NEAR(f.normal_spring, expected, 1e-12 * expected);
  EXPECT_EQ(f.force_on_a.x(), 0.0);
}

TEST(HertzMindlin, NormalDamperOpposesApproach) {
  const PairCoefficients p = test_pair(0.5);
  ContactKinematics k = at_rest(1e-4);
  k.relative_velocity = Vec3(0, 0, -0.1);  // a moves towards b
  Vec3 xi = Vec3::Zero();
  const ContactForce f = hertz_mindlin(k, p, {}, 1e-6, xi);
  const double sn = 2.0 * p.effective_youngs * std::sqrt(0.01 * 1e-4);
  const double gamma = -2.0 * std::sqrt(5.0 / 6.0) * p.damping_ratio * std::sqrt(sn * 0.02);  // Eq 14
  EXPECT_NEAR(f.normal_total - f.normal_spring, gamma * 0.1, 1e-12);
}

TEST(HertzMindlin, TangentialSpringIntegratesSlipAndStaysBelowCoulomb) {
  const PairCoefficients p = test_pair(1.0, 10.0);  // no damping, friction too high to slide
  ContactKinematics k = at_rest(1e-4);
  k.relative_velocity = Vec3(0.01, 0, 0);
  Vec3 xi = Vec3::Zero();
  for (int i = 0; i < 10; ++i) hertz_mindlin(k, p, {}, 1e-6, xi);
  EXPECT_NEAR(xi.x(), 10 * 0.01 * 1e-6, 1e-18);
  const ContactForce f = hertz_mindlin(k, p, {}, 1e-6, xi);
  const double st = 8.0 * p.effective_shear * std::sqrt(0.01 * 1e-4);  // Eq 13
  EXPECT_NEAR(f.force_on_a.x(), -st * xi.x(), 1e-12);
  EXPECT_FALSE(f.sliding);
}

TEST(HertzMindlin, SpringCapRescalesHistoryToCoulombLimit) {
  const PairCoefficients p = test_pair(0.5, 0.3);
  ContactKinematics k = at_rest(1e-4);
  k.relative_velocity = Vec3(1.0, 0, 0);
  Vec3 xi(1e-3, 0, 0);  // far past the limit
  const ContactForce f = hertz_mindlin(k, p, {}, 1e-6, xi);
  EXPECT_TRUE(f.sliding);
  EXPECT_NEAR(std::abs(f.force_on_a.x()), 0.3 * f.normal_total, 1e-12);
  const double st = 8.0 * p.effective_shear * std::sqrt(0.01 * 1e-4);
  EXPECT_NEAR(st * xi.norm(), 0.3 * f.normal_total, 1e-12);  // stored displacement sits on the limit
}

TEST(HertzMindlin, TotalCapLimitsSpringPlusDamper) {
  const PairCoefficients p = test_pair(0.5, 0.3);
  ContactKinematics k = at_rest(1e-4);
  k.relative_velocity = Vec3(0.2, 0, 0);
  ContactLawOptions o;
  o.coulomb_cap = CoulombCap::kTotalTangential;
  Vec3 xi = Vec3::Zero();  // fresh contact: only the damper acts, and it exceeds mu Fn
  const ContactForce f = hertz_mindlin(k, p, o, 1e-6, xi);
  EXPECT_TRUE(f.sliding);
  EXPECT_NEAR(std::abs(f.force_on_a.x()), 0.3 * f.normal_total, 1e-12);
  Vec3 xi_spring = Vec3::Zero();  // the default spring cap lets the damper through on a fresh contact
  const ContactForce g = hertz_mindlin(k, p, {}, 1e-6, xi_spring);
  EXPECT_FALSE(g.sliding);
  EXPECT_GT(std::abs(g.force_on_a.x()), 0.3 * g.normal_total);
}

TEST(HertzMindlin, NoFrictionWhileAttractive) {
  const PairCoefficients p = test_pair(0.2, 0.5);
  ContactKinematics k = at_rest(1e-7);
  k.relative_velocity = Vec3(0.5, 0, 1.0);  // separating fast: damper pulls harder than the spring pushes
  Vec3 xi(1e-6, 0, 0);
  const ContactForce f = hertz_mindlin(k, p, {}, 1e-6, xi);
  ASSERT_LT(f.normal_total, 0.0);
  EXPECT_EQ(f.force_on_a.x(), 0.0);
  ContactLawOptions clip;
  clip.clip_attractive_normal = true;
  Vec3 xi2(1e-6, 0, 0);
  EXPECT_EQ(hertz_mindlin(k, p, clip, 1e-6, xi2).normal_total, 0.0);
}

TEST(HertzMindlin, HistoryIsRotatedIntoTangentPlaneKeepingLength) {
  const PairCoefficients p = test_pair(1.0, 100.0);
  ContactKinematics k = at_rest(1e-4);
  k.normal = Vec3(0, std::sin(0.1), std::cos(0.1));
  Vec3 xi(3e-6, 4e-6, 0);  // tangent to the old normal (0,0,1)
  hertz_mindlin(k, p, {}, 1e-6, xi);
  EXPECT_NEAR(xi.dot(k.normal), 0.0, 1e-20);
  EXPECT_NEAR(xi.norm(), 5e-6, 1e-18);
}

TEST(RollingResistance, Eq6ConstantTorqueAgainstRotation) {
  const Vec3 t = rolling_resistance_torque(0.1, 2.0, 0.03, Vec3(0, 5, 0));
  EXPECT_NEAR(t.y(), -0.1 * 2.0 * 0.03, 1e-15);
  EXPECT_EQ(t.x(), 0.0);
  EXPECT_EQ(rolling_resistance_torque(0.1, 2.0, 0.03, Vec3::Zero()), Vec3::Zero());
}

}  // namespace
}  // namespace spudsim
