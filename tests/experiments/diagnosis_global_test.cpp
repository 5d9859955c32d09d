// The global bench-vs-simulation test (experiments/diagnosis/global_test.h) on seeded stand-in data
// (stand_in_model.h): its false-alarm rate under the base model, its power against a large effect, and the
// smallest detectable gap it reports, each against a binomial band over repetitions; with stage counts on
// the bench, the test over every observed span: its false-alarm rate, a gap the outlet hides, its power.
#include <gtest/gtest.h>

#include <gmock/gmock.h>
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
  EXPECT_GT(phi_sum / kReps, 1.3);  // the stand-in's correlated spoons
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
    gap += global_test(multinomial_runs(0.02, 0.01, 5, 600, rng), multinomial_runs(0.02, 0.01, 5, 600, rng))
               .detectable_missing_gap /
           50;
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
  bench.totals = {4, 155, 1};  // the paper's bench: M1 2.43 %, D 97.57 % of ~160 spoons
  sim.totals = {3, 157, 0};    // its simulation: M1 1.83 %
  const GlobalTestResult r = global_test({bench}, {sim});
  EXPECT_FALSE(r.dispersion_estimated);
  EXPECT_FALSE(r.significant);
  EXPECT_NE(r.summary.find("assumed"), std::string::npos);
  EXPECT_NE(r.summary.find("no significant gap"), std::string::npos);
  // 160 spoons per group cannot see less than ~3 points of M1.
  EXPECT_GT(r.detectable_missing_gap, 0.03);
}

// The stand-in's runs with stage III unobserved, as a camera over the bed and the bridge would give them.
std::vector<RunCounts> without_carrying(std::vector<RunCounts> runs) {
  for (RunCounts& r : runs)
    for (PassageCounts& p : r.passages) p.held[2] = -1;
  return runs;
}

TEST(DiagnosisGlobalTest, WithStageCountsTheFalseAlarmRateStaysNearAlpha) {
  const StandInParams p;
  int alarms = 0, outlet_alarms = 0;
  for (int rep = 0; rep < kReps; ++rep) {
    const auto bench = without_carrying(simulate_stand_in_runs(p, {}, 4, 250, 1000 + rep));
    const auto sim = simulate_stand_in_runs(p, {}, 8, 250, 900000 + rep);
    const GlobalTestResult r = global_test(bench, sim);
    ASSERT_TRUE(r.stage_counts);
    ASSERT_EQ(r.spans.size(), 3u);  // collecting, bridging, carrying-to-throwing
    alarms += r.significant;
    outlet_alarms += r.outlet_p_value < 0.05;
  }
  const double rate = double(alarms) / kReps;
  const Band b = band99(0.05, kReps);
  EXPECT_GT(rate, b.lower) << "false-alarm rate " << rate;
  EXPECT_LT(rate, b.upper) << "false-alarm rate " << rate;
  std::printf("[ measured ] global test over stages I, II, IV: false alarms %.3f (band %.3f-%.3f); outlet alone %.3f\n",
              rate, b.lower, b.upper, double(outlet_alarms) / kReps);
}

// Spoons that collect 2 seeds with probability `two` (else 1) and keep exactly 1 after bridging, each
// missing at the outlet with probability `miss`: the outlet does not depend on `two`.
std::vector<RunCounts> collect_then_clear(double two, double miss, int runs, int spoons, std::mt19937_64& rng) {
  std::vector<RunCounts> out(static_cast<std::size_t>(runs));
  const auto uniform = [&rng] { return double(rng() >> 11) * 0x1.0p-53; };
  for (RunCounts& r : out)
    for (int i = 0; i < spoons; ++i) {
      PassageCounts c;
      c.held[0] = uniform() < two ? 2 : 1;
      c.held[1] = 1;
      c.held[3] = uniform() < miss ? 0 : 1;
      r.passages.push_back(c);
    }
  return out;
}

TEST(DiagnosisGlobalTest, StageCountsFindAGapTheOutletHides) {
  std::mt19937_64 rng(7);
  int found = 0, outlet_found = 0;
  const int reps = 100;
  for (int rep = 0; rep < reps; ++rep) {
    // The bench's spoons collect more (30 % doubles against 10 %), its bridge clears the extra seed.
    const GlobalTestResult r =
        global_test(collect_then_clear(0.3, 0.03, 4, 100, rng), collect_then_clear(0.1, 0.03, 4, 100, rng));
    found += r.significant;
    outlet_found += r.outlet_p_value < 0.05;
    if (rep == 0) {
      EXPECT_THAT(r.summary, ::testing::HasSubstr(
                                 "over the observed stages (I collecting, II bridging, III carrying - IV throwing)"));
      EXPECT_THAT(r.summary, ::testing::HasSubstr("the outlet alone:"));
    }
  }
  EXPECT_GE(found, 99) << "found by the stage counts";
  EXPECT_LT(double(outlet_found) / reps, band99(0.05, reps).upper) << "the outlet alone sees no gap beyond alpha";
}

TEST(DiagnosisGlobalTest, StageCountsAddPowerAgainstABridgingLoss) {
  // Whole-spoon slips while bridging (+1.5 points): they reach the outlet, but stage counts see them apart
  // from the collecting noise of the bed.
  const StandInParams p;
  int combined = 0, outlet = 0;
  const int reps = 100;
  for (int rep = 0; rep < reps; ++rep) {
    const auto bench = without_carrying(
        simulate_stand_in_runs(p, {{StandInEffect::friction_variability, 0.015}}, 4, 250, 31000 + rep));
    const auto sim = simulate_stand_in_runs(p, {}, 8, 250, 62000 + rep);
    const GlobalTestResult r = global_test(bench, sim);
    combined += r.significant;
    outlet += r.outlet_p_value < 0.05;
  }
  EXPECT_GT(combined, outlet + 10) << "power: stage counts " << combined << " %, outlet alone " << outlet << " %";
  std::printf("[ measured ] power against +1.5 %% bridging slips: stage counts %d %%, outlet alone %d %%\n", combined,
              outlet);
}

TEST(DiagnosisGlobalTest, ABenchStageTheSimulationDoesNotObserveIsAnError) {
  const StandInParams p;
  const auto bench = simulate_stand_in_runs(p, {}, 2, 50, 1);
  const auto sim = outlet_only(simulate_stand_in_runs(p, {}, 2, 50, 2));
  try {
    global_test(bench, sim);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(),
                ::testing::HasSubstr("the bench observes I collecting on every passage, the simulation does not"));
  }
}

}  // namespace
}  // namespace spudsim
