#pragma once
// Quasi-likelihood for count tables whose runs are overdispersed multinomials (diagnosis/stage_data.h):
// each row of a run's table is taken as multinomial with the group's row probabilities, its variance
// inflated by one dispersion factor phi (McCullagh & Nelder, Generalized Linear Models, 2nd ed., 4.5 and 9.2).
// Spoons of one run are correlated (phi > 1); phi is estimated from the Pearson chi-square of the runs about
// their group's pooled proportions, so the run, not the spoon, is the unit.
//
// Also the chi-square distribution functions the tests need (central and noncentral), standard library only.
#include <string>
#include <vector>

#include "experiments/diagnosis/stage_data.h"

namespace spudsim {

struct DispersionEstimate {
  double pearson = 0.0;  // sum over runs, rows, cells of (n - N_row p)^2 / (N_row p)
  int df = 0;            // sum over rows of (runs with N_row > 0 - 1) (categories seen in the group - 1)
  // pearson / df; `fallback` when df = 0 (a single run per group has no between-run information).
  double phi(double fallback = 1.0) const { return df > 0 ? pearson / df : fallback; }
  DispersionEstimate& operator+=(const DispersionEstimate& o) {
    pearson += o.pearson;
    df += o.df;
    return *this;
  }
};

// Between-run Pearson chi-square of one group's runs about the group's pooled row proportions.
// All tables must have the same shape.
DispersionEstimate between_run_dispersion(const std::vector<CountTable>& runs);

// The deviance of "both groups share their row probabilities":
//   G^2 = 2 sum_groups sum_rows sum_cells n log(n / (N_group,row p_pooled)),
// df = sum over rows seen in both groups of (categories seen in either - 1).
struct GroupDeviance {
  double g2 = 0.0;
  int df = 0;
};
GroupDeviance two_group_deviance(const CountTable& a, const CountTable& b);

// The quasi-likelihood test of a deviance with df1 degrees of freedom and a dispersion estimated on df2
// (F = G^2 / df1 / phi on (df1, df2)); with df2 = 0 the dispersion is taken as known (G^2 / phi on chi^2_df1).
// spread = a^2 >= 0 (rao_scott_spread) turns it into Rao & Scott's second-order test: the same statistic on
// (df1, df2) / (1 + a^2) degrees of freedom (chi^2: G^2 / phi / (1 + a^2) on df1 / (1 + a^2)).
struct QuasiTest {
  double statistic = 0.0;  // F, or chi^2 when df2 = 0
  double p_value = 1.0;
  int df1 = 0, df2 = 0;
  double df1_effective = 0.0, df2_effective = 0.0;  // (df1, df2) / (1 + a^2)
};
QuasiTest quasi_test(double deviance, int df1, double phi, int df2, double spread = 0.0);

// Rao & Scott's (1984) second-order correction. One dispersion phi is the MEAN of the generalised design
// effects delta_i (the eigenvalues of P^-1 V: P the multinomial covariance of the bench-minus-simulation
// proportions under "no gap", V their between-run covariance). When the delta_i differ (a rare category far
// more overdispersed than a common one, as collecting is), G^2 / phi is not chi^2_df1 but sum delta_i / phi
// chi^2_1, and the first-order test is liberal (measured: 0.090 false alarms at 0.05 on the stand-in's stage I
// span). The second order matches the variance too, with the squared coefficient of variation
//   a^2 = sum delta_i^2 / (df1 delta_bar^2) - 1,
// sum delta_i = tr(P^-1 V), sum delta_i^2 = tr((P^-1 V)^2), per row of the span's table over the categories
// seen (the rows' blocks taken as independent). V is the two groups' ratio-estimator covariance over their
// runs, R / (R - 1) sum_r (n_r - N_r p_group)(n_r - N_r p_group)^T / N_group^2. With few runs the plug-in a^2 is
// biased up, so the test errs conservative. This is the default "F" statistic of R's survey::svychisq.
// 0 when no group has two runs.
double rao_scott_spread(const std::vector<CountTable>& bench, const std::vector<CountTable>& simulation);

// Bench vs simulation on one span's table (stage_data.h), conditional on its rows: G^2 of "same row
// probabilities" (two_group_deviance) over df1, divided by the dispersion phi from the between-run Pearson
// chi-square of that span's tables in both groups (df2; `assumed_dispersion` when df2 = 0), with Rao and
// Scott's second-order df (quasi_test, rao_scott_spread).
struct SpanTestResult {
  int from = kStart, to = 0;  // the span (stage_data.h)
  std::string name;           // span_name(from, to)
  double deviance = 0.0;      // G^2
  int df = 0;                 // df1
  double dispersion = 1.0;    // phi of this span's tables
  int dispersion_df = 0;      // df2
  double spread = 0.0;        // a^2 of the design effects (rao_scott_spread); the test's df are (df1, df2) / (1 + a^2)
  double statistic = 0.0, p_value = 1.0;
  double p_holm = 1.0;       // Holm-adjusted, when several spans are tested (stage_localisation.h)
  bool significant = false;  // p_holm < alpha
};
SpanTestResult test_span(const std::vector<RunCounts>& bench, const std::vector<RunCounts>& simulation, int from,
                         int to, double assumed_dispersion);
// test_span over the chain of stages the bench observes on every passage (observed_stages: kStart -> the
// first -> ... -> IV), in stage order. Throws std::invalid_argument ("the bench observes II bridging on every
// passage, the simulation does not") when the simulation lacks one of them.
std::vector<SpanTestResult> test_observed_spans(const std::vector<RunCounts>& bench,
                                                const std::vector<RunCounts>& simulation, double assumed_dispersion);

// Chi-square survival P(X > x), df > 0, via the regularized upper incomplete gamma Q(df/2, x/2)
// (series for x < a + 1, Lentz continued fraction otherwise; Numerical Recipes 3rd ed. 6.2).
double chi_square_survival(double x, double df);
// Noncentral chi-square survival with noncentrality lambda >= 0: the Poisson(lambda/2) mixture of central
// chi-squares with df + 2j degrees of freedom (terms until the remaining Poisson mass is below 1e-14).
double noncentral_chi_square_survival(double x, double df, double lambda);
// Noncentral F survival, (chi'^2_d1(lambda) / d1) / (chi^2_d2 / d2):
//   P(F' > x) = sum_j Poisson(j; lambda/2) I_(d2 / (d2 + d1 x))(d2/2, d1/2 + j).
double noncentral_f_survival(double x, double d1, double d2, double lambda);
// The noncentrality at which a test rejecting for X > critical has the given power (bisection): X
// noncentral chi^2_df1 when df2 = 0, else noncentral F(df1, df2), whose estimated dispersion costs power.
double noncentrality_for_power(double critical, double df1, double power, double df2 = 0.0);

}  // namespace spudsim
