#include "experiments/diagnosis/joint_fit.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "stats/statistics.h"

namespace spudsim {

double profile_deviance(const MagnitudeEstimate& e, double m) {
  const auto& p = e.profile;
  if (p.empty()) throw std::invalid_argument(e.effect + ": an empty likelihood profile");
  if (m <= p.front().first) return p.front().second;
  if (m >= p.back().first) return p.back().second;
  const auto hi = std::lower_bound(p.begin(), p.end(), m, [](const auto& point, double x) { return point.first < x; });
  const auto lo = hi - 1;
  const double w = (m - lo->first) / (hi->first - lo->first);
  return lo->second + w * (hi->second - lo->second);
}

JointMagnitude joint_magnitude(const std::vector<MagnitudeEstimate>& per_condition, double level) {
  if (per_condition.empty()) throw std::invalid_argument("joint_magnitude: no conditions");
  JointMagnitude j;
  j.effect = per_condition.front().effect;
  j.conditions = int(per_condition.size());
  int df2 = 0;
  for (const MagnitudeEstimate& e : per_condition) {
    if (e.effect != j.effect)
      throw std::invalid_argument("joint_magnitude: estimates of " + j.effect + " and " + e.effect);
    if (e.profile.empty()) throw std::invalid_argument(e.effect + ": an empty likelihood profile");
    df2 += e.interval_dispersion_df;
  }
  // ds: the summed deviance on phi's scale (the evidence); is: on each condition's interval scale.
  std::vector<double> ms, ds, is;
  for (const auto& point : per_condition.front().profile) {
    double d = 0.0, i = 0.0;
    for (const MagnitudeEstimate& e : per_condition) {
      const double dev = profile_deviance(e, point.first);
      d += dev;
      i += dev * e.dispersion / e.interval_dispersion;
    }
    ms.push_back(point.first);
    ds.push_back(d);
    is.push_back(i);
  }
  const std::size_t n = ms.size();
  std::size_t best = std::size_t(std::min_element(ds.begin(), ds.end()) - ds.begin());
  double d_min = ds[best];
  j.magnitude = ms[best];
  if (best > 0 && best + 1 < n) {  // a parabola through the best point and its neighbours
    const double h = ms[best + 1] - ms[best];
    const double curvature = ds[best + 1] - 2.0 * ds[best] + ds[best - 1];
    if (curvature > 0.0 && std::abs(ms[best] - ms[best - 1] - h) < 1e-9 * (1.0 + h)) {
      const double shift = 0.5 * h * (ds[best - 1] - ds[best + 1]) / curvature;
      j.magnitude = ms[best] + shift;
      d_min = ds[best] - 0.25 * (ds[best - 1] - ds[best + 1]) * shift / h;
    }
  }
  for (double& d : ds) d -= d_min;
  j.likelihood_ratio = std::max(0.0, ds.front());
  j.qaic_gain = j.likelihood_ratio - 2.0;
  // The interval, on the interval scale: each condition's deviance over its magnitude direction's
  // dispersion (response_fit.h), F on their summed df.
  const std::size_t best_i = std::size_t(std::min_element(is.begin(), is.end()) - is.begin());
  const double i_min = is[best_i];
  for (double& v : is) v -= i_min;
  j.critical = interval_critical(level, df2);
  // Ends: the first grid point on each side beyond the critical value, interpolated.
  j.lower = ms.front();
  for (std::size_t i = best_i; i-- > 0;)
    if (is[i] > j.critical) {
      j.lower = ms[i] + (ms[i + 1] - ms[i]) * (is[i] - j.critical) / (is[i] - is[i + 1]);
      j.lower_bounded = true;
      break;
    }
  j.upper = ms.back();
  for (std::size_t i = best_i + 1; i < n; ++i)
    if (is[i] > j.critical) {
      j.upper = ms[i - 1] + (ms[i] - ms[i - 1]) * (j.critical - is[i - 1]) / (is[i] - is[i - 1]);
      j.upper_bounded = true;
      break;
    }
  j.lower = std::min(j.lower, j.magnitude);
  j.upper = std::max(j.upper, j.magnitude);
  return j;
}

}  // namespace spudsim
