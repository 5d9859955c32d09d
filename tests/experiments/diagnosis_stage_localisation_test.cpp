// Where the gap lies (experiments/diagnosis/stage_localisation.h), on seeded stand-in data: with stage
// counts, the span tests find the stage an effect acts on and keep the family-wise false-alarm rate; with
// outlet counts only, the reachable-set check keeps the true stage and rules out those that cannot explain.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/diagnosis/stage_localisation.h"
#include "experiments/diagnosis/stand_in_model.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;

double band99_upper(double p, int n) { return p + 2.576 * std::sqrt(p * (1.0 - p) / n); }

TEST(DiagnosisStageLocalisationTest, HolmAdjustment) {
  const std::vector<double> a = holm_adjust({0.01, 0.04, 0.03, 0.005});
  EXPECT_DOUBLE_EQ(a[3], 0.02);  // 4 x 0.005
  EXPECT_DOUBLE_EQ(a[0], 0.03);  // 3 x 0.01
  EXPECT_DOUBLE_EQ(a[2], 0.06);  // 2 x 0.03
  EXPECT_DOUBLE_EQ(a[1], 0.06);  // max(1 x 0.04, 0.06): monotone
}

TEST(DiagnosisStageLocalisationTest, StageCountsLocateTheEffectsStage) {
  const StandInParams p;
  const int reps = 100;
  int found = 0, other = 0, base_any = 0;
  for (int rep = 0; rep < reps; ++rep) {
    const auto sim = simulate_stand_in_runs(p, {}, 8, 250, 300000 + rep);
    const auto bench = simulate_stand_in_runs(p, {{StandInEffect::chain_vibration, 0.03}}, 4, 250, 400000 + rep);
    const LocalisationResult r = localise_gap(bench, sim);
    ASSERT_TRUE(r.stage_counts);
    ASSERT_EQ(r.spans.size(), 4u);
    found += r.spans[2].significant;  // III carrying
    other += r.spans[0].significant || r.spans[1].significant || r.spans[3].significant;
    // The base model against itself: Holm keeps the family-wise error rate at alpha.
    const auto null_bench = simulate_stand_in_runs(p, {}, 4, 250, 500000 + rep);
    const LocalisationResult n = localise_gap(null_bench, sim);
    bool any = false;
    for (const SpanTestResult& s : n.spans) any = any || s.significant;
    base_any += any;
  }
  EXPECT_GE(found, 90) << "III carrying found in " << found << " of " << reps;
  EXPECT_LE(double(other) / reps, band99_upper(0.05, reps)) << "other spans flagged in " << other;
  EXPECT_LE(double(base_any) / reps, band99_upper(0.05, reps)) << "family-wise false alarms " << base_any;
  std::printf("[ measured ] stage counts: III found %d/%d, other spans flagged %d/%d, base-model family-wise %d/%d\n",
              found, reps, other, reps, base_any, reps);
}

TEST(DiagnosisStageLocalisationTest, OutletCountsRuleOutStagesThatCannotMakeMultiples) {
  // Soil adhesion at II: ~13 % multiples where the simulation has ~2 %. Stages III and IV can only lose seeds
  // and the simulation holds few multiples after II. Stage I cannot beat II's clearing either (at most ~9 %
  // multiples), but the simulated 3-seed row it relies on rests on ~110 spoons, so it is ruled out less often.
  const StandInParams p;
  const int reps = 60;
  int true_kept = 0, others_out = 0, first_out = 0;
  std::string reason;
  for (int rep = 0; rep < reps; ++rep) {
    const auto sim = simulate_stand_in_runs(p, {}, 8, 250, 600000 + rep);
    const auto bench =
        outlet_only(simulate_stand_in_runs(p, {{StandInEffect::soil_adhesion, 0.3}}, 4, 250, 700000 + rep));
    const LocalisationResult r = localise_gap(bench, sim);
    ASSERT_FALSE(r.stage_counts);
    ASSERT_EQ(r.stages.size(), 4u);
    true_kept += r.stages[1].can_explain;
    others_out += !r.stages[2].can_explain && !r.stages[3].can_explain;
    first_out += !r.stages[0].can_explain;
    if (rep == 0) reason = r.stages[2].reason;
  }
  EXPECT_GE(true_kept, 54) << "II bridging kept in " << true_kept << " of " << reps;
  EXPECT_GE(others_out, 57) << "III and IV both ruled out in " << others_out << " of " << reps;
  EXPECT_GE(first_out, 30) << "I ruled out in " << first_out << " of " << reps;
  EXPECT_THAT(reason, HasSubstr("multiple"));
  EXPECT_THAT(reason, HasSubstr("hold 2 or more seeds after II bridging"));
  std::printf(
      "[ measured ] outlet only, soil adhesion: II kept %d/%d, III+IV ruled out %d/%d, I ruled out %d/%d; e.g. III: "
      "%s\n",
      true_kept, reps, others_out, reps, first_out, reps, reason.c_str());
}

TEST(DiagnosisStageLocalisationTest, OutletCountsKeepTheTrueStageOfALoss) {
  // Chain vibration (losses at III): every stage that can lose seeds could explain it from outlet counts
  // alone, so III must be kept, and the answer is not unique.
  const StandInParams p;
  const int reps = 60;
  int kept = 0, several = 0;
  for (int rep = 0; rep < reps; ++rep) {
    const auto sim = simulate_stand_in_runs(p, {}, 8, 250, 800000 + rep);
    const auto bench =
        outlet_only(simulate_stand_in_runs(p, {{StandInEffect::chain_vibration, 0.03}}, 4, 250, 900000 + rep));
    const LocalisationResult r = localise_gap(bench, sim);
    kept += r.stages[2].can_explain;
    several += r.located.size() >= 2;
  }
  EXPECT_GE(kept, 54);
  EXPECT_GE(several, 54);
}

}  // namespace
}  // namespace spudsim
