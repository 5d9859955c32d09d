#include "experiments/anova.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "stats/statistics.h"

namespace spudsim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void check_alpha(double alpha, const char* function) {
  if (!(alpha > 0.0 && alpha < 1.0)) {
    std::ostringstream msg;
    msg << function << ": alpha must be in (0, 1), got " << alpha;
    throw std::invalid_argument(msg.str());
  }
}

// Fills F, p, F crit and eta^2 from the three rows.
void finish(OneWayAnova& a) {
  a.between.ms = a.between.ss / a.between.df;
  a.within.ms = a.within.ss / a.within.df;
  a.total.ms = a.total.ss / a.total.df;
  if (a.within.ss > 0.0) {
    a.f = a.between.ms / a.within.ms;
    a.p_value = f_survival(a.f, a.between.df, a.within.df);
  } else if (a.between.ss > 0.0) {
    a.f = std::numeric_limits<double>::infinity();
    a.p_value = 0.0;
  } else {
    a.f = kNaN;  // every sample equal: no variation to test
    a.p_value = kNaN;
  }
  a.f_crit = f_critical(a.alpha, a.between.df, a.within.df);
  a.significant = a.p_value < a.alpha;  // false for NaN
  a.eta_squared = a.total.ss > 0.0 ? a.between.ss / a.total.ss : kNaN;
}

}  // namespace

OneWayAnova anova_table(double ss_between, int df_between, double ss_within, int df_within, double alpha) {
  check_alpha(alpha, "anova_table");
  if (!(ss_between >= 0.0 && ss_within >= 0.0 && std::isfinite(ss_between) && std::isfinite(ss_within))) {
    std::ostringstream msg;
    msg << "anova_table: sums of squares must be finite and >= 0, got " << ss_between << " and " << ss_within;
    throw std::invalid_argument(msg.str());
  }
  if (df_between < 1 || df_within < 1) {
    std::ostringstream msg;
    msg << "anova_table: degrees of freedom must be >= 1, got " << df_between << " and " << df_within;
    throw std::invalid_argument(msg.str());
  }
  OneWayAnova a;
  a.alpha = alpha;
  a.between = {ss_between, df_between, 0.0};
  a.within = {ss_within, df_within, 0.0};
  a.total = {ss_between + ss_within, df_between + df_within, 0.0};
  finish(a);
  return a;
}

OneWayAnova one_way_anova(const std::vector<std::vector<double>>& groups, double alpha) {
  check_alpha(alpha, "one_way_anova");
  if (groups.size() < 2) {
    std::ostringstream msg;
    msg << "one_way_anova: needs at least 2 groups, got " << groups.size();
    throw std::invalid_argument(msg.str());
  }
  std::size_t n_total = 0;
  double sum_total = 0.0;
  for (std::size_t j = 0; j < groups.size(); ++j) {
    if (groups[j].empty()) {
      std::ostringstream msg;
      msg << "one_way_anova: group " << j << " has no samples";
      throw std::invalid_argument(msg.str());
    }
    for (std::size_t i = 0; i < groups[j].size(); ++i) {
      if (!std::isfinite(groups[j][i])) {
        std::ostringstream msg;
        msg << "one_way_anova: sample " << i << " of group " << j << " is not finite (" << groups[j][i] << ")";
        throw std::invalid_argument(msg.str());
      }
      sum_total += groups[j][i];
    }
    n_total += groups[j].size();
  }
  const std::size_t k = groups.size();
  if (n_total <= k) {
    std::ostringstream msg;
    msg << "one_way_anova: " << n_total << " samples in " << k
        << " groups leave no degree of freedom within groups (needs more samples than groups)";
    throw std::invalid_argument(msg.str());
  }
  // Two passes (means first, then squared deviations) to keep the digits of small spreads.
  const double grand = sum_total / double(n_total);
  double ss_between = 0.0, ss_within = 0.0, ss_total = 0.0;
  for (const std::vector<double>& g : groups) {
    double sum = 0.0;
    for (double y : g) sum += y;
    const double mean = sum / double(g.size());
    ss_between += double(g.size()) * (mean - grand) * (mean - grand);
    for (double y : g) {
      ss_within += (y - mean) * (y - mean);
      ss_total += (y - grand) * (y - grand);
    }
  }
  OneWayAnova a;
  a.alpha = alpha;
  a.between = {ss_between, int(k - 1), 0.0};
  a.within = {ss_within, int(n_total - k), 0.0};
  a.total = {ss_total, int(n_total - 1), 0.0};  // equals ss_between + ss_within up to rounding
  finish(a);
  return a;
}

}  // namespace spudsim
