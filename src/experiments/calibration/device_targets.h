#pragma once
// The paper's counts a device calibration fits, each with the sensor of a spudsim run it is compared with
// and the sampling noise of the paper's series. Frozen before any fit (issue #17: no sensor definition
// may change to meet a target; a change needs its own argument and test first).
//
//   picks                     seeds in the large spoon at the top of the rising run, mean per spoon
//                             (summary.json mean_picked_per_large_spoon; the paper's "number of seeds picked
//                             by the large spoon", Figs 13 and 17, read in its potato-detection zone)
//   missing_after_collecting  spoons empty after I collecting, in the paper's series of `spoons`
//                             (missing_per_32_after_collecting x spoons / 32; Figs 13 and 17)
//   missing_after_clearing    spoons empty after II bridging and clearing, in `spoons`
//                             (missing_per_32_after_bridging x spoons / 32; the paper's clear-potato zone,
//                             Figs 15 and 18)
//   D, M1                     single-seed and missing rates at the outlet, % of complete passages (Table 5)
//
// Noise. Each of the paper's series is one run of `spoons` spoons, so the paper's number is a draw:
//   picks      the mean of `spoons` spoons: normal, variance sd^2 / spoons, sd the model's per-spoon sd;
//   counts     Binomial(spoons, p), p the model's rate;
//   D, M1      Binomial(spoons, p) as a percentage.
// A model rate of 0 or 1 would make one paper miss impossible; p is kept within [0.5, spoons - 0.5] /
// spoons (half a spoon: the resolution of a series), so the likelihood stays finite and honest about
// what one series can tell.
#include <string>
#include <vector>

namespace spudsim {

enum class TargetKind { kMeanPerSpoon, kCountInSeries, kPercentOfSpoons };

struct TargetDefinition {
  std::string name;
  TargetKind kind;
  std::string summary_key;  // the summary.json number of a run it is read from
};

const std::vector<TargetDefinition>& device_targets();
// nullptr when `name` is no target.
const TargetDefinition* find_target(const std::string& name);

// The model's value of a target in the paper's units for a series of `spoons`: counts are scaled from the
// summary's per-32 figures; the others pass through.
double target_from_summary(const TargetDefinition& target, double summary_value, int spoons);

// The variance of the paper's number if the model were right: at model value `model` (in the target's
// units), per-spoon sd `spoon_sd` (picks only) and `spoons` in the series.
double series_variance(const TargetDefinition& target, double model, double spoon_sd, int spoons);

// log P(paper's number | model), with the noise above (the binomial's continuous form, through lgamma, since
// the paper's averaged counts need not be whole numbers).
double series_log_likelihood(const TargetDefinition& target, double paper, double model, double spoon_sd, int spoons);

// The 95 % interval of one of the paper's series under the model: model +- 1.96 sqrt(series variance +
// extra_variance) (a normal approximation; extra_variance: the model's own uncertainty, an emulator's or
// the replicate runs'), within the target's bounds (0, spoons, 100 %).
struct SeriesInterval {
  double lower = 0.0, upper = 0.0;
  bool contains(double x) const { return x >= lower && x <= upper; }
};
SeriesInterval series_interval(const TargetDefinition& target, double model, double spoon_sd, int spoons,
                               double extra_variance);

// |paper - model| / sqrt(series variance + emulator variance + discrepancy^2) (Craig et al. 1997).
double implausibility(const TargetDefinition& target, double paper, double model, double spoon_sd, int spoons,
                      double emulator_variance, double discrepancy_sd);

}  // namespace spudsim
