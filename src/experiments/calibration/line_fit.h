#pragma once
// The straight line of a calibration (paper Eq 19: repose angle = 253.43 RF + 19.01) by least squares,
// with the intervals a user needs to trust it, and its inversion for a measured response with Fieller's
// interval (the calibration interval of classical inverse regression: Draper & Smith, Applied Regression
// Analysis, 3rd ed., section 3.2).
#include <vector>

namespace spudsim {

struct Interval {
  double lower = 0.0, upper = 0.0;
};

struct LineFit {
  int n = 0;               // points
  double intercept = 0.0;  // a in y = a + b x
  double slope = 0.0;      // b
  double se_intercept = 0.0, se_slope = 0.0;
  double residual_sd = 0.0;  // s, on n - 2 degrees of freedom
  double x_mean = 0.0, y_mean = 0.0;
  double sxx = 0.0;  // sum of (x - x_mean)^2
  double r_squared = 0.0;
  double slope_t = 0.0;  // b / se(b)
  double slope_p = 1.0;  // two-sided p of "slope = 0" (t on n - 2 df)
};

// Throws std::invalid_argument naming the problem: x and y of different lengths, fewer than 3 points
// (no residual degree of freedom for an interval), non-finite values, or every x equal.
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

// Two-sided intervals at `level` (e.g. 0.95) from Student's t on n - 2 df.
Interval slope_interval(const LineFit& f, double level = 0.95);
Interval intercept_interval(const LineFit& f, double level = 0.95);

// The x at which the line gives y0: x0 = (y0 - a) / b, and the set of x whose line value is consistent
// with y0 at `level` (Fieller):
//   (y0 - a - b x)^2 <= t^2 s^2 (1/m + 1/n + (x - x_mean)^2 / Sxx),
// with m the number of measurements averaged into y0 (m = 0: y0 is taken as exact, only the line's own
// uncertainty counts). With g = t^2 s^2 / (b^2 Sxx) < 1 the set is a bounded interval about x0; with
// g >= 1 the slope is not significantly different from zero at that level and the set is unbounded:
// then the response cannot calibrate x, and `bounded` says so.
struct InversePrediction {
  double x = 0.0;        // point estimate (NaN when the slope is exactly zero)
  bool bounded = false;  // g < 1: `interval` is the calibration interval
  Interval interval;     // meaningful only when bounded
  double g = 0.0;        // t^2 s^2 / (b^2 Sxx): the slope's relative uncertainty squared, times t^2
};
InversePrediction invert_line(const LineFit& f, double y0, int m = 0, double level = 0.95);

}  // namespace spudsim
