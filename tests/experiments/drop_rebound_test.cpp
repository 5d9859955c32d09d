// The drop test (experiments/calibration/drop_rebound.h): a ball, whose impact is central, rebounds to
// e^2 of its fall for the restitution the contact law is given; a potato (off-centre impacts) to less;
// bad input is named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/calibration/drop_rebound.h"
#include "io/scene.h"
#include "run/runner.h"
#include "test_support.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;

std::string drop_scene(double restitution, const std::string& spheres) {
  return "materials: {builtin: paper_table4}\n"
         "interactions:\n"
         "  - {pair: [potato, steel], restitution: " +
         std::to_string(restitution) +
         ", static_friction: 0.445, rolling_friction: 0.0}\n"
         "templates:\n"
         "  body: {material: potato, spheres: " +
         spheres +
         "}\n"
         "parts:\n"
         "  - {name: plate, material: steel, mesh: {rectangle: {size: [1.0, 1.0]}}}\n"
         "particles:\n"
         "  - {template: body, position: [0, 0, 0.63], rotation_deg: {axis: [1, 1, 0], angle: 35}}\n"
         "simulation: {dt: 1.0e-4, duration: 0.75, output_interval: 0.001}\n";
}

DropRebound run_drop(const std::string& text) {
  const auto dir = temp_dir();
  const Scene scene = load_scene(write_file(dir, "drop.yaml", text));
  RunOptions options;
  options.out_dir = (dir / "out").string();
  options.on_message = [](const std::string&) {};
  return drop_rebound(run_scene(scene, options).results_path);
}

TEST(DropRebound, ABallGivesBackTheRestitutionItWasGiven) {
  for (const double e : {0.5, 0.71, 0.9}) {
    const DropRebound r = run_drop(drop_scene(e, "[[0, 0, 0, 0.03]]"));
    ASSERT_TRUE(r.rebounded) << e;
    // 630 mm centre, 30 mm radius, then the Hertz compression of a soft potato at 3.4 m/s (3-4 mm).
    EXPECT_GT(r.drop_height, 0.600);
    EXPECT_LT(r.drop_height, 0.606);
    // The frames are 1 ms apart: the lowest point is found to a few mm, e to about 1 %.
    EXPECT_NEAR(r.restitution, e, 0.02 * e) << e;
  }
}

TEST(DropRebound, ATiltedDumbbellReboundsLowerThanItsPairRestitution) {
  // Two 30 mm spheres 60 mm apart, tilted 35 degrees: one end lands first and the body starts to spin.
  const DropRebound r = run_drop(drop_scene(0.71, "[[-0.03, 0, 0, 0.03], [0.03, 0, 0, 0.03]]"));
  ASSERT_TRUE(r.rebounded);
  EXPECT_LT(r.restitution, 0.71 * 0.95);
  EXPECT_GT(r.restitution, 0.0);
}

TEST(DropRebound, ErrorsNameTheFile) {
  try {
    drop_rebound("/nonexistent/results.h5");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/results.h5: no such file"));
  }
}

}  // namespace
}  // namespace spudsim
