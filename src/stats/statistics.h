#pragma once
// Distribution functions for the statistics of metering experiments (device/metering_indices,
// experiments/anova): the regularized incomplete beta function and, built on it, Student's t and
// Fisher's F; the standard normal. Pure functions of doubles, evaluated by Boost.Math.
//
// Accuracy: 1e-13 relative or better in the CDFs, far tails included (tests/stats checks against mpmath
// for a, b in 0.05 .. 1000 down to values of 1e-300): an upper tail is computed as its own incomplete
// beta (Boost's complement), never as 1 - CDF, so p-values like 1e-33 keep their digits. Arguments out of
// range (df <= 0, p outside (0, 1), x outside [0, 1]) throw std::invalid_argument; NaN arguments give NaN.
namespace spudsim {

// Regularized incomplete beta function I_x(a, b) = B(x; a, b) / B(a, b), a > 0, b > 0, 0 <= x <= 1:
//   B(x; a, b) = integral_0^x t^(a-1) (1-t)^(b-1) dt.
double regularized_incomplete_beta(double a, double b, double x);

// 1 - I_x(a, b), computed without cancellation when it is small (= I_(1-x)(b, a) with 1-x exact).
double regularized_incomplete_beta_complement(double a, double b, double x);

// Student's t with df > 0 degrees of freedom (df need not be an integer).
//   P(|T| > |t|) = I_(df/(df+t^2))(df/2, 1/2)
double student_t_cdf(double t, double df);
double student_t_quantile(double p, double df);  // the t with student_t_cdf(t, df) = p, 0 < p < 1

// Fisher's F with d1, d2 > 0 degrees of freedom, x >= 0 (a negative x gives CDF 0, survival 1).
//   P(F <= x) = I_(d1 x/(d1 x + d2))(d1/2, d2/2),   P(F > x) = I_(d2/(d1 x + d2))(d2/2, d1/2)
double f_cdf(double x, double d1, double d2);
double f_survival(double x, double d1, double d2);  // P(F > x): the p-value of an F test
double f_quantile(double p, double d1, double d2);  // the x with f_cdf(x) = p, 0 < p < 1
// F crit at level alpha: f_quantile(1 - alpha, d1, d2), solved on the upper tail so alpha keeps its digits.
double f_critical(double alpha, double d1, double d2);

// Standard normal: Phi(x) = erfc(-x / sqrt 2) / 2, and its inverse (0 < p < 1).
double normal_cdf(double x);
double normal_quantile(double p);

}  // namespace spudsim
