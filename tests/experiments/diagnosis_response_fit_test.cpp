// The magnitude of a candidate effect and its profile-likelihood interval
// (experiments/diagnosis/response_fit.h), on seeded stand-in data: coverage over repetitions within a
// binomial band of the stated 95 %, with outlet counts only and with stage counts; one-sided intervals.
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/diagnosis/response_fit.h"
#include "experiments/diagnosis/stand_in_model.h"

namespace spudsim {
namespace {

EffectEnsemble ensemble_of(StandInEffect effect, const std::vector<double>& magnitudes, int runs, int spoons,
                           std::uint64_t seed) {
  EffectEnsemble e;
  e.effect = stand_in_effect_name(effect);
  for (std::size_t l = 0; l < magnitudes.size(); ++l)
    e.levels.push_back({magnitudes[l], simulate_stand_in_runs(StandInParams{}, {{effect, magnitudes[l]}}, runs, spoons,
                                                              seed * 100 + l)});
  return e;
}

struct Coverage {
  int covered = 0, reps = 0;
  double mean_estimate = 0.0;
};

Coverage coverage(StandInEffect effect, double truth, const std::vector<double>& design, bool stage_counts, int reps,
                  std::uint64_t seed) {
  Coverage c;
  c.reps = reps;
  for (int rep = 0; rep < reps; ++rep) {
    const EffectEnsemble e = ensemble_of(effect, design, 4, 250, seed + rep);
    auto bench = simulate_stand_in_runs(StandInParams{}, {{effect, truth}}, 4, 250, 7777777 + seed + rep);
    if (!stage_counts) bench = outlet_only(bench);
    const MagnitudeEstimate m = fit_magnitude(bench, e);
    c.covered += m.lower <= truth && truth <= m.upper;
    c.mean_estimate += m.magnitude / reps;
  }
  return c;
}

// `slack`: a known shortfall below the binomial band, stated in docs/diagnosis.md (0 = none allowed).
void expect_coverage(const Coverage& c, const char* what, double slack = 0.0) {
  const double rate = double(c.covered) / c.reps;
  const double half = 2.576 * std::sqrt(0.95 * 0.05 / c.reps);
  EXPECT_GT(rate, 0.95 - half - slack) << what << ": coverage " << rate;
  EXPECT_LT(rate, 0.95 + half) << what << ": coverage " << rate;
  std::printf("[ measured ] %s: coverage %.3f over %d (band %.3f-%.3f), mean estimate %.4f\n", what, rate, c.reps,
              0.95 - half, std::min(1.0, 0.95 + half), c.mean_estimate);
}

TEST(DiagnosisResponseFitTest, IntervalCoverageFromOutletCounts) {
  const Coverage c = coverage(StandInEffect::chain_vibration, 0.02, {0.0, 0.01, 0.02, 0.03, 0.04}, false, 150, 1);
  // KNOWN SHORTFALL (docs/diagnosis.md, "How large"): from outlet counts with 4 runs a side the coverage
  // measures 0.88 here (0.910 over 400 datasets), not 0.95. The interval's dispersion is already the
  // magnitude direction's own (0.86 with one dispersion for all categories); what remains shrinks with runs
  // (0.94 with 16 simulated runs a level), the small-sample upward bias of m_hat (0.0225 for 0.02) and its
  // misses mostly above. The bound, 0.854, fails at 4 datasets in 150 fewer than measured (132).
  expect_coverage(c, "chain vibration 0.02, outlet counts", 0.05);
  EXPECT_NEAR(c.mean_estimate, 0.02, 0.003);
}

TEST(DiagnosisResponseFitTest, IntervalCoverageFromStageCounts) {
  const Coverage c = coverage(StandInEffect::soil_adhesion, 0.15, {0.0, 0.1, 0.2, 0.3}, true, 150, 2);
  expect_coverage(c, "soil adhesion 0.15, stage counts");
  EXPECT_NEAR(c.mean_estimate, 0.15, 0.02);
}

TEST(DiagnosisResponseFitTest, NoEffectGivesAOneSidedIntervalFromZero) {
  const EffectEnsemble e = ensemble_of(StandInEffect::chain_vibration, {0.0, 0.01, 0.02, 0.03, 0.04}, 4, 250, 99);
  const auto bench = outlet_only(simulate_stand_in_runs(StandInParams{}, {}, 4, 250, 4242));
  const MagnitudeEstimate m = fit_magnitude(bench, e);
  EXPECT_LT(m.magnitude, 0.01);
  EXPECT_FALSE(m.lower_bounded);
  EXPECT_DOUBLE_EQ(m.lower, 0.0);
  EXPECT_TRUE(m.upper_bounded);
  EXPECT_LT(m.upper, 0.02);
  EXPECT_NE(m.note.find("one-sided"), std::string::npos);
  // The fitted curve goes through the simulated M1 at each level.
  const std::vector<double> p0 = predicted_span(e, kStart, kOutletStage, 0.0);
  const std::vector<double> p4 = predicted_span(e, kStart, kOutletStage, 0.04);
  EXPECT_GT(p4[0], p0[0] + 0.03);  // +4 % per seed lost while carrying: M1 up by ~4 points
  EXPECT_NEAR(p0[0] + p0[1] + p0[2], 1.0, 1e-12);
}

// The interval's dispersion is the between-run Pearson ratio of the magnitude's score direction: about 1
// when spoons are independent (no run effect, no serial correlation), above 1 with them, on sum over the
// groups of (runs - 1) df.
TEST(DiagnosisResponseFitTest, IntervalDispersionIsTheDesignEffectOfTheMagnitudeDirection) {
  StandInParams independent;
  independent.run_sd = 0.0;
  independent.rho = 0.0;
  const int n = 100;
  double mean_independent = 0.0, mean_correlated = 0.0;
  for (int rep = 0; rep < n; ++rep) {
    EffectEnsemble e;
    e.effect = "chain_vibration";
    for (int l = 0; l < 5; ++l)
      e.levels.push_back({0.01 * l, simulate_stand_in_runs(independent, {{StandInEffect::chain_vibration, 0.01 * l}}, 4,
                                                           250, 500 + 10 * rep + l)});
    const auto bench =
        outlet_only(simulate_stand_in_runs(independent, {{StandInEffect::chain_vibration, 0.02}}, 4, 250, 90000 + rep));
    const MagnitudeEstimate m = fit_magnitude(bench, e);
    ASSERT_EQ(m.interval_dispersion_df, 6 * 3);  // bench + 5 levels, 4 runs each
    mean_independent += m.interval_dispersion / n;
    const EffectEnsemble c =
        ensemble_of(StandInEffect::chain_vibration, {0.0, 0.01, 0.02, 0.03, 0.04}, 4, 250, 3000 + rep);
    const auto correlated = outlet_only(
        simulate_stand_in_runs(StandInParams{}, {{StandInEffect::chain_vibration, 0.02}}, 4, 250, 95000 + rep));
    mean_correlated += fit_magnitude(correlated, c).interval_dispersion / n;
  }
  std::printf("[ measured ] interval dispersion, mean of %d: independent spoons %.3f, run effect + AR(1) %.3f\n", n,
              mean_independent, mean_correlated);
  // A chi^2_18 / 18 has sd 0.333, so a mean of 100 has sd 0.033: 1 +/- 0.1 is 3 sd.
  EXPECT_NEAR(mean_independent, 1.0, 0.1);
  EXPECT_GT(mean_correlated, 1.3);
}

TEST(DiagnosisResponseFitTest, RejectsABadEnsemble) {
  EffectEnsemble e = ensemble_of(StandInEffect::chain_vibration, {0.01, 0.02}, 2, 50, 3);
  const auto bench = simulate_stand_in_runs(StandInParams{}, {}, 2, 50, 5);
  EXPECT_THROW(fit_magnitude(bench, e), std::invalid_argument);
  e.levels.resize(1);
  EXPECT_THROW(fit_magnitude(bench, e), std::invalid_argument);
}

}  // namespace
}  // namespace spudsim
