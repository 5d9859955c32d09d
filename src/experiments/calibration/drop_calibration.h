#pragma once
// The drop test as a virtual experiment (paper Fig 5, Eq 18, Table 2): replicate potatoes (one per seed,
// released in a random orientation) over a plate, for each value of the pair's restitution given to the
// contact law, in parallel (experiments/sweep.h); each run's measured e = sqrt(h / H) (drop_rebound.h) and
// their mean with a t interval per value. A multi-sphere potato rebounds lower than its pair restitution:
// an off-centre impact turns part of the fall into spin, which the rebound height does not count.
#include <string>
#include <vector>

#include "experiments/calibration/drop_rebound.h"
#include "experiments/calibration/level_stats.h"
#include "experiments/sweep.h"

namespace spudsim {

struct DropCalibrationSpec {
  SweepSpec sweep;  // parameter: the plate pair's restitution (interactions[0])
  double level = 0.95;
};

struct DropRun {
  std::string value;
  std::uint64_t seed = 0;
  bool measured = false;
  std::string error;
  DropRebound rebound;
};

struct DropLevel {
  std::string value;
  int runs = 0;  // measured runs
  LevelStats e;  // of the rebounds' e
};

struct DropCalibration {
  std::vector<DropRun> runs;
  std::vector<DropLevel> levels;  // in the sweep's value order
  bool stopped = false;
};

// interactions[0].restitution over 0.5, 0.71 (Table 4's potato-steel) and 0.9, 6 potatoes each.
DropCalibrationSpec default_drop_spec(const std::string& scene, const std::string& out_dir);
DropCalibration calibrate_drop(const DropCalibrationSpec& spec, const SweepRunOptions& options);
DropCalibration measure_drop(const DropCalibrationSpec& spec, const std::vector<SweepRecord>& records);
// out_dir/drop.csv, drop.md, drop.json; returns the paths.
std::vector<std::string> write_drop_report(const DropCalibrationSpec& spec, const DropCalibration& c);

}  // namespace spudsim
