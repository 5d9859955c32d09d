// Prescribed forces on clumps (core/external_load.h) and the sliding-friction device built on them
// (experiments/calibration/slide_onset.h): a ramp moves a free body as integral of F/m, a lever gives its
// torque, a sphere pulled at its contact slides at its static friction, one pulled at its centre rolls at
// its rolling friction; scene errors are named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/world.h"
#include "experiments/calibration/slide_onset.h"
#include "io/scene.h"
#include "run/runner.h"
#include "test_support.h"
#include "verify/test_worlds.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;

TEST(ExternalLoad, MagnitudeRampsFromItsStartToItsCap) {
  ExternalLoad load;
  load.rate = 2.0;
  load.from = 1.0;
  load.initial_force = 0.5;
  load.max_force = 3.0;
  EXPECT_EQ(load.magnitude_at(0.999), 0.0);
  EXPECT_DOUBLE_EQ(load.magnitude_at(1.0), 0.5);
  EXPECT_DOUBLE_EQ(load.magnitude_at(2.0), 2.5);
  EXPECT_DOUBLE_EQ(load.magnitude_at(10.0), 3.0);
}

TEST(ExternalLoad, ARampMovesAFreeBodyAsTheIntegralOfFOverM) {
  Model model = single_material_model({}, 1.0e-4);
  const int sphere = add_sphere_template(model, 0.02);
  ExternalLoad load;
  load.clump_id = 0;
  load.direction = Vec3(0.0, 3.0, 4.0).normalized();
  load.rate = 0.6;  // N/s
  model.loads.push_back(load);
  World world(std::move(model));
  world.add_clump({sphere, Pose{}, Vec3::Zero(), Vec3::Zero()});
  const double m = world.model().templates[0].mass;
  for (int i = 0; i < 10000; ++i) world.step();  // 1 s
  // x(t) = rate t^3 / (6 m) along the direction; the explicit step lags by O(dt / t).
  const double expected = 0.6 * 1.0 / (6.0 * m);
  const Vec3 x = world.particles().position[0];
  EXPECT_NEAR(x.dot(load.direction), expected, 3e-4 * expected + 1e-12);
  EXPECT_NEAR((x - x.dot(load.direction) * load.direction).norm(), 0.0, 1e-12);
  EXPECT_NEAR(world.particles().angular_velocity[0].norm(), 0.0, 1e-12);  // at the centre: no torque
}

TEST(ExternalLoad, ALeverGivesItsTorqueAndAWorldHeightItsOwn) {
  for (const bool at_height : {false, true}) {
    Model model = single_material_model({}, 1.0e-5);
    const int sphere = add_sphere_template(model, 0.02);
    ExternalLoad load;
    load.clump_id = 0;
    load.direction = Vec3::UnitX();
    load.initial_force = 0.1;  // N, constant (rate 0)
    if (at_height) {
      load.at_world_height = true;
      load.world_height = 0.5 - 0.01;  // 10 mm below the centre
    } else {
      load.body_point = Vec3(0.0, 0.0, 0.01);  // 10 mm above the centre
    }
    model.loads.push_back(load);
    World world(std::move(model));
    world.add_clump({sphere, Pose{Vec3(0, 0, 0.5), Quat::Identity()}, Vec3::Zero(), Vec3::Zero()});
    const double inertia = world.model().templates[0].principal_inertia.y();
    for (int i = 0; i < 100; ++i) world.step();  // 1 ms: the body turns by ~1e-5 rad, the lever barely
    // (r x F).y = r_z F_x: +0.001 N m above the centre, -0.001 below.
    const double torque = (at_height ? -0.01 : 0.01) * 0.1;
    EXPECT_NEAR(world.particles().angular_velocity[0].y(), torque / inertia * 1.0e-3,
                1e-3 * std::abs(torque / inertia * 1e-3));
  }
}

std::string run_text(const std::string& text) {
  const auto dir = temp_dir();
  const Scene scene = load_scene(write_file(dir, "slide.yaml", text));
  RunOptions options;
  options.out_dir = (dir / "out").string();
  options.on_message = [](const std::string&) {};
  return run_scene(scene, options).results_path;
}

SlideSettings settings_of(const std::string& text) {
  const auto dir = temp_dir();
  const Scene scene = load_scene(write_file(dir, "s.yaml", text));
  SlideSettings s;
  s.load = scene.model.loads.at(0);
  return s;
}

