#include "device/metering_indices.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

#include "stats/statistics.h"

namespace spudsim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void check_confidence(double confidence, const char* function) {
  if (!(confidence > 0.0 && confidence < 1.0)) {
    std::ostringstream msg;
    msg << function << ": confidence must be in (0, 1), got " << confidence;
    throw std::invalid_argument(msg.str());
  }
}

void check_run(const std::vector<int>& seeds_per_spoon, const char* function) {
  if (seeds_per_spoon.empty())
    throw std::invalid_argument(std::string(function) + ": a run needs at least one spoon passage");
  for (std::size_t i = 0; i < seeds_per_spoon.size(); ++i) {
    if (seeds_per_spoon[i] < 0) {
      std::ostringstream msg;
      msg << function << ": spoon passage " << i << " has a negative seed count " << seeds_per_spoon[i];
      throw std::invalid_argument(msg.str());
    }
  }
}

RunRates rates_from_counts(const SpoonCounts& c) {
  RunRates r;
  r.counts = c;
  r.single_rate = 100.0 * c.singles / c.spoons;
  r.missing_rate = 100.0 * c.misses / c.spoons;
  // 100 - D - M1 (Eqs 20-21), taken from the count so that it is exactly 0 when there are no multiples.
  r.multiple_rate = 100.0 * c.multiples / c.spoons;
  return r;
}

void add_seed_count(SpoonCounts& c, int seeds) {
  ++c.spoons;
  if (seeds == 0)
    ++c.misses;
  else if (seeds == 1)
    ++c.singles;
  else
    ++c.multiples;
}

// Wilson score interval, in percent, for k successes of n independent trials.
Interval wilson(int k, int n, double z) {
  const double p = double(k) / n;
  const double z2n = z * z / n;
  const double centre = (p + 0.5 * z2n) / (1.0 + z2n);
  const double half = z * std::sqrt(p * (1.0 - p) / n + 0.25 * z2n / n) / (1.0 + z2n);
  return {100.0 * (centre - half), 100.0 * (centre + half)};
}

RateOverRuns over_runs(const std::vector<double>& rates, int pooled_count, int pooled_spoons, double confidence) {
  RateOverRuns r;
  const double n = double(rates.size());
  double sum = 0.0;
  for (double x : rates) sum += x;
  r.mean = sum / n;
  if (rates.size() >= 2) {
    double ss = 0.0;
    for (double x : rates) ss += (x - r.mean) * (x - r.mean);
    r.sd = std::sqrt(ss / (n - 1.0));
    const double t = student_t_quantile(0.5 + 0.5 * confidence, n - 1.0);
    const double half = t * r.sd / std::sqrt(n);
    r.replicate_interval = Interval{r.mean - half, r.mean + half};
  } else {
    r.sd = kNaN;
  }
  r.pooled_rate = 100.0 * pooled_count / pooled_spoons;
  r.pooled_wilson_independent_spoons = wilson(pooled_count, pooled_spoons, normal_quantile(0.5 + 0.5 * confidence));
  return r;
}

// Quantile q of sorted values: linear interpolation at position q (B - 1).
double sorted_quantile(const std::vector<double>& sorted, double q) {
  const double pos = q * double(sorted.size() - 1);
  const std::size_t i = std::size_t(std::floor(pos));
  if (i + 1 >= sorted.size()) return sorted.back();
  const double frac = pos - double(i);
  return sorted[i] + frac * (sorted[i + 1] - sorted[i]);
}

Interval percentile_interval(std::vector<double> values, double confidence) {
  std::sort(values.begin(), values.end());
  const double alpha = 1.0 - confidence;
  return {sorted_quantile(values, 0.5 * alpha), sorted_quantile(values, 1.0 - 0.5 * alpha)};
}

// Uniform integer in [0, range) from the raw 64-bit output, rejecting the incomplete top bucket.
std::uint64_t uniform_below(std::mt19937_64& rng, std::uint64_t range) {
  const std::uint64_t limit =
      std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % range;
  std::uint64_t u = rng();
  while (u >= limit) u = rng();
  return u % range;
}

}  // namespace

