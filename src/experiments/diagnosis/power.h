#pragma once
// How many spoons it takes to tell two metering rates apart (issue #6, "Power"). Two-sided comparison of
// two proportions with the pooled-variance z test, without continuity correction (Fleiss, Levin & Paik,
// Statistical Methods for Rates and Proportions, 3rd ed., Eq 4.14), and a dispersion factor phi >= 1 for
// correlated spoons (the variance of a rate over n spoons is phi p (1 - p) / n, so every sample size scales
// by phi):
//   n per group = phi [z_(1-alpha/2) sqrt(2 pbar qbar) + z_power sqrt(p1 q1 + p2 q2)]^2 / (p1 - p2)^2,
//   pbar = (p1 + p2) / 2.
// The paper's bench-vs-simulation gap in M1, 1.83 % vs 2.43 %, needs about 9090 spoons per group at
// alpha 0.05 and power 0.8 with independent spoons; its 160 spoons give a power of about 6 %.
namespace spudsim {

// Spoons per group (real; round up for a plan). 0 < p1, p2 < 1, p1 != p2, 0 < alpha < 1, 0 < power < 1,
// dispersion > 0. Throws std::invalid_argument otherwise.
double spoons_per_group(double p1, double p2, double alpha = 0.05, double power = 0.8, double dispersion = 1.0);

// The power of that two-sided test with n1 and n2 spoons:
//   Phi((|p1 - p2| - z_(1-alpha/2) sqrt(phi pbar qbar (1/n1 + 1/n2))) / sqrt(phi (p1 q1 / n1 + p2 q2 / n2))),
// pbar = (n1 p1 + n2 p2) / (n1 + n2) (the far tail is neglected).
double power_two_rates(double p1, double p2, double n1, double n2, double alpha = 0.05, double dispersion = 1.0);

}  // namespace spudsim
