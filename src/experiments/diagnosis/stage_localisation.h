#pragma once
// Where the gap lies (issue #6, "Where"): run only after the global test found a difference.
//
// With per-stage counts on the bench: one quasi-likelihood F test per span between observed stages
// (stage_data.h: I collecting, then each observed stage to the next), bench vs simulation on the span's
// table conditional on its rows (of the spoons holding i seeds after the earlier stage, how many hold j after
// the later one): G^2 of "same row probabilities" over df1 = sum over rows of (categories seen - 1), divided by
// the dispersion phi from the between-run Pearson chi-square of that span's tables in both groups (df2). The
// p-values are Holm-corrected over the spans tested (step-down: the i-th smallest of m is compared with
// alpha / (m - i + 1), adjusted p's made monotone).
//
// With outlet counts only, for each stage k: could a change of stage k's kernel alone, composed with the
// simulated kernels of the other stages, give the bench's outlet distribution within its sampling error?
// The simulated pipeline is pi_(k-1) (the distribution of seeds held before stage k) -> K_k -> R_k (the
// simulated kernels after k, down to the outlet categories). K_k is free: any distribution for stage I, and
// for k >= II any kernel that keeps or loses seeds (j <= i), since seeds are not gained after collecting. The
// reachable outlet distributions form a polytope, sum_i pi(i) conv{R_k(j, .) : j allowed from i}. The closest
// (maximum-likelihood) point q to the bench's outlet counts is found by EM over the latent (i, j), and
//   F = G^2(bench vs q) N_sim / (N_bench + N_sim) / 2 / phi  on (2, df2)
// decides: p >= alpha "can explain", else "ruled out". The factor N_sim / (N_bench + N_sim) lets the
// simulated pipeline's own sampling error in (exact when the polytope is a point, conservative otherwise), and
// 2 numerator df bound the chi-bar-squared law of a distance to a convex set from above: "ruled out" is
// the claim kept at its level. The reason for "ruled out" names the rate that lies beyond the range stage k
// alone can reach (e.g. "the bench has 4.1 % multiples; a change of II bridging alone can give at most 2.2 %,
// since only 2.4 % of the simulated spoons hold 2 or more seeds after I collecting").
#include <string>
#include <vector>

#include "experiments/diagnosis/quasi_multinomial.h"
#include "experiments/diagnosis/stage_data.h"

namespace spudsim {

struct StageExplanation {
  int stage = 0;  // 0..3, the stage whose kernel alone is changed
  bool can_explain = false;
  double statistic = 0.0, p_value = 1.0;
  OutletRates bench;                         // the bench's outlet rates
  OutletRates closest;                       // the closest reachable outlet distribution
  OutletRates reachable_min, reachable_max;  // per category, over the reachable set
  std::string reason;                        // why it is ruled out ("" when it can explain)
};

struct LocalisationOptions {
  double alpha = 0.05;
  double assumed_dispersion = 1.0;  // when no group has two runs
};

struct LocalisationResult {
  bool stage_counts = false;             // the bench has counts of some stage before the outlet
  std::vector<SpanTestResult> spans;     // with stage counts: the tests, in stage order
  std::vector<StageExplanation> stages;  // outlet counts only: one per stage I..IV
  std::vector<std::string> located;      // spans with a significant difference / stages that can explain
  std::string summary;
};

// bench: runs with the stages they observe (observed_stages()); simulation: runs with every stage observed.
// Throws std::invalid_argument for a simulation run missing a stage the bench observes.
LocalisationResult localise_gap(const std::vector<RunCounts>& bench, const std::vector<RunCounts>& simulation,
                                const LocalisationOptions& options = {});

// The Holm step-down adjusted p-values, in the order given.
std::vector<double> holm_adjust(const std::vector<double>& p);

}  // namespace spudsim
