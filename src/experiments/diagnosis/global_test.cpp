#include "experiments/diagnosis/global_test.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/statistics.h"
#include "experiments/diagnosis/quasi_multinomial.h"

namespace spudsim {
namespace {

std::vector<CountTable> outlet_tables(const std::vector<RunCounts>& runs) {
  std::vector<CountTable> t;
  for (const RunCounts& r : runs) t.push_back(span_table(r, kStart, kOutletStage));
  return t;
}

std::string percent(double fraction) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f %%", 100.0 * fraction);
  return b;
}

}  // namespace

GlobalTestResult global_test(const std::vector<RunCounts>& bench, const std::vector<RunCounts>& simulation,
                             const GlobalTestOptions& o) {
  if (bench.empty() || simulation.empty()) throw std::invalid_argument("global test: need at least one run in each group");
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

  const std::vector<CountTable> tb = outlet_tables(bench), ts = outlet_tables(simulation);
  DispersionEstimate d = between_run_dispersion(tb);
  d += between_run_dispersion(ts);
  r.dispersion_df = d.df;
  r.dispersion_estimated = d.df > 0;
  r.dispersion = d.phi(o.assumed_dispersion);
  if (!(r.dispersion > 0.0)) r.dispersion = 1e-12;   // runs identical to their pooled proportions

  CountTable pb(1, kOutletCategories), ps(1, kOutletCategories);
  for (const CountTable& t : tb) pb += t;
  for (const CountTable& t : ts) ps += t;
  const GroupDeviance g = two_group_deviance(pb, ps);
  r.deviance = g.g2;
  r.df = g.df;
  const QuasiTest q = quasi_test(g.g2, g.df, r.dispersion, d.df);
  r.statistic = q.statistic;
  r.p_value = q.p_value;
  r.significant = q.p_value < o.alpha;

  // Smallest detectable gap, for the full 2-df test: noncentral F when the dispersion is estimated.
  const int df1 = 2;
  double lambda = 0.0;
  if (d.df > 0) {
    lambda = noncentrality_for_power(f_critical(o.alpha, df1, d.df), df1, o.power, d.df);
  } else {   // chi^2 critical value by bisection on the survival
    double lo = 0.0, hi = 100.0;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (chi_square_survival(mid, df1) > o.alpha ? lo : hi) = mid;
    }
    lambda = noncentrality_for_power(0.5 * (lo + hi), df1, o.power);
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
  std::snprintf(line, sizeof line, "M1 %s (bench) vs %s (simulation), multiples %s vs %s: %s %s = %.3g on (%d, %d) df, p = %.3g, dispersion %.3g%s",
                percent(r.bench_rates.missing).c_str(), percent(r.simulation_rates.missing).c_str(),
                percent(r.bench_rates.multiple).c_str(), percent(r.simulation_rates.multiple).c_str(),
                r.significant ? "significant gap:" : "no significant gap:", d.df > 0 ? "F" : "chi^2", r.statistic, r.df,
                d.df, r.p_value, r.dispersion, d.df > 0 ? "" : " (assumed: one run per group)");
  r.summary = line;
  if (!r.significant)
    r.summary += "; the smallest gap detectable with " + percent(o.power) + " power: " +
                 percent(r.detectable_missing_gap) + " in M1, " + percent(r.detectable_multiple_gap) + " in the multiple rate";
  return r;
}

}  // namespace spudsim
