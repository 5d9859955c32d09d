#pragma once
// Which effect (issue #6, "Which"): rank the candidate effects of a library by their evidence, with a
// complexity penalty, and give a verdict.
//
// Ranking (QAIC, Burnham & Anderson 2002, 6.5): the base model (the simulation as it is, magnitude 0) has 0
// extra parameters, each candidate effect 1 (its magnitude). An effect's QAIC gain over the base model is
//   gain = LR / phi_c - 2,   LR = 2 (l(m_hat) - l(0)), the raw (not dispersion-scaled) profile likelihood
// ratio of fit_magnitude (response_fit.h), phi_c ONE dispersion for all candidates (QAIC needs a common c):
// the pooled between-run dispersion of the fits, df-weighted. The base model's gain is 0, so an effect whose
// likelihood ratio does not pay for its parameter ranks below "no effect".
//
// Residual gap after an effect: the bench's tables of the spans fit_magnitude used against the effect's
// fitted (simulation only) probabilities at m_hat (predicted_span), per span
//   G^2 = 2 sum n log(n / (N_row p)) * N_sim / (N_sim + N_bench),   df1 = sum over bench rows of (cells - 1),
// less 1 for the fitted magnitude on the span with the most df; F = G^2 / df1 / phi on (df1, df2) with the fit's
// phi, Holm over the spans. The factor N_sim / (N_sim + N_bench) (N_sim: the span's spoons at the simulated
// level nearest m_hat) lets the simulation's own sampling error in, as stage_localisation does.
//
// Verdict, in this order:
//   "no significant gap"          the global test (global_test.h) finds none;
//   "unexplained at stage S"      even the best effect leaves a significant residual; S the `to` stage of the
//                                 residual span with the smallest p. With outlet counts only: one effect the
//                                 library lacks, acting at one stage, must act at a stage whose kernel alone
//                                 can turn the base model into the bench, so the candidates are the stages
//                                 localise_gap (stage_localisation.h) finds able to explain the gap from the
//                                 base runs. S is that stage when exactly one can; otherwise the verdict lists
//                                 those that can and those ruled out ("stage counts would tell which"). (Not
//                                 against the best effect's runs: its simulated levels straddle m_hat, and the
//                                 nearest one's distance from the bench is not the residual's);
//   "named: X"                    X's gain leads the runner-up's (the next effect, or the base model at 0)
//                                 by at least naming_threshold;
//   "ambiguous between A and B"   otherwise; with the measurement that would separate them: of the four
//                                 one-stage spans, the one whose predicted tables at the two best magnitudes
//                                 differ most, as the noncentrality a bench of this size would see,
//                                 lambda = N_bench sum_rows w_row sum_c (p_A - p_B)^2 / pbar / phi_c (w_row: the
//                                 predicted share of spoons in the row, mean of A and B); "another condition"
//                                 when no span reaches separation_noncentrality.
//
// Threshold calibration: on labelled datasets (truth: the base model or a library effect), the naming
// threshold is the smallest that keeps the false-naming rate (naming any effect on base-model data, or a wrong
// effect on effect data, over all datasets) at or below the target; the rates are in-sample (the threshold is
// chosen on the same datasets), so use enough of them.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "experiments/diagnosis/global_test.h"
#include "experiments/diagnosis/response_fit.h"
#include "experiments/diagnosis/stand_in_model.h"

