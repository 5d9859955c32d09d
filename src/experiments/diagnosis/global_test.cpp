#include "experiments/diagnosis/global_test.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "experiments/diagnosis/quasi_multinomial.h"
#include "stats/statistics.h"

namespace spudsim {
namespace {

std::string percent(double fraction) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f %%", 100.0 * fraction);
  return b;
}

// A rate cannot move by more than 100 points: a larger "detectable" gap means none is detectable.
std::string detectable_text(double gap) { return gap < 1.0 ? percent(gap) : "none (over 100 points: too few spoons)"; }

}  // namespace

GlobalTestResult global_test(const std::vector<RunCounts>& bench, const std::vector<RunCounts>& simulation,
                             const GlobalTestOptions& o) {
  if (bench.empty() || simulation.empty())
    throw std::invalid_argument("global test: need at least one run in each group");
  if (!(o.alpha > 0.0 && o.alpha < 1.0) || !(o.power > 0.0 && o.power < 1.0) || !(o.assumed_dispersion > 0.0))
    throw std::invalid_argument("global test: alpha and power must lie in (0, 1), the assumed dispersion be > 0");
  GlobalTestResult r;
  r.alpha = o.alpha;
  r.power = o.power;
  r.bench_runs = int(bench.size());
  r.simulation_runs = int(simulation.size());
  r.bench = sum_outlet_counts(bench);
  r.simulation = sum_outlet_counts(simulation);
  r.bench_rates = outlet_rates(r.bench);
  r.simulation_rates = outlet_rates(r.simulation);

  const SpanTestResult outlet = test_span(bench, simulation, kStart, kOutletStage, o.assumed_dispersion);
  const int dispersion_df = outlet.dispersion_df;
  r.dispersion_df = dispersion_df;
  r.dispersion_estimated = dispersion_df > 0;
  r.dispersion = outlet.dispersion;
  r.spread = outlet.spread;
  r.deviance = outlet.deviance;
  r.df = outlet.df;
  r.statistic = outlet.statistic;
  r.outlet_p_value = outlet.p_value;
  r.p_value = outlet.p_value;

  const std::vector<int> observed = observed_stages(bench);
  r.stage_counts = observed.size() > 1;
  if (r.stage_counts) {
    try {
      r.spans = test_observed_spans(bench, simulation, o.assumed_dispersion);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("global test: ") + e.what());
    }
    for (const SpanTestResult& span : r.spans)
      if (span.df > 0) {
        r.combined_statistic += -2.0 * std::log(std::max(span.p_value, 1e-300));
        r.combined_df += 2;
      }
    r.p_value = r.combined_df > 0 ? chi_square_survival(r.combined_statistic, r.combined_df) : 1.0;
  }
  r.significant = r.p_value < o.alpha;

  // Smallest detectable gap, for the full 2-df test: noncentral F when the dispersion is estimated.
  // With Rao and Scott's second order the test is on (2, df2) / (1 + a^2) df and its statistic's
  // noncentrality is the first order's over (1 + a^2), so the gap's noncentrality is lambda (1 + a^2).
  const double scale = 1.0 + outlet.spread;
  const double df1 = 2.0 / scale;
  double lambda = 0.0;
  if (dispersion_df > 0) {
    const double df2 = dispersion_df / scale;
    lambda = scale * noncentrality_for_power(f_critical(o.alpha, df1, df2), df1, o.power, df2);
  } else {  // chi^2 critical value by bisection on the survival
    double lo = 0.0, hi = 100.0;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (chi_square_survival(mid, df1) > o.alpha ? lo : hi) = mid;
    }
    lambda = scale * noncentrality_for_power(0.5 * (lo + hi), df1, o.power);
  }
  const double nb = double(r.bench.total()), ns = double(r.simulation.total());
  const double neff = nb * ns / (nb + ns);
  const double n = nb + ns;
  auto pooled = [&](long long a, long long b) { return std::max(double(a + b) / n, 0.5 / n); };
  const double pm = pooled(r.bench.missing, r.simulation.missing);
  const double p1 = pooled(r.bench.single, r.simulation.single);
  const double p2 = pooled(r.bench.multiple, r.simulation.multiple);
  r.detectable_missing_gap = std::sqrt(lambda * r.dispersion / (neff * (1.0 / pm + 1.0 / p1)));
  r.detectable_multiple_gap = std::sqrt(lambda * r.dispersion / (neff * (1.0 / p2 + 1.0 / p1)));

  char line[512];
  const char* verdict = r.significant ? "significant gap:" : "no significant gap:";
  const std::string rates = "M1 " + percent(r.bench_rates.missing) + " (bench) vs " +
                            percent(r.simulation_rates.missing) + " (simulation), multiples " +
                            percent(r.bench_rates.multiple) + " vs " + percent(r.simulation_rates.multiple);
  std::snprintf(line, sizeof line, "%s %s = %.3g on (%.3g, %.3g) df, p = %.3g, dispersion %.3g%s",
                r.stage_counts ? "the outlet alone:" : verdict, dispersion_df > 0 ? "F" : "chi^2", r.statistic,
                r.df / scale, dispersion_df / scale, r.outlet_p_value, r.dispersion,
                dispersion_df > 0 ? "" : " (assumed: one run per group)");
  std::string outlet_text = line;
  if (r.stage_counts) {
    std::string names;
    for (const SpanTestResult& span : r.spans) names += (names.empty() ? "" : ", ") + span.name;
    std::snprintf(line, sizeof line, "%s over the observed stages (%s): Fisher's X = %.3g on %d df, p = %.3g; ",
                  verdict, names.c_str(), r.combined_statistic, r.combined_df, r.p_value);
    outlet_text = line + outlet_text;
  }
  r.summary = rates + ": " + outlet_text;
  if (!r.significant)
    r.summary += "; the smallest gap detectable with " + percent(o.power) +
                 " power: " + detectable_text(r.detectable_missing_gap) + " in M1, " +
                 detectable_text(r.detectable_multiple_gap) + " in the multiple rate" +
                 (r.stage_counts ? " (by the outlet test)" : "");
  return r;
}

}  // namespace spudsim
