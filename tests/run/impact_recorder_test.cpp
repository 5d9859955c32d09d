// Impact energies (run/impact_recorder.h) against free-fall and head-on cases worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "run/impact_recorder.h"
#include "verify/test_worlds.h"

namespace spudsim {
namespace {

constexpr double kRadius = 0.02;  // m
constexpr double kDt = 1.0e-5;    // s

// A sphere released at rest with its bottom `drop` above a plate (restitution e, gravity 9.81).
std::unique_ptr<World> dropped_sphere(double drop, double restitution) {
  TestMaterial m;
  m.pair.restitution = restitution;
  Model model = single_material_model(m, kDt, Vec3(0, 0, -9.81));
  add_sphere_template(model, kRadius);
  add_plate(model, 0.5, 2);
  auto world = std::make_unique<World>(std::move(model));
  ClumpInit c;
  c.pose.position = Vec3(0.01, 0.02, kRadius + drop);
  world->add_clump(c);
  return world;
}

TEST(ImpactRecorder, ADropCountsOneImpactOfTheFallsKineticEnergy) {
  const double drop = 0.3;  // m
  auto world = dropped_sphere(drop, 0.2);
  ImpactRecorder recorder(0.05);
  // Fall (0.247 s) and the first contact; the rebound at 0.2 x 2.43 m/s rises 15 mm and returns at 0.49 m/s.
  for (int i = 0; i < 26000; ++i) {
    recorder.before_step(*world);
    world->step();
    recorder.observe(*world);
  }
  const std::vector<ImpactTotals> t = recorder.totals();
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].impacts, 1);
  EXPECT_EQ(t[0].part_impacts, 1);
  const double mass = world->model().templates[0].mass;
  const double speed = std::sqrt(2.0 * 9.81 * drop);
  // Onset is judged by the velocity at the start of the step that found the contact, which is within a
  // step's fall of first touch: speed within 2 g dt, energy to 1e-3.
  EXPECT_NEAR(t[0].max_speed, speed, 2.0 * 9.81 * kDt);
  EXPECT_NEAR(t[0].max_energy, mass * 9.81 * drop, 1e-3 * mass * 9.81 * drop);
  EXPECT_DOUBLE_EQ(t[0].total_energy, t[0].max_energy);
  EXPECT_DOUBLE_EQ(t[0].part_energy, t[0].total_energy);
}

TEST(ImpactRecorder, ReboundsAreNewImpactsAndRestingIsNot) {
  auto world = dropped_sphere(0.3, 0.5);
  ImpactRecorder recorder(0.05);
  // 3 s: bounces at 2.43, 1.21, 0.61, 0.30, 0.15, 0.076 m/s, then ones below the floor, then rest.
  for (int i = 0; i < 300000; ++i) {
    recorder.before_step(*world);
    world->step();
    recorder.observe(*world);
  }
  const ImpactTotals t = recorder.totals().at(0);
  // The restitution of the contact law is met to a few per cent, so the sixth bounce (0.076 m/s nominal)
  // is safely above 0.05 m/s and the seventh (0.038) below it.
  EXPECT_EQ(t.impacts, 6);
  const double mass = world->model().templates[0].mass;
  const double first = 0.5 * mass * 2.0 * 9.81 * 0.3;
  double geometric = 0.0;  // sum of e^(2k), k = 0..5
  for (int k = 0; k < 6; ++k) geometric += std::pow(0.25, k);
  EXPECT_NEAR(t.total_energy, first * geometric, 0.03 * first);
}

TEST(ImpactRecorder, HeadOnClumpsShareTheReducedMassEnergy) {
  const double v = 1.5;  // m/s each, towards each other
  const auto pair = make_head_on_pair(v);
  World& world = *pair;
  ImpactRecorder recorder(0.0);
  for (int i = 0; i < 2000; ++i) {
    recorder.before_step(world);
    world.step();
    recorder.observe(world);
  }
  const std::vector<ImpactTotals> t = recorder.totals();
  ASSERT_EQ(t.size(), 2u);
  const double mass = world.model().templates[0].mass;
  // m* = m/2, approach 2v: E = 1/2 (m/2) (2v)^2 = m v^2, credited to both.
  for (const ImpactTotals& each : t) {
    EXPECT_EQ(each.impacts, 1);
    EXPECT_EQ(each.part_impacts, 0);
    EXPECT_NEAR(each.max_speed, 2.0 * v, 1e-9);
    EXPECT_NEAR(each.max_energy, mass * v * v, 1e-9 * mass * v * v);
  }
  EXPECT_EQ(t[0].id, 0u);
  EXPECT_EQ(t[1].id, 1u);
}

TEST(ImpactRecorder, ClumpsRemovedBySinksKeepTheirTotals) {
  auto world = make_tripod_pile(6);
  ImpactRecorder recorder(0.05);
  for (int i = 0; i < 20000; ++i) {
    recorder.before_step(*world);
    world->step();
    recorder.observe(*world);
    if (i == 12000) world->remove_clumps({0, 3});
  }
  const std::vector<ImpactTotals> t = recorder.totals();
  ASSERT_EQ(t.size(), 6u);  // the removed ones stay in the table
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_EQ(t[k].id, k);
    EXPECT_GE(t[k].impacts, 1) << "every tripod lands on the floor or on another";
    EXPECT_GE(t[k].total_energy, t[k].max_energy);
  }
}

TEST(ImpactRecorder, ANegativeSpeedFloorIsRefusedWithItsValue) {
  try {
    ImpactRecorder recorder(-0.1);
    FAIL() << "accepted a negative floor";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("speed floor"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("-0.1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace spudsim
