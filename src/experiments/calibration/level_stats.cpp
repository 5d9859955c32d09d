#include "experiments/calibration/level_stats.h"

#include <cmath>
#include <limits>

#include "stats/statistics.h"

namespace spudsim {

LevelStats level_stats(const std::vector<double>& values, double level) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  LevelStats s;
  s.n = int(values.size());
  s.mean = s.sd = kNaN;
  s.ci = {kNaN, kNaN};
  if (values.empty()) return s;
  double sum = 0.0;
  for (const double v : values) sum += v;
  s.mean = sum / s.n;
  if (s.n < 2) return s;
  double ss = 0.0;
  for (const double v : values) ss += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(ss / (s.n - 1));
  const double half = student_t_quantile(0.5 + level / 2.0, s.n - 1) * s.sd / std::sqrt(double(s.n));
  s.ci = {s.mean - half, s.mean + half};
  return s;
}

}  // namespace spudsim
