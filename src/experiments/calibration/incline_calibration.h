#pragma once
// The inclined-plane device as a virtual experiment (paper Fig 6, Table 3): replicate potatoes (one per
// seed, dropped in a random orientation) on a tilting plate, for each value of the pair's rolling friction
// (by default the scene's and 0), in parallel (experiments/sweep.h); each run's onset angle
// (incline_onset.h), their mean with a t interval per value, and tan(angle), the RF the inclined-plane
// method reports. The run at mu_r = 0 is what the shape alone holds: a 10-sphere potato does not roll
// like a ball.
#include <string>
#include <vector>

#include "experiments/calibration/incline_onset.h"
#include "experiments/calibration/line_fit.h"
#include "experiments/sweep.h"

namespace spudsim {

struct InclineCalibrationSpec {
  SweepSpec sweep;  // parameter: the plate pair's rolling friction (interactions[0])
  InclineSettings settings;
  double level = 0.95;
  double paper_rf = 0.256, paper_rf_sd = 0.05;  // Table 3, potato-steel (with soil): the bench's value
};

struct InclineRun {
  std::string value;
  std::uint64_t seed = 0;
  bool measured = false;
  std::string error;
  InclineOnset onset;
};

struct InclineLevel {
  std::string value;
  int runs = 0, moved = 0;  // measured runs, and those whose potato moved before the end
  double mean_deg = 0.0;    // over the runs that moved
  Interval mean_ci;         // t interval of the mean (needs 2 or more)
  double sd_deg = 0.0;
  double rf_of_mean = 0.0;  // tan(mean angle)
};

struct InclineCalibration {
  std::vector<InclineRun> runs;
  std::vector<InclineLevel> levels;  // in the sweep's value order
  bool stopped = false;
};

InclineCalibrationSpec default_incline_spec(const std::string& scene, const std::string& out_dir);
InclineCalibration calibrate_incline(const InclineCalibrationSpec& spec, const SweepRunOptions& options);
InclineCalibration measure_incline(const InclineCalibrationSpec& spec, const std::vector<SweepRecord>& records);
// out_dir/incline.csv, incline.md, incline.json; returns the paths.
std::vector<std::string> write_incline_report(const InclineCalibrationSpec& spec, const InclineCalibration& c);

}  // namespace spudsim
