#include "experiments/calibration/line_fit.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "stats/statistics.h"

namespace spudsim {
namespace {

double t_two_sided(double level, int df) {
  if (!(level > 0.0 && level < 1.0))
    throw std::invalid_argument("interval level must lie in (0, 1), not " + std::to_string(level));
  return student_t_quantile(0.5 + level / 2.0, double(df));
}

}  // namespace

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size())
    throw std::invalid_argument("line fit: " + std::to_string(x.size()) + " x values but " + std::to_string(y.size()) +
                                " y values");
  if (x.size() < 3)
    throw std::invalid_argument("line fit: " + std::to_string(x.size()) +
                                " points; at least 3 are needed for an interval (n - 2 degrees of freedom)");
  LineFit f;
  f.n = int(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
      throw std::invalid_argument("line fit: point " + std::to_string(i) + " is not finite");
    f.x_mean += x[i];
    f.y_mean += y[i];
  }
  f.x_mean /= f.n;
  f.y_mean /= f.n;
  double sxy = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double dx = x[i] - f.x_mean, dy = y[i] - f.y_mean;
    f.sxx += dx * dx;
    sxy += dx * dy;
    syy += dy * dy;
  }
  if (!(f.sxx > 0.0)) throw std::invalid_argument("line fit: every x is the same; the slope is undefined");
  f.slope = sxy / f.sxx;
  f.intercept = f.y_mean - f.slope * f.x_mean;
  const double sse = std::max(0.0, syy - f.slope * sxy);
  const int df = f.n - 2;
  f.residual_sd = std::sqrt(sse / df);
  f.se_slope = f.residual_sd / std::sqrt(f.sxx);
  f.se_intercept = f.residual_sd * std::sqrt(1.0 / f.n + f.x_mean * f.x_mean / f.sxx);
  f.r_squared = syy > 0.0 ? 1.0 - sse / syy : 1.0;
  if (f.se_slope > 0.0) {
    f.slope_t = f.slope / f.se_slope;
    f.slope_p = 2.0 * student_t_cdf(-std::abs(f.slope_t), double(df));
  } else {
    f.slope_t = f.slope != 0.0 ? std::copysign(std::numeric_limits<double>::infinity(), f.slope) : 0.0;
    f.slope_p = f.slope != 0.0 ? 0.0 : 1.0;
  }
  return f;
}

Interval slope_interval(const LineFit& f, double level) {
  const double t = t_two_sided(level, f.n - 2);
  return {f.slope - t * f.se_slope, f.slope + t * f.se_slope};
}

Interval intercept_interval(const LineFit& f, double level) {
  const double t = t_two_sided(level, f.n - 2);
  return {f.intercept - t * f.se_intercept, f.intercept + t * f.se_intercept};
}

InversePrediction invert_line(const LineFit& f, double y0, int m, double level) {
  if (m < 0)
    throw std::invalid_argument("inverse prediction: m = " + std::to_string(m) + " measurements; expected >= 0");
  InversePrediction p;
  const double t = t_two_sided(level, f.n - 2);
  const double b = f.slope, s = f.residual_sd;
  if (b == 0.0) {
    p.x = std::numeric_limits<double>::quiet_NaN();
    p.g = std::numeric_limits<double>::infinity();
    return p;
  }
  p.x = (y0 - f.intercept) / b;
  p.g = t * t * s * s / (b * b * f.sxx);
  if (!(p.g < 1.0)) return p;
  const double c = (m > 0 ? 1.0 / m : 0.0) + 1.0 / f.n;
  const double d0 = p.x - f.x_mean;
  const double half = (t * s / std::abs(b)) * std::sqrt(d0 * d0 / f.sxx + (1.0 - p.g) * c);
  p.bounded = true;
  p.interval = {f.x_mean + (d0 - half) / (1.0 - p.g), f.x_mean + (d0 + half) / (1.0 - p.g)};
  return p;
}

}  // namespace spudsim
