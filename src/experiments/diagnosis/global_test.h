#pragma once
// The first question of a gap diagnosis (issue #6): do the bench and the simulation differ at all in their
// outlet categories (missing / single / multiple), beyond the sampling error of both?
//
// Test: quasi-likelihood F test on the 2 x 3 table of pooled outlet counts (bench, simulation),
//   F = G^2 / df1 / phi  on (df1, df2),
// G^2 the deviance of "same category probabilities" (two_group_deviance), df1 = categories seen - 1 (2),
// phi the dispersion from the Pearson chi-square of each group's runs about its own pooled proportions, both
// groups together (df2 = sum over groups of (runs - 1)(categories - 1)). The run is the unit: correlated
// spoons inflate the between-run Pearson chi-square, and phi carries that into the test. Both groups'
// sampling errors enter, since G^2 compares two estimated distributions. With a single run in each group
// there is no between-run information (df2 = 0): phi is then `assumed_dispersion` and the test is chi^2_df1
// on G^2 / phi; the result says so.
//
// With "no significant gap" the result gives the smallest detectable gap: the change in M1 (taken from D),
// and in the multiple rate (taken from D), that the test would detect with probability `power`, at these
// sample sizes and this dispersion. Its noncentrality lambda solves P(F'(2, df2, lambda) > F_crit) = power
// (noncentral F: the estimated dispersion costs power; chi'^2_2 when phi is assumed), and a shift delta of mass between category c and
// "single" has lambda = delta^2 (1/p_c + 1/p_single) N_eff / phi, N_eff = N_bench N_sim / (N_bench + N_sim),
// p the pooled proportions (a local approximation, good while delta << p).
//
// With stage counts on the bench (a stage before the outlet observed on every passage, e.g. from a camera),
// the outlet is not all the data: a gap can hide there (more seeds collected, more lost while bridging, the
// same outlet). The decision is then the test over every observed span (stage_data.h: kStart -> the first
// observed stage -> ... -> IV), each span's quasi-F test with its own dispersion (test_span), combined by
// Fisher's method, X = -2 sum ln p_s on chi^2_(2k) over the k spans with df1 > 0: the spans' conditional
// tables are separate factors of a passage's likelihood, so their tests are independent under "no gap".
// Each span keeps its own phi because stages differ in overdispersion (collecting follows the run-level
// bed, later stages lose seeds nearly independently). Measured on the stand-in model (bench 4 x 250 spoons
// with stages I, II and IV, simulation 8 x 250, 400 data sets): false alarms 0.068 at alpha 0.05 with
// Fisher's combination, 0.13 with one phi pooled over the spans (rejected: liberal), 0.043 on the outlet
// alone. The outlet test is still reported, and the smallest detectable gap is the outlet's.
#include <string>
#include <vector>

#include "experiments/diagnosis/quasi_multinomial.h"
#include "experiments/diagnosis/stage_data.h"

namespace spudsim {

struct GlobalTestOptions {
  double alpha = 0.05;              // test level
  double power = 0.8;               // for the smallest detectable gap
  double assumed_dispersion = 1.0;  // used only when no group has two runs
};

struct GlobalTestResult {
  OutletCounts bench, simulation;  // pooled over runs
  OutletRates bench_rates, simulation_rates;
  int bench_runs = 0, simulation_runs = 0;
  // The outlet test (the 2 x 3 table of missing / single / multiple):
  double deviance = 0.0;    // G^2
  int df = 0;               // df1
  double dispersion = 1.0;  // phi
  int dispersion_df = 0;    // df2; 0: phi assumed, not estimated
  double spread = 0.0;      // Rao-Scott a^2 of the outlet test: its df are (df, dispersion_df) / (1 + a^2)
  bool dispersion_estimated = false;
  double statistic = 0.0;  // F (or chi^2 when the dispersion is assumed)
  double outlet_p_value = 1.0;
  // With stage counts on the bench: every observed span's test and their combination.
  bool stage_counts = false;
  std::vector<SpanTestResult> spans;  // in stage order (their p_holm and significant are not set here)
  double combined_statistic = 0.0;    // Fisher's X = -2 sum ln p over the spans with df1 > 0
  int combined_df = 0;                // 2 x those spans
  // The decision: the combined p with stage counts, else the outlet's.
  double p_value = 1.0;
  bool significant = false;  // p_value < alpha
  double alpha = 0.05, power = 0.8;
  double detectable_missing_gap = 0.0;   // smallest detectable |change| in M1, fraction
  double detectable_multiple_gap = 0.0;  // same for the multiple rate, fraction
  std::string summary;                   // one line for a report
};

// bench, simulation: at least one run each, every run with an outlet count per passage (or totals); the
// simulation observes every stage the bench does. Throws std::invalid_argument otherwise.
GlobalTestResult global_test(const std::vector<RunCounts>& bench, const std::vector<RunCounts>& simulation,
                             const GlobalTestOptions& options = {});

}  // namespace spudsim
