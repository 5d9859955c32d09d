// The global bench-vs-simulation test (experiments/diagnosis/global_test.h) on seeded stand-in data
// (stand_in_model.h): its false-alarm rate under the base model, its power against a large effect, and the
// smallest detectable gap it reports, each against a binomial band over repetitions.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "experiments/diagnosis/global_test.h"
#include "experiments/diagnosis/quasi_multinomial.h"
#include "experiments/diagnosis/stand_in_model.h"

namespace spudsim {
namespace {

// The band a rate over n independent repetitions stays in with probability ~99 % when the truth is p.
struct Band {
  double lower, upper;
};
Band band99(double p, int n) {
  const double h = 2.576 * std::sqrt(p * (1.0 - p) / n);
  return {p - h, p + h};
}

constexpr int kReps = 300;

TEST(DiagnosisGlobalTest, FalseAlarmRateUnderTheBaseModelIsAlpha) {
  const StandInParams p;
  int alarms = 0, naive_alarms = 0;
  double phi_sum = 0.0;
  for (int rep = 0; rep < kReps; ++rep) {
    const auto bench = simulate_stand_in_runs(p, {}, 4, 250, 1000 + rep);
    const auto sim = simulate_stand_in_runs(p, {}, 8, 250, 900000 + rep);
    const GlobalTestResult r = global_test(bench, sim);
    alarms += r.significant;
    phi_sum += r.dispersion;
    // The same deviance taken with independent spoons (phi = 1): what the run-as-unit design avoids.
    naive_alarms += quasi_test(r.deviance, r.df, 1.0, 0).p_value < 0.05;
  }
  const double rate = double(alarms) / kReps;
  const Band b = band99(0.05, kReps);
  EXPECT_GT(rate, b.lower) << "false-alarm rate " << rate;
  EXPECT_LT(rate, b.upper) << "false-alarm rate " << rate;
  EXPECT_GT(phi_sum / kReps, 1.3);   // the stand-in's correlated spoons
  // Treating spoons as independent alarms far more often than alpha.
  EXPECT_GT(double(naive_alarms) / kReps, b.upper) << "naive rate " << double(naive_alarms) / kReps;
  std::printf("[ measured ] global test false alarms %.3f (band %.3f-%.3f), mean phi %.2f, naive (phi = 1) %.3f\n",
              rate, b.lower, b.upper, phi_sum / kReps, double(naive_alarms) / kReps);
}

TEST(DiagnosisGlobalTest, DetectsALargeGap) {
  const StandInParams p;
  int hits = 0;
  const int reps = 100;
  for (int rep = 0; rep < reps; ++rep) {
    const auto bench = simulate_stand_in_runs(p, {{StandInEffect::chain_vibration, 0.04}}, 4, 250, 5000 + rep);
    const auto sim = simulate_stand_in_runs(p, {}, 8, 250, 7000000 + rep);
    hits += global_test(bench, sim).significant;
  }
  EXPECT_GE(hits, 90) << "power against +4 points of M1";
}

// Independent spoons drawn from fixed category probabilities, as one run per `spoons` block.
std::vector<RunCounts> multinomial_runs(double missing, double multiple, int runs, int spoons, std::mt19937_64& rng) {
  std::vector<RunCounts> out(static_cast<std::size_t>(runs));
  for (RunCounts& r : out)
    for (int i = 0; i < spoons; ++i) {
      const double u = double(rng() >> 11) * 0x1.0p-53;
      PassageCounts c;
      c.held[3] = u < missing ? 0 : u < missing + multiple ? 2 : 1;
      r.passages.push_back(c);
    }
  return out;
}

TEST(DiagnosisGlobalTest, TheSmallestDetectableGapIsDetectedAtTheStatedPower) {
  // Reference: no gap, M1 2 %, multiples 1 %, 5 x 600 spoons per group.
  // The reported gap scales with sqrt(phi) of the data it comes from; averaged over 50 gap-free datasets it
  // is the gap at the true phi (1: independent spoons).
  std::mt19937_64 rng(42);
  double gap = 0.0;
  for (int i = 0; i < 50; ++i)
    gap += global_test(multinomial_runs(0.02, 0.01, 5, 600, rng), multinomial_runs(0.02, 0.01, 5, 600, rng)).detectable_missing_gap / 50;
  EXPECT_GT(gap, 0.005);
  EXPECT_LT(gap, 0.02);
  int hits = 0;
  for (int rep = 0; rep < kReps; ++rep) {
    // The gap split about the reference so the pooled M1 stays at 2 %.
    const auto bench = multinomial_runs(0.02 + gap / 2, 0.01, 5, 600, rng);
    const auto sim = multinomial_runs(0.02 - gap / 2, 0.01, 5, 600, rng);
    hits += global_test(bench, sim).significant;
  }
  const double power = double(hits) / kReps;
  // The approximation (local, phi treated as known) is good to a few points; the band is binomial.
  const Band b = band99(0.8, kReps);
  EXPECT_GT(power, b.lower - 0.03) << "power at the detectable gap " << gap;
  EXPECT_LT(power, b.upper + 0.03) << "power at the detectable gap " << gap;
  std::printf("[ measured ] detectable M1 gap %.4f: power %.3f (stated 0.8)\n", gap, power);
}

TEST(DiagnosisGlobalTest, OneRunPerGroupAssumesTheDispersionAndSaysSo) {
  RunCounts bench, sim;
  bench.totals = {4, 155, 1};      // the paper's bench: M1 2.43 %, D 97.57 % of ~160 spoons
  sim.totals = {3, 157, 0};        // its simulation: M1 1.83 %
  const GlobalTestResult r = global_test({bench}, {sim});
  EXPECT_FALSE(r.dispersion_estimated);
  EXPECT_FALSE(r.significant);
  EXPECT_NE(r.summary.find("assumed"), std::string::npos);
  EXPECT_NE(r.summary.find("no significant gap"), std::string::npos);
  // 160 spoons per group cannot see less than ~3 points of M1.
  EXPECT_GT(r.detectable_missing_gap, 0.03);
}

}  // namespace
}  // namespace spudsim
