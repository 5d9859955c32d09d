// The calibration line (experiments/calibration/line_fit.h): exact recovery, a hand-worked example, the
// coverage of its intervals over seeded synthetic data, Fieller's inversion, and its errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "experiments/calibration/line_fit.h"
#include "stats/statistics.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;

// The paper's Eq 19 and its sweep's RF values.
const std::vector<double> kRf = {0.01, 0.03, 0.05, 0.07, 0.09, 0.12};
double eq19(double rf) { return 253.43 * rf + 19.01; }

TEST(LineFit, RecoversAnExactLineAndInvertsThePapersBenchAngle) {
  std::vector<double> y;
  for (const double x : kRf) y.push_back(eq19(x));
  const LineFit f = fit_line(kRf, y);
  EXPECT_NEAR(f.slope, 253.43, 1e-9);
  EXPECT_NEAR(f.intercept, 19.01, 1e-10);
  EXPECT_NEAR(f.residual_sd, 0.0, 1e-9);
  EXPECT_NEAR(f.r_squared, 1.0, 1e-12);
  // 24.72 degrees on the bench -> RF = (24.72 - 19.01) / 253.43 = 0.02253 (the paper rounds to 0.022).
  const InversePrediction p = invert_line(f, 24.72);
  EXPECT_NEAR(p.x, (24.72 - 19.01) / 253.43, 1e-12);
  EXPECT_TRUE(p.bounded);
  EXPECT_NEAR(p.interval.lower, p.x, 1e-9);
  EXPECT_NEAR(p.interval.upper, p.x, 1e-9);
}

// x = 1..5, y = 2, 4, 5, 4, 5 by hand: b = 6/10, a = 4 - 0.6 x 3 = 2.2, residuals -0.8, 0.6, 1.0, -0.6,
// -0.2, SSE = 2.4, s = sqrt(2.4 / 3), se(b) = s / sqrt(10), se(a) = s sqrt(1/5 + 9/10).
TEST(LineFit, HandWorkedExample) {
  const LineFit f = fit_line({1, 2, 3, 4, 5}, {2, 4, 5, 4, 5});
  EXPECT_EQ(f.n, 5);
  EXPECT_NEAR(f.slope, 0.6, 1e-14);
  EXPECT_NEAR(f.intercept, 2.2, 1e-14);
  EXPECT_NEAR(f.residual_sd, std::sqrt(0.8), 1e-14);
  EXPECT_NEAR(f.se_slope, std::sqrt(0.8) / std::sqrt(10.0), 1e-14);
  EXPECT_NEAR(f.se_intercept, std::sqrt(0.8) * std::sqrt(0.2 + 0.9), 1e-14);
  EXPECT_NEAR(f.r_squared, 1.0 - 2.4 / 6.0, 1e-14);
  EXPECT_NEAR(f.slope_t, 0.6 / (std::sqrt(0.8) / std::sqrt(10.0)), 1e-12);
  EXPECT_NEAR(f.slope_p, 2.0 * student_t_cdf(-f.slope_t, 3.0), 1e-15);
  const Interval b = slope_interval(f, 0.95);
  const double t = student_t_quantile(0.975, 3.0);  // 3.182446
  EXPECT_NEAR(t, 3.182446305284263, 1e-9);
  EXPECT_NEAR(b.lower, 0.6 - t * f.se_slope, 1e-14);
  EXPECT_NEAR(b.upper, 0.6 + t * f.se_slope, 1e-14);
  // Fieller: here g = t^2 se(b)^2 / b^2 = 2.25 > 1 -- the slope is not significant (p = 0.12), so
  // no bounded calibration interval exists.
  const InversePrediction p = invert_line(f, 4.0);
  EXPECT_FALSE(p.bounded);
  EXPECT_NEAR(p.g, t * t * f.se_slope * f.se_slope / 0.36, 1e-12);
}

// 2000 seeded synthetic calibrations (Eq 19 with normal noise of 1.5 degrees, two angles per RF): the
// 95 % intervals of the slope and of the inverted RF for a new measured angle (m = 4 measurements, as
// the paper's four angles) hold the truth 95 % of the time. Bounds: 0.95 +- 3.5 binomial sd (0.0049),
// [0.933, 0.967], a false failure rate of 5e-4 for a correct implementation.
TEST(LineFit, IntervalsCoverTheTruthAtTheirLevel) {
  std::mt19937_64 rng(20261216);
  std::normal_distribution<double> noise(0.0, 1.5);
  const double true_rf = 0.04;
  int slope_hits = 0, inverse_hits = 0, trials = 0;
  for (int k = 0; k < 2000; ++k) {
    std::vector<double> x, y;
    for (const double rf : kRf)
      for (int r = 0; r < 2; ++r) {
        x.push_back(rf);
        y.push_back(eq19(rf) + noise(rng));
      }
    const LineFit f = fit_line(x, y);
    const Interval b = slope_interval(f);
    slope_hits += b.lower <= 253.43 && 253.43 <= b.upper;
    double measured = 0.0;
    for (int r = 0; r < 4; ++r) measured += (eq19(true_rf) + noise(rng)) / 4.0;
    const InversePrediction p = invert_line(f, measured, 4);
    ASSERT_TRUE(p.bounded);  // the slope is many standard errors from 0 here
    inverse_hits += p.interval.lower <= true_rf && true_rf <= p.interval.upper;
    ++trials;
  }
  EXPECT_GE(slope_hits, 0.933 * trials);
  EXPECT_LE(slope_hits, 0.967 * trials);
  EXPECT_GE(inverse_hits, 0.933 * trials);
  EXPECT_LE(inverse_hits, 0.967 * trials);
}

TEST(LineFit, AFlatResponseCannotCalibrate) {
  const LineFit f = fit_line({0.01, 0.05, 0.12, 0.01, 0.05, 0.12}, {24.1, 25.3, 24.0, 25.0, 24.2, 25.1});
  EXPECT_GT(f.slope_p, 0.05);
  const InversePrediction p = invert_line(f, 24.7);
  EXPECT_FALSE(p.bounded);
  EXPECT_GE(p.g, 1.0);
}

TEST(LineFit, ErrorsSayWhatIsWrong) {
  const auto message = [](auto f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(message([] { fit_line({1, 2, 3}, {1, 2}); }), HasSubstr("3 x values but 2 y values"));
  EXPECT_THAT(message([] { fit_line({1, 2}, {1, 2}); }), HasSubstr("at least 3 are needed"));
  EXPECT_THAT(message([] { fit_line({1, 1, 1}, {1, 2, 3}); }), HasSubstr("every x is the same"));
  EXPECT_THAT(message([] { fit_line({1, NAN, 3}, {1, 2, 3}); }), HasSubstr("point 1 is not finite"));
  const LineFit f = fit_line({1, 2, 3, 4}, {1, 2, 3, 4.5});
  EXPECT_THAT(message([&] { slope_interval(f, 1.5); }), HasSubstr("level must lie in (0, 1)"));
  EXPECT_THAT(message([&] { invert_line(f, 2.0, -1); }), HasSubstr("expected >= 0"));
}

}  // namespace
}  // namespace spudsim
