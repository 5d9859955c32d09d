#include "experiments/diagnosis/power.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "stats/statistics.h"

namespace spudsim {
namespace {

void check(double p1, double p2, double alpha, double dispersion) {
  if (!(p1 > 0.0 && p1 < 1.0 && p2 > 0.0 && p2 < 1.0))
    throw std::invalid_argument("rates must lie in (0, 1), got " + std::to_string(p1) + " and " + std::to_string(p2));
  if (p1 == p2) throw std::invalid_argument("equal rates cannot be told apart by any sample size");
  if (!(alpha > 0.0 && alpha < 1.0)) throw std::invalid_argument("alpha must lie in (0, 1)");
  if (!(dispersion > 0.0)) throw std::invalid_argument("dispersion must be > 0");
}

}  // namespace

double spoons_per_group(double p1, double p2, double alpha, double power, double dispersion) {
  check(p1, p2, alpha, dispersion);
  if (!(power > 0.0 && power < 1.0)) throw std::invalid_argument("power must lie in (0, 1)");
  const double za = normal_quantile(1.0 - alpha / 2.0), zb = normal_quantile(power);
  const double pbar = 0.5 * (p1 + p2);
  const double root = za * std::sqrt(2.0 * pbar * (1.0 - pbar)) + zb * std::sqrt(p1 * (1.0 - p1) + p2 * (1.0 - p2));
  return dispersion * root * root / ((p1 - p2) * (p1 - p2));
}

double power_two_rates(double p1, double p2, double n1, double n2, double alpha, double dispersion) {
  check(p1, p2, alpha, dispersion);
  if (!(n1 > 0.0 && n2 > 0.0)) throw std::invalid_argument("sample sizes must be > 0");
  const double za = normal_quantile(1.0 - alpha / 2.0);
  const double pbar = (n1 * p1 + n2 * p2) / (n1 + n2);
  const double null_sd = std::sqrt(dispersion * pbar * (1.0 - pbar) * (1.0 / n1 + 1.0 / n2));
  const double alt_sd = std::sqrt(dispersion * (p1 * (1.0 - p1) / n1 + p2 * (1.0 - p2) / n2));
  return normal_cdf((std::abs(p1 - p2) - za * null_sd) / alt_sd);
}

}  // namespace spudsim
