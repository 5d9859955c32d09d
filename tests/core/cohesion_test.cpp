// Soil adhesion between tubers (the simplified JKR cohesion of core/contact_law.h, an effect of the gap
// diagnosis' library): the law adds exactly -k 2 pi R* delta n and nothing else; a sphere pressed onto a
// wall by cohesion alone settles where Hertz repulsion balances it; the scene key is checked.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/contact_law.h"
#include "core/world.h"
#include "test_support.h"
#include "verify/test_worlds.h"

namespace spudsim {
namespace {

TEST(Cohesion, TheLawAddsKTimesTheOverlapCircleAlongTheNormalOnly) {
  const Material potato{"potato", 1048.0, 1.336e6, 0.57};
  Interaction pair{0.5, 0.4, 0.1};
  const PairCoefficients plain = PairCoefficients::from(potato, potato, pair);
  pair.cohesion_energy_density = 2.0e4;  // J/m^3
  const PairCoefficients sticky = PairCoefficients::from(potato, potato, pair);
  ContactKinematics k;
  k.overlap = 4e-4;
  k.normal = Vec3(0.0, 0.6, 0.8);
  k.relative_velocity = Vec3(0.03, -0.01, -0.02);  // closing and sliding
  k.effective_radius = 0.014;
  k.effective_mass = 0.1;
  Vec3 xi_plain(1e-5, 0, 0), xi_sticky = xi_plain;
  const ContactForce a = hertz_mindlin(k, plain, {}, 1e-4, xi_plain);
  const ContactForce b = hertz_mindlin(k, sticky, {}, 1e-4, xi_sticky);
  const Vec3 expected = -2.0e4 * 2.0 * M_PI * 0.014 * 4e-4 * k.normal;  // -0.704 N along n
  EXPECT_NEAR((b.force_on_a - a.force_on_a - expected).norm(), 0.0, 1e-12);
  EXPECT_EQ(b.normal_spring, a.normal_spring);  // the rolling torque's load is unchanged
  EXPECT_EQ(b.normal_total, a.normal_total);    // and so is the Coulomb limit's
  EXPECT_EQ(xi_sticky, xi_plain);
}

TEST(Cohesion, ASphereHeldToAWallByCohesionAloneSettlesWhereHertzBalancesIt) {
  TestMaterial m;
  m.youngs = 1.0e7;
  m.poisson = 0.3;
  m.pair = Interaction{0.3, 0.5, 0.0};
  m.pair.cohesion_energy_density = 5.0e4;          // J/m^3
  Model model = single_material_model(m, 2.0e-5);  // no gravity
  const int sphere = add_sphere_template(model, 0.02);
  add_plate(model, 0.2, 2);
  World world(std::move(model));
  world.add_clump({sphere, Pose{Vec3(0, 0, 0.02 - 1e-5), Quat::Identity()}, Vec3::Zero(), Vec3::Zero()});
  for (int i = 0; i < 50000; ++i) world.step();  // 1 s: the damped oscillation has died out
  // 4/3 E* sqrt(R) d^1.5 = k 2 pi R d  ->  d = (3 pi k sqrt(R) / (2 E*))^2, E* = E / (2 (1 - nu^2)) for a
  // sphere and a wall of the same material: 36.8 um here, from 10 um at the start.
  const double e_star = 1.0e7 / (2.0 * (1.0 - 0.09));
  const double expected = std::pow(3.0 * M_PI * 5.0e4 * std::sqrt(0.02) / (2.0 * e_star), 2);
  const double overlap = 0.02 - world.particles().position[0].z();
  EXPECT_NEAR(overlap, expected, 0.01 * expected);
  EXPECT_LT(world.particles().velocity[0].norm(), 1e-6);
}

TEST(Cohesion, TheSceneKeyIsReadAndChecked) {
  const std::string base =
      "materials: {builtin: paper_table4}\n"
      "interactions:\n"
      "  - {pair: [potato, potato], restitution: 0.79, static_friction: 0.483, rolling_friction: 0.022, "
      "cohesion_energy_density: K}\n"
      "simulation: {dt: 1.0e-4, duration: 0.1, output_interval: 0.01}\n";
  auto with = [&](const std::string& k) {
    std::string t = base;
    return t.replace(t.find(" K}"), 3, " " + k + "}");
  };
  const Scene s = load_scene(write_file(temp_dir(), "s.yaml", with("3000")));
  const int potato = 0;
  EXPECT_EQ(s.model.materials.interaction(potato, potato).cohesion_energy_density, 3000.0);
  expect_names(scene_error_of(with("-1")), 3, "interactions[0].cohesion_energy_density", "expected a number >= 0");
}

}  // namespace
}  // namespace spudsim
