// The Gaussian-process emulator (experiments/calibration/gaussian_process.h): interpolation of a smooth
// function, ARD length scales, main effects against analytic indices, the nugget and the leave-one-out and
// predictive calibration on noisy data, known noise, its errors, determinism and a constant response.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "experiments/calibration/gaussian_process.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;

constexpr double kPi = 3.14159265358979323846;

// Draws from the engine's raw bits (the standard library's distributions may differ between libraries).
double uniform01(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }
double normal01(std::mt19937_64& rng) {  // Box-Muller
  const double u = 1.0 - uniform01(rng), v = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * kPi * v);
}

// A seeded Latin hypercube on [0, 1]^d: one point in each of n strata of every coordinate.
std::vector<std::vector<double>> latin_hypercube(int n, int d, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::vector<double>> x(static_cast<std::size_t>(n), std::vector<double>(static_cast<std::size_t>(d)));
  for (int j = 0; j < d; ++j) {
    std::vector<int> strata(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) strata[std::size_t(i)] = i;
    for (int i = n - 1; i > 0; --i)
      std::swap(strata[std::size_t(i)], strata[std::size_t(rng() % std::uint64_t(i + 1))]);
    for (int i = 0; i < n; ++i) x[std::size_t(i)][std::size_t(j)] = (strata[std::size_t(i)] + uniform01(rng)) / n;
  }
  return x;
}

// y = x + N(0, 0.1^2) at 60 seeded points of [0, 1], and its fit (once: three tests look at it).
constexpr double kNoiseVariance = 0.01;
struct NoisyLine {
  std::vector<std::vector<double>> x;
  std::vector<double> y;
};
const NoisyLine& noisy_line() {
  static const NoisyLine data = [] {
    NoisyLine d;
    std::mt19937_64 rng(20240611);
    for (int i = 0; i < 60; ++i) {
      const double xi = uniform01(rng);
      d.x.push_back({xi});
      d.y.push_back(xi + std::sqrt(kNoiseVariance) * normal01(rng));
    }
    return d;
  }();
  return data;
}
const GaussianProcess& noisy_line_model() {
  static const GaussianProcess gp = GaussianProcess::fit(noisy_line().x, noisy_line().y);
  return gp;
}

TEST(GaussianProcess, InterpolatesANoiseFreeSine) {
  std::vector<std::vector<double>> x;
  std::vector<double> y;
  for (int i = 0; i < 12; ++i) {
    x.push_back({i / 11.0});
    y.push_back(std::sin(2.0 * kPi * i / 11.0));
  }
  const GaussianProcess gp = GaussianProcess::fit(x, y);
  ASSERT_EQ(gp.dimension(), 1u);
  double worst = 0.0;
  for (int k = 0; k < 50; ++k) {
    const double t = (k + 0.5) / 50.0;  // never on the training grid i / 11
    worst = std::max(worst, std::abs(gp.predict({t}).mean - std::sin(2.0 * kPi * t)));
  }
  EXPECT_LT(worst, 0.02);
  for (int i : {0, 5, 11}) EXPECT_LT(gp.predict(x[std::size_t(i)]).variance, 1e-4 * gp.signal_variance()) << i;
}

// A response of x0 only (x1 adds a hundredth of a near-linear ripple): x1's length scale must come out
// far longer, and its main effect nearly nothing.
TEST(GaussianProcess, ArdLengthScalesAndMainEffectsFindTheRelevantCoordinate) {
  std::vector<std::vector<double>> x;
  std::vector<double> y;
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 7; ++j) {
      x.push_back({i / 6.0, j / 6.0});
      y.push_back(std::sin(2.0 * kPi * i / 6.0) + 0.01 * std::sin(j / 6.0));
    }
  const GaussianProcess gp = GaussianProcess::fit(x, y);
  const std::vector<double>& l = gp.length_scales();
  ASSERT_EQ(l.size(), 2u);
  EXPECT_GT(l[1], 5.0 * l[0]) << l[0] << " " << l[1];
  const std::vector<double> s = main_effect_indices(gp);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_GT(s[0], 0.95);
  EXPECT_LT(s[1], 0.02);
}

// f = a x0 + b x1^2 on the uniform square: Var(a x0) = a^2 / 12, Var(b x1^2) = b^2 (1/5 - 1/9), and the
// function is additive, so the first-order indices are those shares of their sum.
TEST(GaussianProcess, MainEffectsMatchAnalyticIndicesOfAnAdditiveFunction) {
  const double a = 1.0, b = 2.0;
  const std::vector<std::vector<double>> x = latin_hypercube(40, 2, 7);
  std::vector<double> y;
  for (const auto& p : x) y.push_back(a * p[0] + b * p[1] * p[1]);
  const GaussianProcess gp = GaussianProcess::fit(x, y);
  const double v0 = a * a / 12.0, v1 = b * b * (1.0 / 5.0 - 1.0 / 9.0);
  const std::vector<double> s = main_effect_indices(gp);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR(s[0], v0 / (v0 + v1), 0.05);  // 0.190
  EXPECT_NEAR(s[1], v1 / (v0 + v1), 0.05);  // 0.810
}