namespace spudsim {

struct EffectRankingOptions {
  double alpha = 0.05;                    // global and residual tests
  double naming_threshold = 2.0;          // QAIC lead needed to name (B&A: a difference under 2 is no evidence)
  double separation_noncentrality = 4.0;  // lambda a span needs to count as separating two effects
  double assumed_dispersion = 1.0;        // when no between-run degrees of freedom exist
  MagnitudeFitOptions fit;
};

struct RankedEffect {
  std::string effect;          // kBaseModel for the base model
  int candidate = -1;          // index into the candidates; -1: the base model
  int parameters = 0;          // 0 (base) or 1
  double qaic_gain = 0.0;      // LR / phi_c - 2; 0 for the base model
  MagnitudeEstimate estimate;  // empty for the base model
};
inline const char* const kBaseModel = "base model";

struct ResidualSpan {
  int from = kStart, to = 0;
  std::string name;
  double deviance = 0.0;  // G^2 after the simulation-error factor
  int df = 0;
  double statistic = 0.0, p_value = 1.0, p_holm = 1.0;
  bool significant = false;
};

enum class VerdictKind { no_significant_gap, named, ambiguous, unexplained };

struct EffectRanking {
  GlobalTestResult global;             // bench vs base ensemble
  std::vector<RankedEffect> ranking;   // base model and every candidate, best gain first
  double dispersion = 1.0;             // phi_c
  int best = -1;                       // index into `ranking` of the best effect (never the base model)
  int runner_up = -1;                  // index into `ranking` of the best other entry (maybe the base model)
  double lead = 0.0;                   // gain(best) - gain(runner_up)
  std::vector<ResidualSpan> residual;  // after the best effect
  bool residual_significant = false;
  int residual_stage = -1;  // 0..3; -1 none, or outlet counts that leave several stages
  // outlet counts only, residual significant: the stages that could alone explain the residual (in order), and
  // the reachability summary they come from (empty otherwise)
  std::vector<int> residual_stages_possible;
  std::string residual_summary;
  // the two effects' separating span (best vs runner-up), whatever the verdict
  int separating_from = kStart, separating_to = -1;  // -1: none reaches the threshold ("another condition")
  double separating_noncentrality = 0.0;             // of the span that differs most
  bool separating_observed = false;                  // the bench already has that span
  VerdictKind kind = VerdictKind::no_significant_gap;
  std::string named;              // the named effect, or A of "ambiguous between A and B"
  std::string alternative;        // B
  double naming_threshold = 0.0;  // the threshold the verdict used
  std::string verdict;            // one line
  // What the verdict cannot say on these data (docs/diagnosis.md, "Limits of the ranking" and "How large"):
  // set by with_naming_threshold from the two facts below, one sentence each.
  bool outlet_only = false;  // the bench observes the outlet alone
  int fewest_runs = 0;       // the fewest runs of any group (the bench, a candidate's level)
  std::vector<std::string> caveats;
};

// bench: runs with the stages they observe; base: simulated runs at magnitude 0 (every stage observed);
// candidates: one ensemble per library effect (response_fit.h), at least one. Throws std::invalid_argument for
// no candidates or bad ensembles (fit_magnitude's checks).
EffectRanking rank_effects(const std::vector<RunCounts>& bench, const std::vector<RunCounts>& base,
                           const std::vector<EffectEnsemble>& candidates, const EffectRankingOptions& options = {});

// The verdict of a ranking at another naming threshold (no refit): kind, named, alternative, verdict, caveats.
EffectRanking with_naming_threshold(EffectRanking ranking, double threshold);

// ---- threshold calibration ----
struct LabelledRanking {
  std::string truth;  // kBaseModel, or the effect the data were generated with
  EffectRanking ranking;
};

struct ThresholdCalibration {
  double target = 0.05;
  double threshold = 0.0;           // the smallest threshold with false_naming_rate <= target
  double false_naming_rate = 0.0;   // over all datasets
  double base_naming_rate = 0.0;    // over base-model datasets: any effect named
  double wrong_naming_rate = 0.0;   // over effect datasets: a wrong effect named
  double missed_effect_rate = 0.0;  // over effect datasets: the true effect not named
  int base_datasets = 0, effect_datasets = 0;
  std::vector<std::pair<double, double>> curve;  // (threshold, false-naming rate) at every candidate threshold
};

ThresholdCalibration calibrate_thresholds(const std::vector<LabelledRanking>& datasets, double target = 0.05);

// The same on generated stand-in datasets: datasets_per_truth benches under the base model and under each of
// `truths` (each at its stated magnitude), each ranked against a freshly simulated library (the base runs shared
// as every candidate's magnitude 0).
struct StandInLibraryEffect {
  StandInEffect effect = StandInEffect::none;
  std::vector<double> magnitudes;  // increasing, the first 0
};
struct StandInCalibrationDesign {
  std::vector<StandInLibraryEffect> library;
  std::vector<EffectSetting> truths;  // effects of the library at the magnitude to detect
  int datasets_per_truth = 20;
  int bench_runs = 4, sim_runs = 4, spoons = 250;
  bool bench_stage_counts = false;
  std::uint64_t seed = 1;
  double target = 0.05;
  EffectRankingOptions options;
};
// One stand-in dataset ranked (used by the calibration and the tests).
EffectRanking rank_stand_in(const std::vector<StandInLibraryEffect>& library, const std::vector<EffectSetting>& truth,
                            int bench_runs, int sim_runs, int spoons, bool bench_stage_counts, std::uint64_t seed,
                            const EffectRankingOptions& options = {});
ThresholdCalibration calibrate_thresholds_stand_in(const StandInCalibrationDesign& design);

}  // namespace spudsim
