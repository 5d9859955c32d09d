// The inclined-plane device (experiments/calibration/incline_onset.h): a ball with rolling friction mu_r
// starts to roll where tan(theta) = mu_r; a tripod, which cannot roll, holds below its friction angle; bad
// input is named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/calibration/incline_onset.h"
#include "io/scene.h"
#include "run/runner.h"
#include "test_support.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;

// A steel plate tilting about y at 2 degrees/s, one clump of `template_text` dropped 1 mm onto it.
std::string incline_scene(const std::string& template_text, double rolling_friction, double duration) {
  return "materials: {builtin: paper_table4}\n"
         "interactions:\n"
         "  - {pair: [potato, steel], restitution: 0.3, static_friction: 0.5, rolling_friction: " +
         std::to_string(rolling_friction) +
         "}\n"
         "templates:\n"
         "  body: {material: potato, spheres: " +
         template_text +
         "}\n"
         "parts:\n"
         "  - {name: plate, material: steel, mesh: {rectangle: {size: [0.6, 0.4]}},\n"
         "     motion: {type: rotating, pivot: [0, 0, 0], axis: [0, 1, 0], rate: 0.0349066}}\n"
         "particles:\n"
         "  - {template: body, position: [0, 0, 0.021]}\n"
         "simulation: {dt: 1.0e-4, duration: " +
         std::to_string(duration) + ", output_interval: 0.02}\n";
}

std::string run_scene_text(const std::string& text) {
  const auto dir = temp_dir();
  const Scene scene = load_scene(write_file(dir, "incline.yaml", text));
  RunOptions options;
  options.out_dir = (dir / "out").string();
  options.on_message = [](const std::string&) {};
  return run_scene(scene, options).results_path;
}

TEST(InclineOnset, ABallRollsWhereTanThetaIsItsRollingFriction) {
  const double mu_r = 0.2;  // atan(0.2) = 11.31 degrees, reached at 5.65 s
  // Past the onset the ball accelerates at 5/7 g (sin theta - mu_r cos theta), about 0.25 t m/s^2 at this
  // tilt rate, and passes 0.01 m/s 0.28 s (0.57 degrees) later; one frame (0.02 s) adds 0.04 degrees.
  const InclineOnset onset =
      incline_onset(run_scene_text(incline_scene("[[0, 0, 0, 0.02]]", mu_r, 7.0)), InclineSettings{});
  ASSERT_TRUE(onset.moved);
  const double expected = std::atan(mu_r) * 180.0 / M_PI;
  EXPECT_GT(onset.angle_deg, expected - 0.3);
  EXPECT_LT(onset.angle_deg, expected + 1.0);
}

TEST(InclineOnset, ATripodHoldsBelowItsFrictionAngle) {
  // Three spheres in a triangle cannot roll; with static friction 0.5 it slides at 26.6 degrees, beyond
  // the 10 degrees the plate reaches in 5 s.
  const std::string tripod = "[[0.012, 0, 0, 0.01], [-0.006, 0.0104, 0, 0.01], [-0.006, -0.0104, 0, 0.01]]";
  const InclineOnset onset = incline_onset(run_scene_text(incline_scene(tripod, 0.0, 5.0)), {});
  EXPECT_FALSE(onset.moved);
  EXPECT_NEAR(onset.final_tilt_deg, 10.0, 0.05);
  EXPECT_LT(onset.travel, 0.01);
}

TEST(InclineOnset, ErrorsNameTheFile) {
  try {
    incline_onset("/nonexistent/results.h5", {});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/results.h5: no such file"));
  }
  InclineSettings s;
  s.settle_time = 100.0;
  try {
    incline_onset(run_scene_text(incline_scene("[[0, 0, 0, 0.02]]", 0.2, 0.1)), s);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("no frame after the settle time"));
  }
}

}  // namespace
}  // namespace spudsim
