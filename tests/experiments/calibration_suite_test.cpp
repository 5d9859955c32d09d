// `spudsim calibrate all` (experiments/calibration/calibration_suite.h, render/plots/calibration_plot.h): the
// paper's devices and plates all have scenes that load; a row's line and inversion come back from known
// points; the table and its plot are written; a missing scene is named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "experiments/calibration/calibration_suite.h"
#include "render/frames/png_reader.h"
#include "render/plots/calibration_plot.h"
#include "test_support.h"

namespace spudsim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CalibrationSuite, EveryDeviceAndPlateOfThePaperHasAScene) {
  SuiteSpec spec;
  spec.scene_dir = std::string(SPUDSIM_SOURCE_DIR) + "/scenes/calibration";
  ASSERT_EQ(spec.entries.size(), 10u);  // slide x3, drop x4, incline x2, repose
  int slides = 0, drops = 0, inclines = 0;
  for (const SuiteEntry& e : spec.entries) {
    slides += e.device == CalibrationDevice::slide;
    drops += e.device == CalibrationDevice::drop;
    inclines += e.device == CalibrationDevice::incline;
    ASSERT_GE(e.values.size(), 2u) << e.scene;
    if (std::isfinite(e.table4)) {
      EXPECT_EQ(std::stod(e.values[1]), e.table4) << e.scene;  // the middle value
    }
    // Each scene loads with its middle value (validate_calibration_suite loads every value: 3 times as long).
    EXPECT_NO_THROW(load_scene(spec.scene_dir + "/" + e.scene, {e.parameter + "=" + e.values[1]})) << e.scene;
  }
  EXPECT_EQ(slides, 3);
  EXPECT_EQ(drops, 4);
  EXPECT_EQ(inclines, 2);
}

TEST(CalibrationSuite, AMissingSceneIsNamedBeforeAnythingRuns) {
  SuiteSpec spec;
  spec.scene_dir = temp_dir().string();
  try {
    validate_calibration_suite(spec);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr(spec.scene_dir + "/slide_steel.yaml: no such scene file"));
  }
}

SuiteRow synthetic_row(double a, double b, double bench) {
  SuiteRow row;
  row.entry = paper_calibration_suite().front();
  row.entry.values = {"0.3", "0.445", "0.6"};
  row.entry.bench = bench;
  row.entry.bench_count = 0;  // exact: only the line's own uncertainty
  const double noise[] = {0.004, -0.003, 0.001, -0.002, 0.003, -0.001};
  int k = 0;
  for (const double x : {0.3, 0.445, 0.6})
    for (int r = 0; r < 2; ++r) {
      row.given.push_back(x);
      row.measured.push_back(a + b * x + noise[k++]);
    }
  return row;
}

TEST(CalibrationSuite, ARowRecoversItsLineAndTheCoefficientForTheBench) {
  SuiteRow row = synthetic_row(0.02, 1.0, 0.455);
  fit_suite_row(row, 0.95);
  ASSERT_TRUE(row.fitted) << row.error;
  EXPECT_NEAR(row.line.slope, 1.0, 0.03);
  EXPECT_NEAR(row.line.intercept, 0.02, 0.015);
  ASSERT_TRUE(row.inverse.bounded);
  EXPECT_NEAR(row.inverse.x, 0.435, 0.005);  // (0.455 - 0.02) / 1
  EXPECT_LT(row.inverse.interval.lower, row.inverse.x);
  EXPECT_GT(row.inverse.interval.upper, row.inverse.x);
  EXPECT_EQ(row.at_middle.n, 2);
  EXPECT_NEAR(row.at_middle.mean, 0.02 + 0.445 + (0.001 - 0.002) / 2, 1e-12);

  SuiteRow flat = synthetic_row(0.4, 0.0, 0.455);  // a reading that ignores the coefficient
  fit_suite_row(flat, 0.95);
  ASSERT_TRUE(flat.fitted);
  EXPECT_FALSE(flat.inverse.bounded);

  SuiteRow empty;
  empty.entry = paper_calibration_suite().front();
  fit_suite_row(empty, 0.95);
  EXPECT_FALSE(empty.fitted);
  EXPECT_FALSE(empty.error.empty());
}

TEST(CalibrationSuite, TheTableAndItsPlotAreWritten) {
  SuiteSpec spec;
  spec.out_dir = (temp_dir() / "calibration").string();
  SuiteResult result;
  result.rows.push_back(synthetic_row(0.02, 1.0, 0.455));
  result.rows.push_back(synthetic_row(0.4, 0.0, 0.455));
  result.rows.back().entry = paper_calibration_suite()[3];  // drop steel
  for (SuiteRow& row : result.rows) fit_suite_row(row, 0.95);
  const std::vector<std::string> files = write_suite_report(spec, result);
  ASSERT_EQ(files.size(), 3u);
  const std::string md = text_of(files[1]);
  EXPECT_THAT(md, HasSubstr("| slide | steel | SF (Eq 17) | 0.455 (0.42) | 0.445 |"));
  EXPECT_THAT(md, HasSubstr("(unbounded)"));
  const std::string csv = text_of(files[0]);
  EXPECT_THAT(csv, HasSubstr("device,plate,quantity,"));
  EXPECT_THAT(csv, HasSubstr("slide,steel,SF (Eq 17),interactions[0].static_friction,0.455,"));
  const std::string png = plot_calibration_summary(files[0], spec.out_dir);
  const Image image = read_png(png);
  EXPECT_EQ(image.width, 1000);
  EXPECT_EQ(image.height, 560);
  EXPECT_THAT(text_of(spec.out_dir + "/calibration.gp"), HasSubstr("($10 / $5)"));
  try {
    plot_calibration_summary(files[0], spec.out_dir, "no-such-gnuplot-binary");
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_THAT(e.what(), HasSubstr("gnuplot-nox"));
  }
}

}  // namespace
}  // namespace spudsim
