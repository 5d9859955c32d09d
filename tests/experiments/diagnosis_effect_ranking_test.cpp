// Effect ranking and its verdict (experiments/diagnosis/effect_ranking.h) on seeded stand-in data
// (stand_in_model.h): a withheld soil adhesion is named with an interval about the truth; base-model data
// give "no significant gap" about 1 - alpha of the time; bounce_out and collect_shift (not in the library) are
// "unexplained" at stages IV and I (from outlet counts: I among the stages that can explain the gap); the naming
// threshold calibrated on labelled datasets keeps false naming at its target.
// Every rate is printed as "[ measured ]"; docs/diagnosis.md ("Which: effect ranking") gives the values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "experiments/diagnosis/effect_ranking.h"

namespace spudsim {
namespace {

// The candidate library: every stand-in effect but bounce_out, three magnitudes each (quadratic response).
std::vector<StandInLibraryEffect> library() {
  return {{StandInEffect::size_variation, {0.0, 0.25, 0.5}},
          {StandInEffect::friction_variability, {0.0, 0.02, 0.04}},
          {StandInEffect::soil_adhesion, {0.0, 0.2, 0.4}},
          {StandInEffect::chain_vibration, {0.0, 0.02, 0.04}}};
}

// 99 % two-sided normal band of a binomial proportion p over n trials.
double half_band(double p, int n) { return 2.576 * std::sqrt(p * (1.0 - p) / n); }

void report(const char* what, int hits, int n) {
  std::printf("[ measured ] %s: %d / %d = %.3f\n", what, hits, n, double(hits) / n);
}

// Bench 4 runs x 250 spoons, every simulated level 4 x 250 (the sizes of the other diagnosis tests).
EffectRanking dataset(const std::vector<EffectSetting>& truth, bool stage_counts, std::uint64_t seed) {
  return rank_stand_in(library(), truth, 4, 4, 250, stage_counts, seed);
}

const RankedEffect* find(const EffectRanking& r, const std::string& effect) {
  for (const RankedEffect& e : r.ranking)
    if (e.effect == effect) return &e;
  return nullptr;
}

TEST(DiagnosisEffectRankingTest, LargeSoilAdhesionIsNamedWithItsMagnitude) {
  // Soil adhesion 0.3 at II (~12 % multiples against ~2 %), bench with outlet counts only.
  const double truth = 0.3;
  const int n = 60;
  int named = 0, named_or_ambiguous = 0, covered = 0, both = 0;
  double mean = 0.0;
  for (int i = 0; i < n; ++i) {
    const EffectRanking r = dataset({{StandInEffect::soil_adhesion, truth}}, false, 1000 + i);
    const bool is_named = r.kind == VerdictKind::named && r.named == "soil_adhesion";
    const bool among = is_named || (r.kind == VerdictKind::ambiguous &&
                                    (r.named == "soil_adhesion" || r.alternative == "soil_adhesion"));
    const MagnitudeEstimate& m = find(r, "soil_adhesion")->estimate;
    const bool in = m.lower <= truth && truth <= m.upper;
    named += is_named;
    named_or_ambiguous += among;
    covered += in;
    both += among && in;
    mean += m.magnitude / n;
  }
  report("soil adhesion 0.3, outlet counts: named", named, n);
  report("soil adhesion 0.3, outlet counts: named or ambiguous with it", named_or_ambiguous, n);
  report("soil adhesion 0.3, outlet counts: 95 % interval contains 0.3", covered, n);
  report("soil adhesion 0.3, outlet counts: named or ambiguous with it AND interval contains 0.3", both, n);
  std::printf("[ measured ] soil adhesion 0.3: mean estimate %.4f\n", mean);
  // The global test misses a 10-point rise in multiples essentially never, and no other library effect makes
  // multiples, so "named or ambiguous with it" should fail only by the residual test's false alarm (~alpha):
  // at least 54 of 60 (0.90; the 99 % binomial band about 0.95 for 60 datasets reaches 0.878).
  EXPECT_GE(named_or_ambiguous, n - 6);
  // Coverage: the outlet-only interval is known to cover less than 0.95 with 4 runs a side (0.88 in the
  // response-fit test, 0.91 over 400 datasets; docs, "How large"). 55 / 60 here. The bound is the lower end
  // of the 99 % binomial band about 0.86 for 60 datasets (0.86 - 2.576 sqrt(0.86 0.14 / 60) = 0.745).
  EXPECT_GE(double(covered) / n, 0.86 - half_band(0.86, n));
  EXPECT_GE(double(both) / n, 0.86 - half_band(0.86, n) - 0.1);
  EXPECT_NEAR(mean, truth, 0.03);
}

TEST(DiagnosisEffectRankingTest, LargeSoilAdhesionIsNamedFromStageCounts) {
  const double truth = 0.3;
  const int n = 20;
  int among = 0, covered = 0;
  for (int i = 0; i < n; ++i) {
    const EffectRanking r = dataset({{StandInEffect::soil_adhesion, truth}}, true, 2000 + i);
    among += (r.kind == VerdictKind::named && r.named == "soil_adhesion") ||
             (r.kind == VerdictKind::ambiguous && (r.named == "soil_adhesion" || r.alternative == "soil_adhesion"));
    const MagnitudeEstimate& m = find(r, "soil_adhesion")->estimate;
    covered += m.lower <= truth && truth <= m.upper;
  }
  report("soil adhesion 0.3, stage counts: named or ambiguous with it", among, n);
  report("soil adhesion 0.3, stage counts: interval contains 0.3", covered, n);
  // With stage counts the residual is tested on four spans; the stage I span alone alarms ~0.10 of the
  // time at 0.05 (docs, "Known limits"), so "unexplained at I" takes ~10 %: at least 14 of 20 (0.70; the
  // 99 % binomial band about 0.9 for 20 datasets reaches 0.73, less one dataset for the coarse count).
  EXPECT_GE(among, 14);
  // Coverage with stage counts at 0.3 (design 0/0.2/0.4) measures 17/20 here (15/20 with one dispersion
  // for the interval, before the magnitude direction's own). Bound: the lower end of the 99 % band about
  // 0.86 for 20 datasets, 0.66 -> 13.
  EXPECT_GE(covered, 13);
}

TEST(DiagnosisEffectRankingTest, BaseModelDataGiveNoSignificantGap) {
  const int n = 200;
  int none = 0, named = 0;
  for (int i = 0; i < n; ++i) {
    const EffectRanking r = dataset({}, false, 3000 + i);
    none += r.kind == VerdictKind::no_significant_gap;
    named += r.kind == VerdictKind::named;
  }
  report("base model: no significant gap", none, n);
  report("base model: an effect named", named, n);
  // 1 - alpha = 0.95; 99 % binomial band over 200 datasets: 0.910-0.990.
  EXPECT_GE(double(none) / n, 0.95 - half_band(0.95, n));
  EXPECT_LE(double(none) / n, 0.95 + half_band(0.95, n));
  EXPECT_LE(double(named) / n, 0.05 + half_band(0.05, n));
}

TEST(DiagnosisEffectRankingTest, BounceOutIsUnexplainedAtStageIV) {
  // bounce_out 0.05 (5 % of seeds lost at the outlet), not in the library; the bench has stage counts.
  const int n = 40;
  int at_iv = 0, unexplained = 0, named = 0, no_gap = 0;
  for (int i = 0; i < n; ++i) {
    const EffectRanking r = dataset({{StandInEffect::bounce_out, 0.05}}, true, 4000 + i);
    no_gap += r.kind == VerdictKind::no_significant_gap;
    unexplained += r.kind == VerdictKind::unexplained;
    at_iv += r.kind == VerdictKind::unexplained && r.residual_stage == kOutletStage;
    named += r.kind == VerdictKind::named;
    if (i == 0) std::printf("[ example  ] %s\n", r.verdict.c_str());
  }
  report("bounce_out 0.05, stage counts: unexplained", unexplained, n);
  report("bounce_out 0.05, stage counts: unexplained at IV", at_iv, n);
  report("bounce_out 0.05, stage counts: an effect named", named, n);
  report("bounce_out 0.05, stage counts: no significant gap", no_gap, n);
  // Misses come from the global test (power ~0.95 against +5 points of M1 at these sizes) and, rarely, from
  // the stage I residual's liberal false alarm taking the smallest p: at least 0.8.
  EXPECT_GE(double(at_iv) / n, 0.8);
  EXPECT_LE(named, 2);
}

TEST(DiagnosisEffectRankingTest, CollectShiftIsUnexplainedAtStageIFromStageCounts) {
  // collect_shift 1.0 (spoons fill more easily: M1 about 1 % against 2 %, multiples about 4 % against 1.5 %),
  // not in the library, bench with stage counts: a second withheld effect, at the other end of the pipeline
  // from bounce_out.
  const int n = 20;
  int at_i = 0, named = 0;
  for (int i = 0; i < n; ++i) {
    const EffectRanking r = dataset({{StandInEffect::collect_shift, 1.0}}, true, 6000 + i);
    at_i += r.kind == VerdictKind::unexplained && r.residual_stage == 0;
    named += r.kind == VerdictKind::named;
    if (i == 0) std::printf("[ example  ] %s\n", r.verdict.c_str());
  }
  report("collect_shift 1.0, stage counts: unexplained at I", at_i, n);
  report("collect_shift 1.0, stage counts: an effect named", named, n);
  // Misses are "no significant gap": Fisher's combination over the four spans dilutes an effect on one of
  // them (measured: unexplained at I in 175 of 200 datasets, seeds 6000-6199, 0.875). Bound 14 of 20: the
  // lower end of the 99 % binomial band about 0.875 for 20 datasets (0.685).
  EXPECT_GE(at_i, 14);
  EXPECT_LE(named, 1);
}

TEST(DiagnosisEffectRankingTest, OutletOnlyUnexplainedGapNamesTheStagesThatCanExplainIt) {
  // collect_shift 1.0 with outlet counts only and a larger bench (4 x 1000 spoons, every level 4 x 1000).
  // Soil adhesion gives the extra multiples but not the fewer misses; when the residual test sees the misses,
  // the verdict must list the stages that could alone explain the gap from the base model: I (the truth) and
  // II (less clearing and fewer slips) can; III and IV, which can only lose fewer seeds than simulated, cannot
  // reach M1 ~1 % (their floor is the simulated empty spoons and slips, ~1.6 %).
  const int n = 40;
  int unexplained = 0, truth_possible = 0, late_ruled_out = 0, named = 0;
  for (int i = 0; i < n; ++i) {
    const EffectRanking r =
        rank_stand_in(library(), {{StandInEffect::collect_shift, 1.0}}, 4, 4, 1000, false, 6100 + i);
    named += r.kind == VerdictKind::named;
    if (r.kind != VerdictKind::unexplained) continue;
    ++unexplained;
    const auto& p = r.residual_stages_possible;
    const auto has = [&](int k) { return std::find(p.begin(), p.end(), k) != p.end(); };
    truth_possible += has(0);
    late_ruled_out += !has(2) && !has(3);
    EXPECT_FALSE(r.residual_summary.empty());
    if (p.size() == 1) {
      EXPECT_EQ(r.residual_stage, p.front());
    }
    if (unexplained == 1) std::printf("[ example  ] %s\n", r.verdict.c_str());
  }
  report("collect_shift 1.0, outlet counts (4 x 1000): unexplained", unexplained, n);
  report("collect_shift 1.0, outlet counts: of those, stage I among the possible", truth_possible, unexplained);
  report("collect_shift 1.0, outlet counts: of those, III and IV ruled out", late_ruled_out, unexplained);
  report("collect_shift 1.0, outlet counts: soil adhesion (or another effect) named", named, n);
  // Unexplained in 145 of 300 datasets (0.483, seeds 7000-7299; the rest mostly name soil adhesion: docs,
  // "Limits of the ranking"); bound 11 of 40 (0.28, the lower end of the 99 % binomial band about 0.483).
  EXPECT_GE(unexplained, 11);
  // "Ruled out" is a claim held at alpha: the truth is ruled out in at most alpha of the datasets (+1 for
  // the small count).
  EXPECT_GE(truth_possible, unexplained - 1 - unexplained / 20);
  EXPECT_GE(double(late_ruled_out), 0.8 * unexplained);
}

TEST(DiagnosisEffectRankingTest, OutletOnlyUnexplainedVerdictListsPossibleAndRuledOutStages) {
  EffectRanking r;
  r.global.significant = true;
  RankedEffect a;
  a.effect = "soil_adhesion";
  a.candidate = 0;
  a.qaic_gain = 12.0;
  r.ranking = {a, RankedEffect{}};
  r.best = 0;
  r.runner_up = 1;
  r.residual_significant = true;
  EXPECT_EQ(
      with_naming_threshold(r, 2.0).verdict,
      "unexplained (even soil_adhesion leaves a significant gap; outlet counts only: stage counts would locate it)");
  r.residual_summary = "stages that can explain the outlet counts alone: I collecting, II bridging";
  r.residual_stages_possible = {0, 1};
  EXPECT_EQ(with_naming_threshold(r, 2.0).verdict,
            "unexplained (even soil_adhesion leaves a significant gap; from outlet counts, stage I collecting or II "
            "bridging could alone explain what remains, III carrying or IV throwing ruled out; stage counts would "
            "tell which)");
  r.residual_stages_possible = {};
  EXPECT_EQ(with_naming_threshold(r, 2.0).verdict,
            "unexplained (even soil_adhesion leaves a significant gap; from outlet counts, no single stage alone can "
            "explain what remains)");
  r.residual_stages_possible = {3};
  r.residual_stage = 3;
  EXPECT_EQ(with_naming_threshold(r, 2.0).verdict,
            "unexplained at stage IV throwing (even soil_adhesion leaves a significant gap there; from outlet counts, "
            "the only stage that can alone explain it)");
}

TEST(DiagnosisEffectRankingTest, OutletOnlyLossesAreAmbiguousWithASeparatingSpan) {
  // friction_variability (II slips) and chain_vibration (III losses) both only lose seeds: outlet counts
  // cannot tell them apart, so the verdict should be "ambiguous" and point at a span where they differ.
  const int n = 20;
  int ambiguous = 0, pointed = 0;
  for (int i = 0; i < n; ++i) {
    const EffectRanking r = dataset({{StandInEffect::chain_vibration, 0.04}}, false, 5000 + i);
    if (r.kind != VerdictKind::ambiguous) continue;
    ++ambiguous;
    pointed += r.separating_to >= 0 && !r.separating_observed;
    if (ambiguous == 1) std::printf("[ example  ] %s\n", r.verdict.c_str());
  }
  report("chain vibration 0.04, outlet counts: ambiguous", ambiguous, n);
  report("chain vibration 0.04, outlet counts: ambiguous with an unmeasured separating span", pointed, n);
  EXPECT_GE(ambiguous, 12);
  EXPECT_EQ(pointed, ambiguous);
}

EffectRanking synthetic(double lead, const std::string& best) {
  EffectRanking r;
  r.global.significant = true;
  RankedEffect a, b;
  a.effect = best;
  a.candidate = 0;
  a.parameters = 1;
  a.qaic_gain = 10.0 + lead;
  b.effect = kBaseModel;
  b.qaic_gain = 10.0;  // (gain of a stand-in runner-up)
  b.effect = best == "x" ? "y" : "x";
  b.candidate = 1;
  r.ranking = {a, b};
  r.best = 0;
  r.runner_up = 1;
  r.lead = lead;
  return r;
}

TEST(DiagnosisEffectRankingTest, CalibrationPicksTheSmallestThresholdMeetingTheTarget) {
  std::vector<LabelledRanking> d;
  for (int i = 0; i < 10; ++i) d.push_back({"x", synthetic(1.0 + i, "x")});  // right names, leads 1..10
  d.push_back({"y", synthetic(3.0, "x")});                                   // wrong name, lead 3
  d.push_back({"y", synthetic(5.0, "x")});                                   // wrong name, lead 5
  LabelledRanking base{kBaseModel, synthetic(0.0, "x")};
  base.ranking.global.significant = false;
  d.push_back(base);
  const ThresholdCalibration c = calibrate_thresholds(d, 0.0);
  EXPECT_GT(c.threshold, 5.0);  // naming must stop above the larger wrong lead
  EXPECT_LT(c.threshold, 5.0 + 1e-9);
  EXPECT_EQ(c.false_naming_rate, 0.0);
  EXPECT_NEAR(c.missed_effect_rate, 7.0 / 12.0, 1e-12);  // leads 1..5 of x missed, and both y
  const ThresholdCalibration loose = calibrate_thresholds(d, 1.0 / 13.0);
  EXPECT_GT(loose.threshold, 3.0);  // one wrong naming (lead 5) of 13 allowed
  EXPECT_LT(loose.threshold, 3.0 + 1e-9);
  EXPECT_NEAR(loose.wrong_naming_rate, 1.0 / 12.0, 1e-12);
}

StandInCalibrationDesign calibration_design(std::uint64_t seed, bool stage_counts, int per_truth) {
  StandInCalibrationDesign d;
  d.library = library();
  d.truths = {{StandInEffect::size_variation, 0.4},
              {StandInEffect::friction_variability, 0.03},
              {StandInEffect::soil_adhesion, 0.3},
              {StandInEffect::chain_vibration, 0.03}};
  d.datasets_per_truth = per_truth;
  d.bench_stage_counts = stage_counts;
  d.seed = seed;
  d.target = 0.05;
  return d;
}

void print(const char* what, const ThresholdCalibration& c) {
  std::printf(
      "[ measured ] %s (%d base + %d effect datasets): threshold %.2f, false naming %.3f (base %.3f, wrong "
      "effect %.3f), missed effect %.3f; at threshold 0: false naming %.3f\n",
      what, c.base_datasets, c.effect_datasets, c.threshold, c.false_naming_rate, c.base_naming_rate,
      c.wrong_naming_rate, c.missed_effect_rate, c.curve.front().second);
}

TEST(DiagnosisEffectRankingTest, CalibratedThresholdFromOutletCounts) {
  // Outlet counts only: the three loss effects (size_variation's empty spoons, friction slips, carrying
  // losses) look alike at the outlet, so low thresholds name wrong effects and the calibration must raise it.
  const StandInCalibrationDesign d = calibration_design(6, false, 20);
  const ThresholdCalibration c = calibrate_thresholds_stand_in(d);
  print("calibration, outlet counts", c);
  EXPECT_EQ(c.base_datasets, 20);
  EXPECT_EQ(c.effect_datasets, 80);
  EXPECT_LE(c.false_naming_rate, d.target);  // by construction
  for (std::size_t i = 1; i < c.curve.size(); ++i) EXPECT_LE(c.curve[i].second, c.curve[i - 1].second + 1e-12);
  EXPECT_GT(c.curve.front().second, d.target);  // naming on any lead is too liberal here
  EXPECT_GT(c.threshold, 0.0);
  // Soil adhesion is named at any sensible threshold (~0.95 of its datasets), the loss effects rarely
  // (outlet counts cannot tell them apart) and a quarter of the small ones are not detected at all: the
  // missed rate is bounded by 1 - 0.25 x 0.8 (a quarter of the effect data is soil, named >= 0.8).
  EXPECT_LE(c.missed_effect_rate, 0.8);
  // Out of sample: the chosen threshold on fresh datasets (another seed) keeps false naming near the
  // target: below target + the 99 % binomial half-band for 100 datasets.
  StandInCalibrationDesign fresh = calibration_design(7, false, 20);
  fresh.options.naming_threshold = c.threshold;
  int wrong = 0, n = 0;
  for (int t = -1; t < int(fresh.truths.size()); ++t)
    for (int i = 0; i < fresh.datasets_per_truth; ++i, ++n) {
      std::vector<EffectSetting> truth;
      if (t >= 0) truth.push_back(fresh.truths[std::size_t(t)]);
      const EffectRanking r =
          rank_stand_in(fresh.library, truth, 4, 4, 250, false, 900000 + 1000 * (t + 1) + i, fresh.options);
      wrong += r.kind == VerdictKind::named && (t < 0 || r.named != stand_in_effect_name(truth[0].effect));
    }
  report("calibrated threshold, fresh outlet-count datasets: false naming", wrong, n);
  EXPECT_LE(double(wrong) / n, d.target + half_band(d.target, n));
}

TEST(DiagnosisEffectRankingTest, CalibratedThresholdFromStageCounts) {
  // With stage counts every library effect has its own span, so wrong namings are rare at any threshold.
  const StandInCalibrationDesign d = calibration_design(8, true, 8);
  const ThresholdCalibration c = calibrate_thresholds_stand_in(d);
  print("calibration, stage counts", c);
  EXPECT_LE(c.false_naming_rate, d.target);
  EXPECT_LE(c.threshold, 4.0);  // little penalty needed (measured: see the print)
  // Missed: the global test on the outlet misses friction 0.03 / chain 0.03 (+3 points of M1) about half the
  // time at these sizes, and the stage I residual alarms ~0.1: at most 0.5.
  EXPECT_LE(c.missed_effect_rate, 0.5);
}

TEST(DiagnosisEffectRankingTest, RankingIsOrderedAndRejectsAnEmptyLibrary) {
  const EffectRanking r = dataset({{StandInEffect::soil_adhesion, 0.3}}, false, 77);
  ASSERT_EQ(r.ranking.size(), 5u);  // the base model and four effects
  for (std::size_t i = 1; i < r.ranking.size(); ++i) EXPECT_GE(r.ranking[i - 1].qaic_gain, r.ranking[i].qaic_gain);
  bool base_seen = false;
  for (const RankedEffect& e : r.ranking)
    if (e.candidate < 0) {
      base_seen = true;
      EXPECT_EQ(e.qaic_gain, 0.0);
      EXPECT_EQ(e.parameters, 0);
    } else {
      EXPECT_NEAR(e.qaic_gain, e.estimate.likelihood_ratio * e.estimate.dispersion / r.dispersion - 2.0, 1e-9);
    }
  EXPECT_TRUE(base_seen);
  EXPECT_EQ(r.ranking[std::size_t(r.best)].effect, "soil_adhesion");
  EXPECT_NE(r.verdict.find("named: soil_adhesion (magnitude"), std::string::npos) << r.verdict;
  // A higher threshold than the lead turns the same ranking into "ambiguous" without refitting.
  const EffectRanking a = with_naming_threshold(r, r.lead + 1.0);
  EXPECT_EQ(a.kind, VerdictKind::ambiguous);
  EXPECT_EQ(a.named, "soil_adhesion");
  const std::vector<RunCounts> bench = simulate_stand_in_runs(StandInParams{}, {}, 2, 50, 5);
  EXPECT_THROW(rank_effects(bench, bench, {}), std::invalid_argument);
}

// The caveats a verdict carries (effect_ranking.h): from outlet counts a named effect does not exclude one
// outside the library, and few runs make the interval short of its level; stage counts and many runs do not
// need either, and "no significant gap" needs neither.
TEST(DiagnosisEffectRankingTest, AVerdictFromOutletCountsStatesWhatItCannotExclude) {
  auto has = [](const EffectRanking& r, const std::string& text) {
    return std::any_of(r.caveats.begin(), r.caveats.end(),
                       [&](const std::string& c) { return c.find(text) != std::string::npos; });
  };
  // The first named dataset of a seed range (naming rates are the other tests' business).
  auto first_named = [](int bench_runs, int sim_runs, bool stage_counts, std::uint64_t seed) {
    for (std::uint64_t s = seed; s < seed + 10; ++s) {
      EffectRanking r =
          rank_stand_in(library(), {{StandInEffect::soil_adhesion, 0.3}}, bench_runs, sim_runs, 250, stage_counts, s);
      if (r.kind == VerdictKind::named) return r;
    }
    ADD_FAILURE() << "no named dataset in seeds " << seed << "-" << seed + 9;
    return EffectRanking{};
  };
  const EffectRanking outlet = first_named(4, 4, false, 1000);
  EXPECT_TRUE(outlet.outlet_only);
  EXPECT_EQ(outlet.fewest_runs, 4);
  ASSERT_EQ(outlet.caveats.size(), 2u);
  EXPECT_TRUE(has(outlet, "outside the library that changes the outlet counts as soil_adhesion does"));
  EXPECT_TRUE(has(outlet, "with 4 runs in the smallest group"));

  const EffectRanking many = first_named(16, 16, false, 1000);
  EXPECT_EQ(many.fewest_runs, 16);
  ASSERT_EQ(many.caveats.size(), 1u);
  EXPECT_TRUE(has(many, "outside the library"));

  const EffectRanking staged = first_named(4, 4, true, 2000);
  EXPECT_FALSE(staged.outlet_only);
  EXPECT_TRUE(staged.caveats.empty());

  // A threshold no lead reaches makes the same data ambiguous; the caveats follow the new verdict.
  const EffectRanking strict = with_naming_threshold(outlet, 1e9);
  EXPECT_EQ(strict.kind, VerdictKind::ambiguous);
  EXPECT_EQ(strict.caveats.size(), 2u);

  for (int i = 0; i < 20; ++i) {
    const EffectRanking none = dataset({}, false, 3000 + i);
    if (none.kind != VerdictKind::no_significant_gap) continue;
    EXPECT_TRUE(none.caveats.empty()) << "seed " << 3000 + i;
  }
}

}  // namespace
}  // namespace spudsim