TEST(SlideOnset, ASpherePulledAtItsContactSlidesAtItsStaticFriction) {
  const double sf = 0.3;
  const std::string text = pulled_sphere_scene(sf, 0.05, "at_height: 0.0", 3.0);
  const SlideOnset onset = slide_onset(run_text(text), settings_of(text));
  ASSERT_TRUE(onset.moved);
  EXPECT_FALSE(onset.rolled) << onset.rotation_deg;
  // m = 1048 x 4/3 pi 0.02^3 = 0.0351 kg, G = 0.3445 N: sliding begins at F = sf G (t = 1.23 s); past it
  // the body accelerates at (F - sf G) / m, so 1 mm of travel takes t1 = (6 m d / rate)^(1/3) = 0.128 s
  // more, and the pull has grown by rate t1 = 0.0128 N: Eq 17 reads sf + 0.0372. One frame (5 ms) adds at
  // most 0.0015; the tangential spring's pre-slip shortens t1 slightly.
  const double m = 1048.0 * 4.0 / 3.0 * M_PI * std::pow(0.02, 3);
  const double bias = 0.1 * std::cbrt(6.0 * m * 0.001 / 0.1) / (m * 9.81);
  EXPECT_NEAR(onset.weight, m * 9.81, 1e-3 * m * 9.81);
  EXPECT_GT(onset.friction, sf + bias - 0.006);
  EXPECT_LT(onset.friction, sf + bias + 0.003);
}

TEST(SlideOnset, ASpherePulledAtItsCentreRollsAtItsRollingFriction) {
  // Pulled at the centre, the lever about the contact is r: it rolls once F r > mu_r G r (the EDEM
  // rolling model), at F / G = mu_r = 0.1, far below its static friction 0.5, and the report says so.
  const std::string text = pulled_sphere_scene(0.5, 0.1, "at: [0, 0, 0]", 2.0);
  const SlideOnset onset = slide_onset(run_text(text), settings_of(text));
  ASSERT_TRUE(onset.moved);
  EXPECT_TRUE(onset.rolled) << onset.rotation_deg;
  EXPECT_GT(onset.friction, 0.1);
  EXPECT_LT(onset.friction, 0.2);
}

TEST(SlideOnset, ErrorsNameTheFileAndTheClump) {
  try {
    slide_onset("/nonexistent/results.h5", {});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/results.h5: no such file"));
  }
  const std::string text = pulled_sphere_scene(0.3, 0.05, "at_height: 0.0", 0.05);
  SlideSettings s = settings_of(text);
  s.load.clump_id = 7;
  try {
    slide_onset(run_text(text), s);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("no frame holds clump 7"));
  }
}

TEST(SceneLoads, BadLoadsAreNamed) {
  const std::string base = pulled_sphere_scene(0.3, 0.05, "at_height: 0.0", 0.1);
  auto replaced = [&](const std::string& load) {
    std::string t = base;
    const auto at = t.find("  - {clump: 0");
    const auto end = t.find('\n', at);
    return t.replace(at, end - at, load);
  };
  const struct {
    std::string load, message;
  } cases[] = {
      {"  - {clump: 1, direction: [1, 0, 0], rate: 0.1}",
       "loads[0].clump: expected the id of a clump the scene creates (0..0"},
      {"  - {clump: 0, direction: [0, 0, 0], rate: 0.1}", "loads[0].direction: expected a non-zero direction"},
      {"  - {clump: 0, direction: [1, 0, 0], rate: -1}", "loads[0].rate"},
      {"  - {clump: 0, direction: [1, 0, 0], rate: 0}", "expected a load that is not zero for ever"},
      {"  - {clump: 0, direction: [1, 0, 0], rate: 1, initial: 2, max: 1}", "loads[0].max: expected max >= initial"},
      {"  - {clump: 0, direction: [1, 0, 0], rate: 1, at: [0, 0, 0], at_height: 0}", "not both"},
      {"  - {clump: 0, direction: [1, 0, 0], rate: 1, push: 2}", "unknown key 'push'"},
  };
  for (const auto& c : cases) {
    const SceneFailure f = scene_error_of(replaced(c.load));
    EXPECT_THAT(f.message, HasSubstr(f.file)) << c.load;
    EXPECT_THAT(f.message, HasSubstr("line 11:")) << c.load;
    EXPECT_THAT(f.message, HasSubstr(c.message)) << c.load;
  }
}

}  // namespace
}  // namespace spudsim
