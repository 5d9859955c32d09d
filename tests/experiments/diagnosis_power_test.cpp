// Spoons needed to tell two metering rates apart (experiments/diagnosis/power.h): the textbook
// two-proportion formula, the paper's M1 gap, and the stated power checked by simulation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "experiments/diagnosis/power.h"

namespace spudsim {
namespace {

TEST(DiagnosisPowerTest, ThePapersM1GapNeedsAboutNineThousandSpoonsPerGroup) {
  // Fleiss Eq 4.14 by hand: z_0.975 = 1.959964, z_0.8 = 0.841621, pbar = 0.0213.
  const double p1 = 0.0183, p2 = 0.0243, pbar = 0.0213;
  const double root = 1.959964 * std::sqrt(2 * pbar * (1 - pbar)) + 0.841621 * std::sqrt(p1 * (1 - p1) + p2 * (1 - p2));
  const double textbook = root * root / ((p2 - p1) * (p2 - p1));
  const double n = spoons_per_group(p1, p2);
  EXPECT_NEAR(n, textbook, 1e-4 * textbook);
  EXPECT_NEAR(n, 9089, 5);
  // Overdispersion multiplies it; a smaller gap needs more.
  EXPECT_NEAR(spoons_per_group(p1, p2, 0.05, 0.8, 2.5), 2.5 * n, 1e-6 * n);
  EXPECT_GT(spoons_per_group(0.0183, 0.0213), 3.0 * n);
  // At the paper's 160 spoons the power is hardly above alpha.
  const double power160 = power_two_rates(p1, p2, 160, 160);
  EXPECT_LT(power160, 0.08);
  EXPECT_GT(power160, 0.04);
  EXPECT_NEAR(power_two_rates(p1, p2, n, n), 0.8, 1e-3);
}

TEST(DiagnosisPowerTest, StatedPowerHoldsInSimulation) {
  // 2 % vs 4 % needs ~1141 per group; at that n a pooled z test rejects in ~80 % of 400 seeded trials.
  const double p1 = 0.02, p2 = 0.04;
  const int n = int(std::ceil(spoons_per_group(p1, p2)));
  EXPECT_NEAR(n, 1141, 3);
  std::mt19937_64 rng(11);
  auto draw = [&](double p) {
    int k = 0;
    for (int i = 0; i < n; ++i) k += double(rng() >> 11) * 0x1.0p-53 < p;
    return k;
  };
  const int reps = 400;
  int rejections = 0;
  for (int rep = 0; rep < reps; ++rep) {
    const double a = draw(p1) / double(n), b = draw(p2) / double(n), pbar = (a + b) / 2;
    const double z = (b - a) / std::sqrt(pbar * (1 - pbar) * 2.0 / n);
    rejections += std::abs(z) > 1.959964;
  }
  const double rate = double(rejections) / reps;
  const double half = 2.576 * std::sqrt(0.8 * 0.2 / reps);
  EXPECT_NEAR(rate, 0.8, half + 0.02) << "simulated power";
}

TEST(DiagnosisPowerTest, RejectsMeaninglessInputs) {
  EXPECT_THROW(spoons_per_group(0.02, 0.02), std::invalid_argument);
  EXPECT_THROW(spoons_per_group(0.0, 0.02), std::invalid_argument);
  EXPECT_THROW(spoons_per_group(0.01, 0.02, 0.05, 1.0), std::invalid_argument);
  EXPECT_THROW(power_two_rates(0.01, 0.02, 0, 10), std::invalid_argument);
}

}  // namespace
}  // namespace spudsim
