#pragma once
// `spudsim calibrate all`: every calibration device of the paper (Figs 4-8, Tables 1-3) on every plate it
// was measured on, each as its own sweep of the pair coefficient the device responds to, and one table of
// what each gives against the bench: the device's reading at the coefficient the paper's simulations used
// (Table 4), and the coefficient whose reading equals the bench's (the line reading = a + b coefficient
// over all runs, inverted with Fieller's interval, line_fit.h). Each device also writes its own report
// in its folder (out_dir/<device>_<plate>/).
//
// Bench values: the washed-potato columns of Tables 1 and 3 (the baseline's potato-potato SF 0.483 is
// the washed one, src/core/material.cpp), both columns shown; Table 2 has one. Where Table 4 has no value
// (soil, potato plates, potato-potato SF: "0.1-1") the scene's own value is the middle of the sweep.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "experiments/calibration/level_stats.h"
#include "experiments/calibration/line_fit.h"
#include "experiments/sweep.h"

namespace spudsim {

enum class CalibrationDevice { slide, drop, incline, repose };
const char* to_string(CalibrationDevice d);

struct SuiteEntry {
  CalibrationDevice device = CalibrationDevice::slide;
  std::string plate;                // steel, plastic, potato, soil; "drum" for the repose angle
  std::string scene;                // file name in the suite's scene folder
  std::string quantity;             // what the device reads, e.g. "SF (Eq 17)"
  std::string parameter;            // the --set key swept
  std::vector<std::string> values;  // the coefficient's values; the second is Table 4's (or the scene's)
  int replicates = 6;
  double bench = 0.0;  // the paper's bench reading (Table 1-3, Fig 8), the column inverted
  double bench_sd = std::numeric_limits<double>::quiet_NaN();
  double bench_other = std::numeric_limits<double>::quiet_NaN();  // the other column (with soil), if any
  int bench_count = 3;                                            // bench measurements averaged
  double table4 = std::numeric_limits<double>::quiet_NaN();       // the coefficient the paper simulated with
};

// The paper's devices and plates: slide on steel, plastic and potato; drop on steel, plastic, soil and
// potato; incline on steel and plastic; the repose drum. Scene files slide_<plate>.yaml and so on.
std::vector<SuiteEntry> paper_calibration_suite();

struct SuiteRow {
  SuiteEntry entry;
  std::string out_dir;
  std::vector<double> given, measured;  // one per run read (the coefficient, the reading)
  LevelStats at_middle;                 // readings at values[1] (Table 4's or the scene's value)
  bool fitted = false;
  std::string error;  // why no fit
  LineFit line;
  InversePrediction inverse;         // the coefficient whose reading is the bench's
  std::vector<std::string> reports;  // the device report's files
};

struct SuiteSpec {
  std::string scene_dir = "scenes/calibration";
  std::string out_dir = "out/calibration";
  double replicate_scale = 1.0;  // replicates x scale, at least 2 per value
  int jobs = 0;
  double level = 0.95;
  std::vector<SuiteEntry> entries = paper_calibration_suite();
};

struct SuiteResult {
  std::vector<SuiteRow> rows;
  bool stopped = false;
};

// Every entry's scene exists and loads with each value (SceneError names the file and key;
// std::runtime_error a missing scene file).
void validate_calibration_suite(const SuiteSpec& spec);
// Runs every entry in turn (each a parallel sweep), after validate_calibration_suite.
SuiteResult run_calibration_suite(const SuiteSpec& spec, const SweepRunOptions& options);

// The fit of a row's points (fills fitted, error, line, inverse and at_middle from given/measured).
void fit_suite_row(SuiteRow& row, double level);

// out_dir/calibration.csv, calibration.md, calibration.json: one row per entry. Returns the paths.
std::vector<std::string> write_suite_report(const SuiteSpec& spec, const SuiteResult& r);

}  // namespace spudsim