RunRates run_rates(const std::vector<int>& seeds_per_spoon) {
  check_run(seeds_per_spoon, "run_rates");
  SpoonCounts c;
  for (int s : seeds_per_spoon) add_seed_count(c, s);
  return rates_from_counts(c);
}

ReplicateSummary summarize_runs(const std::vector<std::vector<int>>& runs, double confidence) {
  check_confidence(confidence, "summarize_runs");
  if (runs.empty()) throw std::invalid_argument("summarize_runs: needs at least one run");
  ReplicateSummary s;
  s.runs = int(runs.size());
  s.confidence = confidence;
  std::vector<double> d, m1, mult;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (runs[i].empty()) {
      std::ostringstream msg;
      msg << "summarize_runs: run " << i << " has no spoon passages";
      throw std::invalid_argument(msg.str());
    }
    const RunRates r = run_rates(runs[i]);
    s.per_run.push_back(r);
    s.pooled.spoons += r.counts.spoons;
    s.pooled.singles += r.counts.singles;
    s.pooled.misses += r.counts.misses;
    s.pooled.multiples += r.counts.multiples;
    d.push_back(r.single_rate);
    m1.push_back(r.missing_rate);
    mult.push_back(r.multiple_rate);
  }
  s.single = over_runs(d, s.pooled.singles, s.pooled.spoons, confidence);
  s.missing = over_runs(m1, s.pooled.misses, s.pooled.spoons, confidence);
  s.multiple = over_runs(mult, s.pooled.multiples, s.pooled.spoons, confidence);
  s.replicate_interval_defined = s.runs >= 2;
  if (!s.replicate_interval_defined)
    s.note =
        "one run: the between-run interval needs at least 2 replicate runs and is absent; "
        "use block_bootstrap_interval() for a single long run (the pooled Wilson interval assumes "
        "independent spoons)";
  return s;
}

BlockBootstrapResult block_bootstrap_interval(const std::vector<int>& seeds_per_spoon,
                                              const BlockBootstrapOptions& options) {
  check_run(seeds_per_spoon, "block_bootstrap_interval");
  check_confidence(options.confidence, "block_bootstrap_interval");
  const int n = int(seeds_per_spoon.size());
  if (options.block_length < 1 || options.block_length > n) {
    std::ostringstream msg;
    msg << "block_bootstrap_interval: block_length must be in [1, " << n << "] (the run length), got "
        << options.block_length;
    throw std::invalid_argument(msg.str());
  }
  if (options.resamples < 1) {
    std::ostringstream msg;
    msg << "block_bootstrap_interval: resamples must be >= 1, got " << options.resamples;
    throw std::invalid_argument(msg.str());
  }
  const int len = options.block_length;
  const std::uint64_t starts = std::uint64_t(n - len + 1);
  std::mt19937_64 rng(options.seed);
  std::vector<double> d, m1, mult;
  d.reserve(std::size_t(options.resamples));
  m1.reserve(std::size_t(options.resamples));
  mult.reserve(std::size_t(options.resamples));
  for (int b = 0; b < options.resamples; ++b) {
    SpoonCounts c;
    while (c.spoons < n) {
      const int start = int(uniform_below(rng, starts));
      for (int k = 0; k < len && c.spoons < n; ++k) add_seed_count(c, seeds_per_spoon[std::size_t(start + k)]);
    }
    const RunRates r = rates_from_counts(c);
    d.push_back(r.single_rate);
    m1.push_back(r.missing_rate);
    mult.push_back(r.multiple_rate);
  }
  BlockBootstrapResult out;
  out.estimate = run_rates(seeds_per_spoon);
  out.single = percentile_interval(std::move(d), options.confidence);
  out.missing = percentile_interval(std::move(m1), options.confidence);
  out.multiple = percentile_interval(std::move(mult), options.confidence);
  out.block_length = len;
  out.resamples = options.resamples;
  out.confidence = options.confidence;
  out.seed = options.seed;
  return out;
}

}  // namespace spudsim
