#include "experiments/calibration/device_targets.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace spudsim {

namespace {

constexpr double kPi = 3.14159265358979323846;

// The model's rate, kept half a spoon away from 0 and 1 (see the header).
double bounded_rate(double rate, int spoons) {
  const double margin = 0.5 / double(spoons);
  return std::clamp(rate, margin, 1.0 - margin);
}

double rate_of(const TargetDefinition& target, double model, int spoons) {
  return target.kind == TargetKind::kPercentOfSpoons ? bounded_rate(model / 100.0, spoons)
                                                     : bounded_rate(model / double(spoons), spoons);
}

// log of the binomial probability of k successes in n at rate p, k real (lgamma for the coefficient).
double binomial_log_pmf(double k, int n, double p) {
  const double nn = double(n);
  k = std::clamp(k, 0.0, nn);
  return std::lgamma(nn + 1.0) - std::lgamma(k + 1.0) - std::lgamma(nn - k + 1.0) + k * std::log(p) +
         (nn - k) * std::log1p(-p);
}

void check_spoons(int spoons) {
  if (spoons < 1) throw std::invalid_argument("a series needs at least 1 spoon, got " + std::to_string(spoons));
}

}  // namespace

const std::vector<TargetDefinition>& device_targets() {
  static const std::vector<TargetDefinition> targets = {
      {"picks", TargetKind::kMeanPerSpoon, "mean_picked_per_large_spoon"},
      {"missing_after_collecting", TargetKind::kCountInSeries, "missing_per_32_after_collecting"},
      {"missing_after_clearing", TargetKind::kCountInSeries, "missing_per_32_after_bridging"},
      {"D", TargetKind::kPercentOfSpoons, "D"},
      {"M1", TargetKind::kPercentOfSpoons, "M1"},
  };
  return targets;
}

const TargetDefinition* find_target(const std::string& name) {
  for (const TargetDefinition& t : device_targets())
    if (t.name == name) return &t;
  return nullptr;
}

double target_from_summary(const TargetDefinition& target, double summary_value, int spoons) {
  check_spoons(spoons);
  return target.kind == TargetKind::kCountInSeries ? summary_value * double(spoons) / 32.0 : summary_value;
}

double series_variance(const TargetDefinition& target, double model, double spoon_sd, int spoons) {
  check_spoons(spoons);
  switch (target.kind) {
    case TargetKind::kMeanPerSpoon:
      return spoon_sd * spoon_sd / double(spoons);
    case TargetKind::kCountInSeries: {
      const double p = rate_of(target, model, spoons);
      return double(spoons) * p * (1.0 - p);
    }
    case TargetKind::kPercentOfSpoons: {
      const double p = rate_of(target, model, spoons);
      return 1e4 * p * (1.0 - p) / double(spoons);
    }
  }
  return 0.0;
}

double series_log_likelihood(const TargetDefinition& target, double paper, double model, double spoon_sd, int spoons) {
  check_spoons(spoons);
  switch (target.kind) {
    case TargetKind::kMeanPerSpoon: {
      // A spoon sd of 0 (every spoon alike) would make any other mean impossible: floor it at a tenth of a
      // seed, a series' resolution.
      const double var = std::max(series_variance(target, model, spoon_sd, spoons), 0.01 / double(spoons));
      return -0.5 * std::log(2.0 * kPi * var) - 0.5 * (paper - model) * (paper - model) / var;
    }
    case TargetKind::kCountInSeries:
      return binomial_log_pmf(paper, spoons, rate_of(target, model, spoons));
    case TargetKind::kPercentOfSpoons:
      return binomial_log_pmf(paper / 100.0 * double(spoons), spoons, rate_of(target, model, spoons));
  }
  return 0.0;
}

SeriesInterval series_interval(const TargetDefinition& target, double model, double spoon_sd, int spoons,
                               double extra_variance) {
  constexpr double kZ95 = 1.959963984540054;
  const double half =
      kZ95 * std::sqrt(series_variance(target, model, spoon_sd, spoons) + std::max(0.0, extra_variance));
  const double top = target.kind == TargetKind::kPercentOfSpoons ? 100.0
                     : target.kind == TargetKind::kCountInSeries ? double(spoons)
                                                                 : std::numeric_limits<double>::infinity();
  return {std::clamp(model - half, 0.0, top), std::clamp(model + half, 0.0, top)};
}

double implausibility(const TargetDefinition& target, double paper, double model, double spoon_sd, int spoons,
                      double emulator_variance, double discrepancy_sd) {
  double var = series_variance(target, model, spoon_sd, spoons) + std::max(0.0, emulator_variance) +
               discrepancy_sd * discrepancy_sd;
  if (target.kind == TargetKind::kMeanPerSpoon) var = std::max(var, 0.01 / double(spoons));
  return std::fabs(paper - model) / std::sqrt(var);
}

}  // namespace spudsim
