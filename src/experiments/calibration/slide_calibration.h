#pragma once
// The sliding-friction device as a virtual experiment (paper Fig 4, Eq 17, Table 1): replicate potatoes
// (one per seed, dropped onto the plate in a random orientation) pulled horizontally by a slowly growing
// force (the scene's `loads:`), for each value of the pair's static friction given to the contact law,
// in parallel (experiments/sweep.h); each run's Eq 17 friction F / G at the onset (slide_onset.h), their
// mean with a t interval per value over the runs that slid, and the line measured = a + b given over all
// runs that slid, inverted (Fieller) for the bench's Table 1 value: the pair SF that reproduces the bench.
#include <string>
#include <vector>

#include "experiments/calibration/level_stats.h"
#include "experiments/calibration/line_fit.h"
#include "experiments/calibration/slide_onset.h"
#include "experiments/sweep.h"

namespace spudsim {

struct SlideCalibrationSpec {
  SweepSpec sweep;                        // parameter: the plate pair's static friction (interactions[0])
  double displacement_threshold = 0.001;  // m (SlideSettings)
  double rolled_share = 0.5;              // (SlideSettings)
  double level = 0.95;
  double bench_value = 0.455;  // Table 1 to invert: potato-steel, washed (SD 0.041, 3 or more pulls)
  int bench_count = 3;         // measurements averaged into bench_value (the paper's "thrice")
};

struct SlideRun {
  std::string value;
  std::uint64_t seed = 0;
  bool measured = false;  // the potato moved before the run ended
  std::string error;
  SlideOnset onset;
};

struct SlideLevel {
  std::string value;
  // Measured runs; of them, those that slid, those that rolled or tipped, those not at rest at the start.
  int runs = 0, slid = 0, rolled = 0, moving = 0;
  LevelStats friction;  // Eq 17 over the runs that slid
};

struct SlideCalibration {
  std::vector<SlideRun> runs;
  std::vector<SlideLevel> levels;  // in the sweep's value order
  bool fitted = false;             // 3 or more sliding runs over 2 or more values
  std::string fit_error;
  LineFit line;               // measured = a + b given
  InversePrediction inverse;  // the given SF whose measured value is bench_value
  bool stopped = false;
};

// interactions[0].static_friction over 0.3, 0.45 and 0.6 (around Table 1's 0.42-0.53), 6 potatoes each.
SlideCalibrationSpec default_slide_spec(const std::string& scene, const std::string& out_dir);
// The pull (the scene's first load) and |g|, from the scene as the sweep's first job loads it. Throws
// std::runtime_error naming the scene when it has no loads: entry.
SlideSettings slide_settings(const SlideCalibrationSpec& spec);
SlideCalibration calibrate_slide(const SlideCalibrationSpec& spec, const SweepRunOptions& options);
SlideCalibration measure_slide(const SlideCalibrationSpec& spec, const SlideSettings& settings,
                               const std::vector<SweepRecord>& records);
// out_dir/slide.csv, slide.md, slide.json; returns the paths.
std::vector<std::string> write_slide_report(const SlideCalibrationSpec& spec, const SlideCalibration& c);

}  // namespace spudsim
