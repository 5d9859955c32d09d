#pragma once
// How large a candidate effect is (issue #6, "Which"): the magnitude of an effect that best reproduces the
// bench, with a profile-likelihood interval.
//
// Data: the bench's runs, and an ensemble of simulated runs of the candidate at magnitudes
// m_0 = 0 < m_1 < ... < m_L (several runs each, every stage observed).
//
// Model: for every row of every span table the bench observes (stage_data.h; the outlet table alone when
// the bench has outlet counts only), the row's category probabilities are a multinomial logistic function
// of x = m / m_L, linear or quadratic (degree min(2, L)):  log(p_c / p_ref) = a_c + b_c x + d_c x^2, the
// reference category the row's most frequent. Cells that cannot occur (a seed gained after collecting) are
// left out; every possible cell of every simulated level gets a pseudo-count of 0.1 so the fit is finite.
//
// Sampling error of the simulation: it enters by fitting bench and simulation JOINTLY. The bench is one
// more observation of the response curve, at the unknown magnitude m; the quasi-log-likelihood
//   l(theta, m) = [ sum_levels log L(sim counts | p_theta(m_l)) + log L(bench counts | p_theta(m)) ] / phi
// is profiled over the curve's coefficients theta,  l_p(m) = max_theta l(theta, m), so a curve pinned down
// by few simulated runs widens the interval by itself. phi is the pooled between-run Pearson dispersion
// (bench runs about the bench, simulated runs about their level, over the tables used).
//
// Estimate: m_hat maximises l_p on [0, m_L] (a 41-point grid refined by golden section). Interval: the m with
//   2 (l_p(m_hat) - l_p(m)) phi / phi_m <= F_crit(1 - level; 1, df_m)   (chi^2_1 when phi is assumed),
// found by bisection. phi_m is the dispersion of the one direction the interval rests on (Rao and Scott's
// generalised design effect of a 1-df contrast): every run's counts projected on the score of x at x_hat,
// w_c = d log p_c / dx, and the projection's between-run Pearson ratio, each run about its group's pooled
// proportions,  phi_m = sum_groups sum_runs [sum_rows sum_c (y_c - n_row p_c) w_c]^2 / [sum_rows n_row
// Var_p(w)]  over  df_m = sum_groups (runs - 1). phi averages over categories, and its df, (runs - 1) x
// (categories - 1), overstate the information when a run effect moves every category together; phi_m
// falls back to phi when no group has two runs. The likelihood ratio and the ranking keep phi. The interval is never extrapolated beyond the simulated range: an end at 0 is a
// one-sided interval ("lower_bounded = false": the data cannot exclude no effect), an end at m_L means
// the upper limit lies beyond the simulated magnitudes ("upper_bounded = false"), said in `note`.
#include <string>
#include <utility>
#include <vector>

#include "experiments/diagnosis/stage_data.h"

namespace spudsim {

struct MagnitudeLevel {
  double magnitude = 0.0;       // the effect's parameter (its own unit)
  std::vector<RunCounts> runs;  // simulated runs at it, every stage observed
};

struct EffectEnsemble {
  std::string effect;                  // name
  std::vector<MagnitudeLevel> levels;  // increasing magnitudes, the first 0 (the base model), at least 2
};

struct MagnitudeFitOptions {
  double level = 0.95;              // interval level
  double assumed_dispersion = 1.0;  // when no between-run degrees of freedom exist
  int grid = 41;
};

struct MagnitudeEstimate {
  std::string effect;
  double magnitude = 0.0;               // m_hat
  double lower = 0.0, upper = 0.0;      // profile interval
  bool lower_bounded = false;           // false: the interval reaches 0 (one-sided)
  bool upper_bounded = false;           // false: it reaches the largest simulated magnitude (unbounded above)
  double log_likelihood = 0.0;          // l_p(m_hat), quasi (divided by phi)
  double log_likelihood_at_zero = 0.0;  // l_p(0)
  double likelihood_ratio = 0.0;        // 2 (l_p(m_hat) - l_p(0)) >= 0: the evidence against "no effect"
  double dispersion = 1.0;              // phi, pooled over every category (the likelihoods' scale)
  int dispersion_df = 0;
  double interval_dispersion = 1.0;  // the design effect of the magnitude's direction
  int interval_dispersion_df = 0;
  double critical = 0.0;                  // the interval's threshold on profile x dispersion / interval_dispersion
  std::vector<int> spans_from, spans_to;  // the spans used
  std::vector<std::pair<double, double>> profile;  // (m, 2 (l_p(m_hat) - l_p(m))) on the grid, phi's scale
  std::string note;
};

// Throws std::invalid_argument for an ensemble without a level at 0, with fewer than 2 levels, with
// decreasing magnitudes or with simulated runs missing a stage the bench observes.
MagnitudeEstimate fit_magnitude(const std::vector<RunCounts>& bench, const EffectEnsemble& ensemble,
                                const MagnitudeFitOptions& options = {});

// The threshold of a 1-df profile interval at `level` with a dispersion estimated on dispersion_df (F),
// or known (chi^2_1) when dispersion_df is 0.
double interval_critical(double level, int dispersion_df);

// The ensemble's fitted (simulation only) probabilities of span (from, to) at magnitude m: rows x cols,
// row-major; a row never simulated is NaN.
std::vector<double> predicted_span(const EffectEnsemble& ensemble, int from, int to, double magnitude);

}  // namespace spudsim
