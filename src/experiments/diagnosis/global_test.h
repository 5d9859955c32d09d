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
#include <string>
#include <vector>

#include "experiments/diagnosis/stage_data.h"

namespace spudsim {

struct GlobalTestOptions {
  double alpha = 0.05;              // test level
  double power = 0.8;               // for the smallest detectable gap
  double assumed_dispersion = 1.0;  // used only when no group has two runs
};

struct GlobalTestResult {
  OutletCounts bench, simulation;     // pooled over runs
  OutletRates bench_rates, simulation_rates;
  int bench_runs = 0, simulation_runs = 0;
  double deviance = 0.0;              // G^2
  int df = 0;                         // df1
  double dispersion = 1.0;            // phi
  int dispersion_df = 0;              // df2; 0: phi assumed, not estimated
  bool dispersion_estimated = false;
  double statistic = 0.0;             // F (or chi^2 when the dispersion is assumed)
  double p_value = 1.0;
  bool significant = false;           // p_value < alpha
  double alpha = 0.05, power = 0.8;
  double detectable_missing_gap = 0.0;    // smallest detectable |change| in M1, fraction
  double detectable_multiple_gap = 0.0;   // same for the multiple rate, fraction
  std::string summary;                // one line for a report
};

// bench, simulation: at least one run each, every run with an outlet count per passage (or totals).
// Throws std::invalid_argument otherwise.
GlobalTestResult global_test(const std::vector<RunCounts>& bench, const std::vector<RunCounts>& simulation,
                             const GlobalTestOptions& options = {});

}  // namespace spudsim
