// Distribution functions (stats/statistics.h) against printed tables, the paper's Table 6, closed forms and
// identities of the incomplete beta function. Reference values marked "mpmath" were computed with
// mpmath 1.3 at 30-40 digits (betainc, erfinv).
#include "stats/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace spudsim {
namespace {

double rel(double got, double want) { return std::fabs(got - want) / std::fabs(want); }

TEST(StatisticsTest, StudentTQuantilesMatchTables) {
  // Printed tables (4 decimals), then the same to 10 decimals (mpmath).
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.7062, 5e-5);
  EXPECT_NEAR(student_t_quantile(0.975, 2), 4.3027, 5e-5);
  EXPECT_NEAR(student_t_quantile(0.975, 4), 2.7764, 5e-5);
  EXPECT_NEAR(student_t_quantile(0.975, 30), 2.0423, 5e-5);
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.7062047362, 1e-9);
  EXPECT_NEAR(student_t_quantile(0.975, 2), 4.3026527297, 1e-9);
  EXPECT_NEAR(student_t_quantile(0.975, 4), 2.7764451052, 1e-9);
  EXPECT_NEAR(student_t_quantile(0.975, 30), 2.0422724563, 1e-9);
  // Symmetry and the centre.
  EXPECT_DOUBLE_EQ(student_t_quantile(0.025, 4), -student_t_quantile(0.975, 4));
  EXPECT_EQ(student_t_quantile(0.5, 7), 0.0);
}

TEST(StatisticsTest, StudentTCdfMatchesClosedForms) {
  for (double t : {-30.0, -2.5, -0.3, 0.0, 0.7, 4.0, 100.0}) {
    // df = 1 is the Cauchy distribution; df = 2 has F(t) = 1/2 + t / (2 sqrt(2 + t^2)).
    EXPECT_NEAR(student_t_cdf(t, 1), 0.5 + std::atan(t) / M_PI, 1e-14) << t;
    EXPECT_NEAR(student_t_cdf(t, 2), 0.5 + t / (2.0 * std::sqrt(2.0 + t * t)), 1e-14) << t;
  }
  // A far tail keeps its relative digits: P(T < -1e4) for df = 1 is atan(1e-4)/pi.
  EXPECT_LT(rel(student_t_cdf(-1e4, 1), std::atan(1e-4) / M_PI), 1e-12);
}

TEST(StatisticsTest, QuantilesInvertCdfsInFarTails) {
  EXPECT_LT(rel(student_t_quantile(1e-12, 3), -10331.1082442924861), 1e-12);  // mpmath
  EXPECT_LT(rel(student_t_quantile(0.6, 0.5), 0.397975426784790689), 1e-12);  // mpmath, df not an integer
  EXPECT_LT(rel(f_quantile(1e-10, 1, 5), 1.73489139862898882e-20), 1e-12);    // mpmath
  EXPECT_LT(rel(f_quantile(0.3, 7.5, 3.2), 0.681563612008501427), 1e-12);     // mpmath
  for (double p : {1e-9, 0.01, 0.3, 0.5, 0.8, 0.999}) {
    EXPECT_LT(rel(student_t_cdf(student_t_quantile(p, 6), 6), p), 1e-12) << p;
    EXPECT_LT(rel(f_cdf(f_quantile(p, 3, 17), 3, 17), p), 1e-12) << p;
    EXPECT_LT(rel(normal_cdf(normal_quantile(p)), p), 1e-12) << p;
  }
}

TEST(StatisticsTest, NormalQuantile) {
  EXPECT_NEAR(normal_quantile(0.975), 1.959964, 5e-7);
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-13);   // mpmath
  EXPECT_NEAR(normal_quantile(1e-10), -6.361340902404056, 1e-12);  // mpmath
  EXPECT_EQ(normal_quantile(0.5), 0.0);
}

TEST(StatisticsTest, FCriticalValueOfTable6) {
  // With d1 = 2, P(F > x) = (d2 / (d2 + 2x))^(d2/2), so F crit = (d2/2) (alpha^(-2/d2) - 1).
  EXPECT_NEAR(f_critical(0.05, 2, 294), 3.026466, 5e-7);  // paper Table 6
  EXPECT_LT(rel(f_critical(0.05, 2, 294), 147.0 * (std::pow(0.05, -1.0 / 147.0) - 1.0)), 1e-13);
  EXPECT_LT(rel(f_critical(0.05, 2, 6), 5.14325284978471971), 1e-13);  // closed form above
  EXPECT_LT(rel(f_critical(0.05, 1, 4), 7.70864742217679138), 1e-13);  // = t_(0.975, 4)^2, mpmath
  EXPECT_LT(rel(f_quantile(0.95, 2, 294), f_critical(0.05, 2, 294)), 1e-14);
}

