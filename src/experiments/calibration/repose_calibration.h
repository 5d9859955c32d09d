#pragma once
// The repose-angle calibration of rolling friction (paper Figs 7-8, Eq 19): a sweep of a drum scene over
// RF values with replicate seeds (experiments/sweep.h, in parallel), each heap's angle measured from its
// last frame both ways (repose_angle.h), the line angle = a + b RF fitted with runs as the units, and its
// inversion for a measured angle with Fieller's interval (line_fit.h). When the slope is not significantly
// different from zero the inversion is unbounded and the report says the repose angle cannot calibrate RF.
#include <cstdint>
#include <string>
#include <vector>

#include "experiments/calibration/line_fit.h"
#include "experiments/calibration/repose_angle.h"
#include "experiments/sweep.h"

namespace spudsim {

struct ReposeCalibrationSpec {
  SweepSpec sweep;                // scene, parameter (default the potato pair's RF), values, replicates, ...
  ReposeSettings settings;        // the drum's axis and the floor
  double measured_angle = 24.72;  // deg, to invert (the paper's bench angle)
  int measured_count = 4;         // angles averaged into it (the paper's four: two directions, two sides)
  double level = 0.95;
};

struct ReposeRun {
  std::string value;  // as typed
  double x = 0.0;     // the value as a number
  std::uint64_t seed = 0;
  bool measured = false;  // the run finished and its heap was measured
  std::string error;      // why not
  double time = 0.0;      // s, of the frame measured
  ReposeMeasurement angles;
};

struct ReposeFit {
  bool fitted = false;  // at least 3 measured runs with two distinct values
  std::string error;
  LineFit line;
  Interval slope_ci;
  InversePrediction inverse;  // of measured_angle
};

struct ReposeCalibration {
  std::vector<ReposeRun> runs;  // plan order
  ReposeFit paper, envelope;    // one per angle method
  bool stopped = false;
};

// The default sweep: interactions[0].rolling_friction over 0.01, 0.04, 0.07, 0.10, 0.13, 2 replicates.
ReposeCalibrationSpec default_repose_spec(const std::string& scene, const std::string& out_dir);

// Runs the sweep (SweepRunOptions as run_sweep takes them), measures, fits, inverts.
ReposeCalibration calibrate_repose(const ReposeCalibrationSpec& spec, const SweepRunOptions& options);

// The measurement and fit of already finished runs (their folders hold results.h5).
ReposeCalibration measure_and_fit(const ReposeCalibrationSpec& spec, const std::vector<SweepRecord>& records);

// out_dir/repose.csv (one row per run: value, seed, status, the four angles of each method and their
// means), out_dir/repose.md (the table against the paper, the fitted lines with intervals, the inversion)
// and out_dir/repose.json (the same numbers). Returns the paths. Throws std::runtime_error if unwritable.
std::vector<std::string> write_repose_report(const ReposeCalibrationSpec& spec, const ReposeCalibration& c);

}  // namespace spudsim
