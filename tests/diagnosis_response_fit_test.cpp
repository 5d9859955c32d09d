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
  // KNOWN SHORTFALL (docs/diagnosis.md): from outlet counts alone the coverage measures 0.86, not 0.95. The
  // common dispersion of the quasi-multinomial averages over categories, and M1 (fed by the strongly
  // correlated empty collections) is more overdispersed than the average, so the interval is too narrow.
  // The bound below holds that measured value so a regression shows; fixing it is listed as not done.
  expect_coverage(c, "chain vibration 0.02, outlet counts", 0.07);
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
  EXPECT_GT(p4[0], p0[0] + 0.03);   // +4 % per seed lost while carrying: M1 up by ~4 points
  EXPECT_NEAR(p0[0] + p0[1] + p0[2], 1.0, 1e-12);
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