TEST(GaussianProcess, FitsTheNuggetOfNoisyDataAndItsLeaveOneOutResidualsAreStandard) {
  const GaussianProcess& gp = noisy_line_model();
  EXPECT_GE(gp.nugget(), 0.5 * kNoiseVariance);
  EXPECT_LE(gp.nugget(), 2.0 * kNoiseVariance);
  const std::vector<double> r = gp.leave_one_out_residuals();
  ASSERT_EQ(r.size(), noisy_line().y.size());
  int within = 0;
  for (const double ri : r) within += std::abs(ri) <= 2.0;
  EXPECT_GE(within, 0.85 * double(r.size()));
}

// The same data with its true variance declared: the nugget has only the remainder to explain.
TEST(GaussianProcess, KnownNoiseLeavesLittleForTheNugget) {
  const NoisyLine& d = noisy_line();
  const GaussianProcess with = GaussianProcess::fit(d.x, d.y, std::vector<double>(d.y.size(), kNoiseVariance));
  EXPECT_LT(with.nugget(), noisy_line_model().nugget());
  EXPECT_LT(with.nugget(), 0.5 * kNoiseVariance);
}

// The latent variance is an honest error bar: two of its standard deviations cover the noise-free line.
TEST(GaussianProcess, PredictiveIntervalsCoverTheTrueFunction) {
  const GaussianProcess& gp = noisy_line_model();
  std::mt19937_64 rng(99);
  int covered = 0;
  for (int k = 0; k < 200; ++k) {
    const double t = uniform01(rng);
    const GaussianProcessPrediction p = gp.predict({t});
    ASSERT_GT(p.variance, 0.0);
    covered += std::abs(t - p.mean) < 2.0 * std::sqrt(p.variance);
  }
  EXPECT_GE(covered, 160);
}

template <class F>
void expect_invalid(F f, const char* word) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one naming \"" << word << "\"";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr(word));
  }
}

TEST(GaussianProcess, RejectsBadInputNamingTheProblem) {
  const std::vector<std::vector<double>> x = {{0.0, 0.0}, {0.5, 1.0}, {1.0, 0.5}};
  const std::vector<double> y = {1.0, 2.0, 3.0};
  expect_invalid([] { GaussianProcess::fit({{0.5}}, {1.0}); }, "at least 2");
  expect_invalid([&] { GaussianProcess::fit({{0.0, 0.0}, {0.5}, {1.0, 0.5}}, y); }, "dimension");
  expect_invalid([&] { GaussianProcess::fit({{}, {}, {}}, y); }, "dimension 0");
  expect_invalid([&] { GaussianProcess::fit(x, {1.0, 2.0}); }, "sizes differ");
  expect_invalid([&] { GaussianProcess::fit(x, y, {0.1, 0.1}); }, "sizes differ");
  expect_invalid([&] { GaussianProcess::fit(x, {1.0, std::numeric_limits<double>::quiet_NaN(), 3.0}); }, "finite");
  expect_invalid([&] { GaussianProcess::fit({{0.0, 0.0}, {0.5, INFINITY}, {1.0, 0.5}}, y); }, "finite");
  expect_invalid([&] { GaussianProcess::fit(x, y, {0.1, -0.1, 0.1}); }, "negative");
  const GaussianProcess gp = GaussianProcess::fit(x, y);
  expect_invalid([&] { gp.predict({0.5}); }, "dimension");
  expect_invalid([&] { gp.predict({0.5, 0.5, 0.5}); }, "dimension");
}

TEST(GaussianProcess, RefitsIdentically) {
  const std::vector<std::vector<double>> x = latin_hypercube(20, 3, 3);
  std::vector<double> y;
  for (const auto& p : x) y.push_back(std::sin(3.0 * p[0]) + p[1] * p[2]);
  const GaussianProcess a = GaussianProcess::fit(x, y), b = GaussianProcess::fit(x, y);
  ASSERT_EQ(a.length_scales().size(), 3u);
  for (std::size_t j = 0; j < 3; ++j) EXPECT_EQ(a.length_scales()[j], b.length_scales()[j]);
  EXPECT_EQ(a.signal_variance(), b.signal_variance());
  EXPECT_EQ(a.nugget(), b.nugget());
  EXPECT_EQ(a.predict({0.3, 0.6, 0.9}).mean, b.predict({0.3, 0.6, 0.9}).mean);
}

TEST(GaussianProcess, PredictsAConstantResponse) {
  const std::vector<std::vector<double>> x = latin_hypercube(10, 2, 5);
  const std::vector<double> y(10, 4.25);
  const GaussianProcess gp = GaussianProcess::fit(x, y);
  EXPECT_NEAR(gp.mean_constant(), 4.25, 1e-9);
  for (const auto& p : std::vector<std::vector<double>>{{0.1, 0.9}, {0.5, 0.5}, {1.0, 0.0}})
    EXPECT_NEAR(gp.predict(p).mean, 4.25, 1e-9);
  EXPECT_LE(gp.signal_variance(), 1e-5);
  const std::vector<double> s = main_effect_indices(gp);
  EXPECT_EQ(s, std::vector<double>(2, 0.0));
}

}  // namespace
}  // namespace spudsim
