#include "experiments/diagnosis/secondary_measures.h"

#include <cmath>
#include <functional>
#include <optional>

#include "device/spacing_indices.h"
#include "experiments/calibration/level_stats.h"
#include "experiments/diagnosis/stage_localisation.h"
#include "stats/statistics.h"

namespace spudsim {
namespace {

using RunValue = std::function<std::optional<double>(const RunCounts&)>;

struct Sample {
  int n = 0;
  double mean = 0.0, variance = 0.0;  // variance: 0 for one value
};

Sample sample_of(const std::vector<RunCounts>& runs, const RunValue& value) {
  std::vector<double> v;
  for (const RunCounts& r : runs)
    if (const auto x = value(r); x && std::isfinite(*x)) v.push_back(*x);
  const LevelStats stats = level_stats(v);
  Sample s;
  s.n = stats.n;
  if (s.n > 0) s.mean = stats.mean;
  if (s.n > 1) s.variance = stats.sd * stats.sd;
  return s;
}

MeasureComparison compare(const std::string& quantity, const std::vector<RunCounts>& bench,
                          const std::vector<RunCounts>& simulated, const RunValue& value) {
  MeasureComparison c;
  c.quantity = quantity;
  const Sample b = sample_of(bench, value), s = sample_of(simulated, value);
  c.bench_runs = b.n;
  c.simulated_runs = s.n;
  c.bench_mean = b.mean;
  c.simulated_mean = s.mean;
  c.simulated_sd = std::sqrt(s.variance);
  if (s.n < 2) {
    c.method = "not tested: fewer than 2 simulated runs have it";
    return c;
  }
  double se2 = 0.0;
  if (b.n == 1) {
    c.method = "prediction interval (one bench run)";
    se2 = s.variance * (1.0 + 1.0 / s.n);
    c.df = s.n - 1;
  } else {
    c.method = "Welch";
    const double vb = b.variance / b.n, vs = s.variance / s.n;
    se2 = vb + vs;
    if (se2 > 0.0) c.df = se2 * se2 / (vb * vb / (b.n - 1) + vs * vs / (s.n - 1));
  }
  if (!(se2 > 0.0)) {
    c.method = "not tested: no run-to-run spread in either group";
    return c;
  }
  c.tested = true;
  c.statistic = (b.mean - s.mean) / std::sqrt(se2);
  c.p_value = 2.0 * student_t_cdf(-std::abs(c.statistic), c.df);
  return c;
}

// The run's spacing indices, when it has 2 or more spacings and a theoretical spacing to classify them.
std::optional<SpacingIndices> indices_of(const RunCounts& run, double x_ref) {
  if (run.spacings.size() < 2 || !(x_ref > 0.0)) return std::nullopt;
  return spacing_indices_of_spacings(run.spacings, x_ref);
}

}  // namespace

std::vector<MeasureComparison> compare_secondary_measures(const std::vector<RunCounts>& bench,
                                                          const std::vector<RunCounts>& simulated, double alpha) {
  double x_ref = 0.0;
  for (const RunCounts& r : simulated)
    if (r.theoretical_spacing) {
      x_ref = *r.theoretical_spacing;
      break;
    }
  std::vector<std::pair<std::string, RunValue>> quantities;
  quantities.emplace_back("zone speed (m/s)", [](const RunCounts& r) -> std::optional<double> {
    if (!r.zone_velocity) return std::nullopt;
    return r.zone_velocity->mean;
  });
  const auto index = [x_ref](double SpacingIndices::*field) {
    return [x_ref, field](const RunCounts& r) -> std::optional<double> {
      const auto s = indices_of(r, x_ref);
      if (!s) return std::nullopt;
      return (*s).*field;
    };
  };
  quantities.emplace_back("miss index", index(&SpacingIndices::miss_index));
  quantities.emplace_back("multiple index", index(&SpacingIndices::multiple_index));
  quantities.emplace_back("quality of feed index", index(&SpacingIndices::quality_of_feed));
  quantities.emplace_back("precision", index(&SpacingIndices::precision));

  const bool classify = x_ref > 0.0;
  if (!classify) quantities.resize(1);  // the bench's spacings cannot be classified: one row says so below
  std::vector<MeasureComparison> out;
  for (const auto& [name, value] : quantities) {
    MeasureComparison c = compare(name, bench, simulated, value);
    if (c.bench_runs == 0) continue;
    out.push_back(std::move(c));
  }
  if (!classify) {
    MeasureComparison c;
    c.quantity = "spacing indices";
    for (const RunCounts& r : bench) c.bench_runs += r.spacings.size() >= 2;
    c.method = "not tested: the simulated runs have no theoretical spacing to classify spacings against";
    if (c.bench_runs > 0) out.push_back(c);
  }
  std::vector<double> p;
  for (const MeasureComparison& c : out)
    if (c.tested) p.push_back(c.p_value);
  const std::vector<double> holm = holm_adjust(p);
  std::size_t k = 0;
  for (MeasureComparison& c : out)
    if (c.tested) {
      c.p_holm = holm[k++];
      c.significant = c.p_holm < alpha;
    }
  return out;
}

}  // namespace spudsim
