// The repose calibration's pipeline (experiments/calibration/repose_calibration.h) on a tiny drum: the
// sweep runs, every heap is measured, the line is fitted and the report written; runs that cannot be
// measured are named, and too few runs give no fit with a reason.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "experiments/calibration/repose_calibration.h"
#include "test_support.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;

// Twelve 10 mm balls dropped into a steel tube 40 mm in radius on a plate; the tube is lifted from
// 0.3 s to 0.5 s at 0.5 m/s and the balls slump.
const std::string kDrum =
    "materials: {builtin: paper_table4}\n"
    "interactions:\n"
    "  - {pair: [potato, potato], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.05}\n"
    "templates:\n"
    "  ball: {material: potato, spheres: [[0, 0, 0, 0.01]]}\n"
    "parts:\n"
    "  - {name: plate, material: steel, mesh: {rectangle: {size: [0.4, 0.4]}}}\n"
    "  - name: drum\n"
    "    material: steel\n"
    "    mesh: {tube: {radius: 0.04, height: 0.1, segments: 32}}\n"
    "    motion: {type: linear, velocity: [0, 0, 0.5], from: 0.3, until: 0.5}\n"
    "fill:\n"
    "  - {template: ball, count: 12, region: {lo: [-0.027, -0.027, 0.0], hi: [0.027, 0.027, 0.1]}}\n"
    "simulation: {dt: 5.0e-5, duration: 0.8, output_interval: 0.4, seed: 1}\n";

TEST(ReposeCalibration, RunsMeasuresFitsAndReports) {
  const auto dir = temp_dir();
  ReposeCalibrationSpec spec = default_repose_spec(write_file(dir, "drum.yaml", kDrum), (dir / "cal").string());
  spec.sweep.values = {"0.01", "0.3"};
  spec.sweep.replicates = 2;
  spec.sweep.jobs = 2;
  SweepRunOptions options;
  options.executable = SPUDSIM_EXECUTABLE;
  const ReposeCalibration c = calibrate_repose(spec, options);
  ASSERT_EQ(c.runs.size(), 4u);
  for (const ReposeRun& r : c.runs) {
    ASSERT_TRUE(r.measured) << r.error;
    EXPECT_NEAR(r.time, 0.8, 1e-9);
    EXPECT_GT(r.angles.height, 0.0);
    EXPECT_LT(r.angles.height, 0.1);
    EXPECT_TRUE(std::isfinite(r.angles.paper_mean_deg));
    EXPECT_GT(r.angles.paper_mean_deg, 0.0);
    EXPECT_LT(r.angles.paper_mean_deg, 60.0);
  }
  EXPECT_TRUE(c.paper.fitted) << c.paper.error;
  EXPECT_EQ(c.paper.line.n, 4);

  const std::vector<std::string> paths = write_repose_report(spec, c);
  ASSERT_EQ(paths.size(), 3u);
  std::ifstream csv(paths[0]);
  std::string line;
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 5);  // header + 4 runs
  std::ostringstream md;
  md << std::ifstream(paths[1]).rdbuf();
  EXPECT_THAT(md.str(), HasSubstr("### Paper method"));
  EXPECT_THAT(md.str(), HasSubstr("paper Eq 19"));
}

TEST(ReposeCalibration, UnmeasurableRunsAreNamedAndTooFewGiveNoFit) {
  const auto dir = temp_dir();
  ReposeCalibrationSpec spec = default_repose_spec("drum.yaml", dir.string());
  SweepRecord missing;
  missing.value = "0.01";
  missing.seed = 1;
  missing.result.status = JobStatus::kOk;
  missing.out_dir = (dir / "nothing_here").string();
  SweepRecord failed = missing;
  failed.value = "0.05";
  failed.result.status = JobStatus::kFailed;
  failed.log_path = "log.txt";
  const ReposeCalibration c = measure_and_fit(spec, {missing, failed});
  ASSERT_EQ(c.runs.size(), 2u);
  EXPECT_FALSE(c.runs[0].measured);
  EXPECT_THAT(c.runs[0].error, HasSubstr("results.h5: no such file"));
  EXPECT_THAT(c.runs[1].error, HasSubstr("run failed (see log.txt)"));
  EXPECT_FALSE(c.paper.fitted);
  EXPECT_THAT(c.paper.error, HasSubstr("0 measured runs"));
  EXPECT_THAT(c.paper.error, HasSubstr("at least 3 runs at 2 or more values"));
}

}  // namespace
}  // namespace spudsim