TEST(StatisticsTest, FPValuesOfTable6) {
  // RF, angular velocity: F = (35.28917 / 2) / (52.38676 / 294); printed F 99.02326, p 1.32e-33.
  const double f = (35.28917 / 2.0) / (52.38676 / 294.0);
  EXPECT_NEAR(f, 99.02326, 5e-6);
  const double p = f_survival(f, 2, 294);
  EXPECT_NEAR(std::log10(p), std::log10(1.32e-33), 0.002);
  EXPECT_GE(p, 1.315e-33);  // rounds to the printed 1.32e-33
  EXPECT_LT(p, 1.325e-33);
  EXPECT_LT(rel(p, std::pow(294.0 / (294.0 + 2.0 * f), 147.0)), 1e-12);  // closed form for d1 = 2
  // RF, velocity: printed F 146.7949, p 6.21e-45; SF, angular velocity: F 29.34498421, p 2.40033e-12.
  EXPECT_NEAR(f_survival(146.7949, 2, 294) / 1e-45, 6.21, 0.005);
  EXPECT_NEAR(f_survival(29.34498421, 2, 294) / 1e-12, 2.40033, 5e-6);
  // The two tails add to one.
  EXPECT_NEAR(f_cdf(2.2, 3, 8) + f_survival(2.2, 3, 8), 1.0, 1e-15);
  EXPECT_EQ(f_cdf(-1.0, 3, 8), 0.0);
  EXPECT_EQ(f_survival(0.0, 3, 8), 1.0);
}

TEST(StatisticsTest, IncompleteBetaIdentities) {
  const double ab[][2] = {{0.5, 0.5}, {2.5, 3.7}, {1.0, 9.0}, {30.0, 2.0}, {150.0, 200.0}, {0.1, 40.0}};
  for (const auto& p : ab) {
    const double a = p[0], b = p[1];
    for (double x : {0.001, 0.1, 0.37, 0.5, 0.8, 0.999}) {
      const double i = regularized_incomplete_beta(a, b, x);
      // I_x(a, b) + I_(1-x)(b, a) = 1 and the complement agrees.
      EXPECT_NEAR(i + regularized_incomplete_beta(b, a, 1.0 - x), 1.0, 1e-14) << a << " " << b << " " << x;
      EXPECT_NEAR(regularized_incomplete_beta_complement(a, b, x), 1.0 - i, 1e-14) << a << " " << b << " " << x;
      EXPECT_GE(i, 0.0);
      EXPECT_LE(i, 1.0);
    }
    EXPECT_NEAR(regularized_incomplete_beta(a, a, 0.5), 0.5, 1e-14) << a;  // symmetric at x = 1/2
  }
  for (double x : {0.01, 0.3, 0.6, 0.95}) {
    EXPECT_LT(rel(regularized_incomplete_beta(3.5, 1.0, x), std::pow(x, 3.5)), 1e-13) << x;  // I_x(a,1) = x^a
    EXPECT_LT(rel(regularized_incomplete_beta(1.0, 4.0, x), 1.0 - std::pow(1.0 - x, 4.0)), 1e-13) << x;  // I_x(1,b)
  }
  // Values (mpmath), on each side of the switch point (a+1)/(a+b+2) of the continued fraction.
  EXPECT_LT(rel(regularized_incomplete_beta(2.5, 3.7, 0.3), 0.319003175284308698), 1e-13);
  EXPECT_LT(rel(regularized_incomplete_beta(150.0, 200.0, 0.45), 0.791512199140375222), 1e-12);
  EXPECT_EQ(regularized_incomplete_beta(2.0, 3.0, 0.0), 0.0);
  EXPECT_EQ(regularized_incomplete_beta(2.0, 3.0, 1.0), 1.0);
}

TEST(StatisticsTest, RejectsArgumentsOutOfRange) {
  EXPECT_THROW(regularized_incomplete_beta(0.0, 1.0, 0.5), std::invalid_argument);
  EXPECT_THROW(regularized_incomplete_beta(1.0, 1.0, 1.5), std::invalid_argument);
  EXPECT_THROW(student_t_quantile(1.0, 3), std::invalid_argument);
  EXPECT_THROW(student_t_quantile(0.5, 0), std::invalid_argument);
  EXPECT_THROW(f_quantile(0.0, 2, 3), std::invalid_argument);
  EXPECT_THROW(f_critical(0.05, 2, -1), std::invalid_argument);
  EXPECT_THROW(normal_quantile(-0.1), std::invalid_argument);
  EXPECT_TRUE(std::isnan(student_t_cdf(std::nan(""), 3)));
}

}  // namespace
}  // namespace spudsim
