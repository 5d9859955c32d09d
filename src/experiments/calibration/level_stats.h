#pragma once
// The mean of one measured number over the replicate runs of one level, with its t interval: the
// replicate run is the unit, as everywhere in the calibration lab.
#include <vector>

#include "experiments/calibration/line_fit.h"

namespace spudsim {

struct LevelStats {
  int n = 0;
  double mean = 0.0;  // NaN when n = 0
  double sd = 0.0;    // NaN when n < 2
  Interval ci;        // two-sided at `level` (t on n - 1 df); NaN ends when n < 2
};

LevelStats level_stats(const std::vector<double>& values, double level = 0.95);

}  // namespace spudsim
