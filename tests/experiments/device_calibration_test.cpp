// The device calibration (`spudsim calibrate device`): the paper's counts and their noise, the campaign
// file's errors, the designs, resumption, and a whole campaign on a stand-in for `spudsim run` whose
// responses are known, so that the screening, the emulators and the history matching can be checked
// against the truth they should find.
#include "experiments/calibration/device_calibration.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>

#include "experiments/calibration/design_points.h"
#include "experiments/calibration/device_campaign.h"
#include "experiments/calibration/device_campaign_file.h"
#include "experiments/calibration/device_fit.h"
#include "experiments/calibration/device_targets.h"
#include "io/scene_error.h"
#include "test_support.h"

namespace spudsim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// ---- targets ----

TEST(DeviceTargets, CountsAreBinomialOverTheSeriesAndPicksAMeanOfItsSpoons) {
  const TargetDefinition& misses = *find_target("missing_after_clearing");
  // 3 misses in 32 at a model rate of 3/32: the binomial's variance and pmf.
  EXPECT_NEAR(series_variance(misses, 3.0, 0.0, 32), 32 * (3.0 / 32) * (29.0 / 32), 1e-12);
  const double p = 3.0 / 32;
  const double pmf3 = 4960.0 * p * p * p * std::pow(1 - p, 29);  // C(32, 3) = 4960
  EXPECT_NEAR(series_log_likelihood(misses, 3.0, 3.0, 0.0, 32), std::log(pmf3), 1e-9);
  // A model that never misses keeps half a spoon of rate: one paper miss stays possible.
  EXPECT_TRUE(std::isfinite(series_log_likelihood(misses, 1.0, 0.0, 0.0, 32)));
  EXPECT_NEAR(series_variance(misses, 0.0, 0.0, 32), 32 * (0.5 / 32) * (31.5 / 32), 1e-12);
  // Summary figures are per 32 spoons; a series of 160 scales them.
  EXPECT_DOUBLE_EQ(target_from_summary(misses, 2.0, 160), 10.0);

  const TargetDefinition& picks = *find_target("picks");
  EXPECT_NEAR(series_variance(picks, 2.0, 1.6, 32), 1.6 * 1.6 / 32, 1e-12);
  EXPECT_NEAR(implausibility(picks, 2.47, 2.0, 1.6, 32, 0.0, 0.0), 0.47 / (1.6 / std::sqrt(32.0)), 1e-9);
  // The emulator's variance and the discrepancy widen what is plausible.
  EXPECT_LT(implausibility(picks, 2.47, 2.0, 1.6, 32, 0.04, 0.1), implausibility(picks, 2.47, 2.0, 1.6, 32, 0.0, 0.0));

  const TargetDefinition& d = *find_target("D");  // in % of 160 spoons
  EXPECT_NEAR(series_variance(d, 98.0, 0.0, 160), 1e4 * 0.98 * 0.02 / 160, 1e-9);
  EXPECT_EQ(find_target("picked"), nullptr);

  // One series' 95 % interval: within the target's bounds, widened by the model's own uncertainty.
  const SeriesInterval none_missed = series_interval(misses, 0.0, 0.0, 32, 0.0);
  EXPECT_EQ(none_missed.lower, 0.0);
  EXPECT_NEAR(none_missed.upper, 1.96 * std::sqrt(32 * (0.5 / 32) * (31.5 / 32)), 1e-3);
  const SeriesInterval picks_interval = series_interval(picks, 2.0, 1.6, 32, 0.0);
  EXPECT_NEAR(picks_interval.upper - picks_interval.lower, 2 * 1.96 * 1.6 / std::sqrt(32.0), 1e-3);
  EXPECT_GT(series_interval(picks, 2.0, 1.6, 32, 0.1).upper, picks_interval.upper);
  EXPECT_LE(series_interval(d, 99.5, 0.0, 160, 0.0).upper, 100.0);
  EXPECT_TRUE(picks_interval.contains(2.5));
  EXPECT_FALSE(picks_interval.contains(2.6));
}

// ---- the campaign file ----

const char* const kCampaign = R"(scene: scene.yaml
set: [simulation.duration=1]
replicates: 2
parameters:
  - {key: device.layout.a, low: 0, high: 1, base: 0.5, why: "the stand-in's first dimension"}
  - {key: device.layout.b, low: 0, high: 1, base: 0.5, why: "the stand-in's second, which does nothing"}
levels:
  - {name: table5, spoons: 160, targets: {D: 94, M1: 5}}
  - name: rf_low
    set: ["interactions[0].rolling_friction=0.01"]
    targets: {picks: 2.728, missing_after_collecting: 2.816}
  - name: rf_high
    set: ["interactions[0].rolling_friction=0.12"]
    targets: {picks: 1.936}
  - name: sf_low
    set: ["interactions[0].static_friction=0.1"]
    held_out: true
    targets: {picks: 3.0}
feasibility: {max_impact_j: 5}
design: {screening_trajectories: 3, screening_grid: 4, points: 10, keep: 1, seed: 3, predict_replicates: 3}
history_matching: {cutoff: 3, samples: 3000}
)";

SceneError campaign_error(const std::string& text) {
  try {
    parse_device_campaign(text, "dir/campaign.yaml");
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return SceneError("", 0, "", "");
}

TEST(DeviceCampaignFile, EveryKeyIsReadAndTheSceneIsFoundBesideTheFile) {
  const DeviceCampaign c = parse_device_campaign(kCampaign, "dir/campaign.yaml");
  EXPECT_EQ(c.scene, "dir/scene.yaml");
  ASSERT_EQ(c.parameters.size(), 2u);
  EXPECT_EQ(c.parameters[1].key, "device.layout.b");
  ASSERT_EQ(c.levels.size(), 4u);
  EXPECT_EQ(c.levels[0].spoons, 160);
  EXPECT_EQ(c.levels[1].spoons, 32);
  EXPECT_DOUBLE_EQ(c.levels[1].targets.at("missing_after_collecting"), 2.816);
  EXPECT_TRUE(c.levels[3].held_out);
  EXPECT_EQ(c.design.keep, 1);
  EXPECT_EQ(c.matching.samples, 3000);
  EXPECT_EQ(c.overrides, std::vector<std::string>{"simulation.duration=1"});
}

TEST(DeviceCampaignFile, BadInputIsRefusedNamingTheLineKeyAndExpectation) {
  const std::string good = kCampaign;
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const std::size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return t.replace(at, from.size(), to);
  };
  SceneError e = campaign_error(
      with("low: 0, high: 1, base: 0.5, why: \"the stand-in's first", "low: 1, high: 0, base: 0.5, why: \"x"));
  EXPECT_THAT(e.what(), HasSubstr("parameters[0].high"));
  EXPECT_THAT(e.what(), HasSubstr("high > low"));
  e = campaign_error(with("base: 0.5, why: \"the stand-in's second", "base: 2, why: \"x"));
  EXPECT_THAT(e.what(), HasSubstr("parameters[1].base"));
  e = campaign_error(with("targets: {picks: 1.936}", "targets: {pick: 1.936}"));
  EXPECT_THAT(e.what(), HasSubstr("unknown target 'pick'"));
  EXPECT_EQ(e.line(), 14);
  e = campaign_error(with("{D: 94, M1: 5}", "{D: 194, M1: 5}"));
  EXPECT_THAT(e.what(), HasSubstr("levels[0].targets.D"));
  e = campaign_error(with("name: rf_high", "name: rf/high"));
  EXPECT_THAT(e.what(), HasSubstr("folder name"));
  e = campaign_error(with("interactions[0].rolling_friction=0.12", "device.layout.a=0.3"));
  EXPECT_THAT(e.what(), HasSubstr("sets a calibrated parameter"));
  e = campaign_error(with("why: \"the stand-in's second, which does nothing\"", "why: \"\""));
  EXPECT_THAT(e.what(), HasSubstr("where the range comes from"));
  e = campaign_error(with("screening_grid: 4", "screening_grid: 5"));
  EXPECT_THAT(e.what(), HasSubstr("even"));
  e = campaign_error(with("replicates: 2", "replicate: 2"));
  EXPECT_THAT(e.what(), HasSubstr("replicate"));
  EXPECT_EQ(e.line(), 3);
  e = campaign_error(with("set: [simulation.duration=1]", "set: [simulation.seed=4]"));
  EXPECT_THAT(e.what(), HasSubstr("simulation.seed"));
  EXPECT_THROW(read_device_campaign("/no/such/campaign.yaml"), SceneError);
}

// ---- designs ----

TEST(DeviceDesigns, MorrisStepsMoveOneCoordinateByDeltaWithinTheCube) {
  const auto trajectories = morris_trajectories(5, 4, 4, 9);
  ASSERT_EQ(trajectories.size(), 5u);
  for (const MorrisTrajectory& t : trajectories) {
    ASSERT_EQ(t.points.size(), 5u);
    std::vector<int> moved = t.moved;
    std::sort(moved.begin(), moved.end());
    EXPECT_EQ(moved, (std::vector<int>{0, 1, 2, 3}));  // each coordinate once
    for (std::size_t k = 0; k < 4; ++k) {
      EXPECT_NEAR(std::fabs(t.step[k]), 2.0 / 3.0, 1e-12);  // grid / (2 (grid - 1))
      for (std::size_t i = 0; i < 4; ++i) {
        const double change = t.points[k + 1][i] - t.points[k][i];
        EXPECT_NEAR(change, int(i) == t.moved[k] ? t.step[k] : 0.0, 1e-12);
        EXPECT_GE(t.points[k + 1][i], 0.0);
        EXPECT_LE(t.points[k + 1][i], 1.0);
      }
    }
  }
  EXPECT_EQ(morris_trajectories(5, 4, 4, 9)[2].points, trajectories[2].points);  // the same for the same seed
  EXPECT_THROW(morris_trajectories(1, 2, 3, 1), std::invalid_argument);
}

TEST(DeviceDesigns, TheLatinHypercubeUsesEveryStratumOnceAndTheMaximinPicksTheBestSpread) {
  const auto design = latin_hypercube(12, 3, 5);
  ASSERT_EQ(design.size(), 12u);
  for (std::size_t i = 0; i < 3; ++i) {
    std::vector<int> strata;
    for (const DesignPoint& p : design) strata.push_back(int(std::floor(p[i] * 12)));
    std::sort(strata.begin(), strata.end());
    for (int k = 0; k < 12; ++k) EXPECT_EQ(strata[std::size_t(k)], k);
  }
  // The best of 32 candidates spreads at least as far as a single draw, and farther for this seed.
  EXPECT_GT(smallest_distance(design), smallest_distance(latin_hypercube(12, 3, 5, 1)));
  EXPECT_EQ(latin_hypercube(12, 3, 5), design);
}

TEST(DeviceDesigns, TheHaltonSequenceIsStratifiedScrambledAndTheSameWhateverItsLength) {
  const auto points = halton_sequence(0, 27, 6, 11);
  ASSERT_EQ(points.size(), 27u);
  // The first 3^3 points of the base-3 coordinate: one in each stratum of 1/27; the first 2^4 of base 2:
  // one in each sixteenth.
  auto strata = [&](std::size_t coordinate, int n) {
    std::vector<int> s;
    for (int k = 0; k < n; ++k) s.push_back(int(std::floor(points[std::size_t(k)][coordinate] * n)));
    std::sort(s.begin(), s.end());
    return s;
  };
  std::vector<int> all27(27), all16(16);
  std::iota(all27.begin(), all27.end(), 0);
  std::iota(all16.begin(), all16.end(), 0);
  EXPECT_EQ(strata(1, 27), all27);
  EXPECT_EQ(strata(0, 16), all16);
  // Growing the design keeps its points; a stretch from the middle is the same stretch.
  const auto longer = halton_sequence(0, 40, 6, 11);
  EXPECT_TRUE(std::equal(points.begin(), points.end(), longer.begin()));
  EXPECT_EQ(halton_sequence(20, 7, 6, 11), std::vector<DesignPoint>(points.begin() + 20, points.end()));
  // The plain sequence's first 10 points in the bases 11 and 13 are k/11 and k/13: one line (correlation
  // 1). The scrambled ones are not on a line.
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (std::size_t k = 0; k < 10; ++k) {
    const DesignPoint& p = points[k];
    sx += p[4];
    sy += p[5];
    sxx += p[4] * p[4];
    syy += p[5] * p[5];
    sxy += p[4] * p[5];
  }
  const double n = 10.0;
  const double r = (sxy - sx * sy / n) / std::sqrt((sxx - sx * sx / n) * (syy - sy * sy / n));
  EXPECT_LT(std::fabs(r), 0.9);
  EXPECT_NE(halton_sequence(0, 5, 2, 12), halton_sequence(0, 5, 2, 11));
  EXPECT_THROW(halton_sequence(0, 5, 33, 1), std::invalid_argument);
}

// ---- a campaign on a stand-in for `spudsim run` ----

// Responses the stand-in gives: the picks fall with RF and rise with a; b does nothing but, past 0.9,
// makes an impact of 6 J (an infeasible design); below a = 0.05 the run is stopped by the guard (exit 3).
// The campaign's targets are its responses at a = 0.6, which the calibration should find.
std::string write_stand_in(const fs::path& dir) {
  const std::string counter = (dir / "calls.txt").string();
  const std::string script = write_file(dir, "stand_in.sh", R"(#!/bin/sh
out=""; a=0.5; b=0.5; rf=0.02; sf=0.48; seed=1
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$2"; shift ;;
    --set) case "$2" in
             device.layout.a=*) a="${2#*=}" ;;
             device.layout.b=*) b="${2#*=}" ;;
             *rolling_friction=*) rf="${2#*=}" ;;
             *static_friction=*) sf="${2#*=}" ;;
             simulation.seed=*) seed="${2#*=}" ;;
           esac; shift ;;
  esac
  shift
done
echo run >> )" + counter + R"(
mkdir -p "$out"
awk -v a="$a" -v b="$b" -v rf="$rf" -v sf="$sf" -v s="$seed" 'BEGIN {
  if (a < 0.05) { print "error: blow-up guard"; exit 3 }
  n = (s % 2 ? 0.01 : -0.01)
  picks = (1 + 3 * a * (1 - 4 * rf)) * (1.2 - 0.4 * sf) / (1.2 - 0.4 * 0.48) + n
  mc = 6.4 * (1 - a) * (1 + 10 * rf)
  m1 = 12.5 * (1 - a)
  printf "{\"passages\": 70, \"mean_picked_per_large_spoon\": %.6f, \"missing_per_32_after_collecting\": %.6f, ", picks, mc
  printf "\"missing_per_32_after_bridging\": %.6f, \"D\": %.6f, \"M1\": %.6f, \"strays\": 0, ", mc, 99 - m1, m1
  printf "\"impacts\": {\"max_energy_J\": %.3f}}\n", (b > 0.9 ? 6.0 : 1.0)
}' > "$out/summary.json"
status=$?
if [ $status -ne 0 ]; then rm -f "$out/summary.json"; fi
exit $status
)");
  ::chmod(script.c_str(), 0755);
  return script;
}

int calls(const fs::path& dir) {
  std::ifstream in(dir / "calls.txt");
  int n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

DeviceCalibrationSpec stand_in_spec(const fs::path& dir, const std::string& stage) {
  DeviceCalibrationSpec spec;
  spec.campaign = parse_device_campaign(kCampaign, (dir / "campaign.yaml").string());
  spec.out_dir = (dir / "out").string();
  spec.stage = stage;
  spec.jobs = 2;
  return spec;
}

TEST(DeviceCalibration, ScreeningRanksTheDimensionThatActsAndAResumedStageRunsNothingAgain) {
  const fs::path dir = temp_dir();
  write_file(dir, "scene.yaml", "# the stand-in reads no scene; its bytes are hashed into each job.json\n");
  SweepRunOptions options;
  options.executable = write_stand_in(dir);
  std::ostringstream log;
  const DeviceCalibrationOutcome first = calibrate_device(stand_in_spec(dir, "screen"), options, log);
  // 3 trajectories of 3 points, 3 fitted levels, 2 seeds.
  EXPECT_EQ(first.runs, 54u);
  EXPECT_EQ(first.reused, 0u);
  EXPECT_EQ(calls(dir), 54);
  const nlohmann::json s = nlohmann::json::parse(file_text(dir / "out" / "screening.json"));
  EXPECT_TRUE(s["parameters"][0]["kept"].get<bool>());
  EXPECT_FALSE(s["parameters"][1]["kept"].get<bool>());
  EXPECT_GT(s["parameters"][0]["score"].get<double>(), 1.0);
  EXPECT_LT(s["parameters"][1]["score"].get<double>(), 0.3 * s["parameters"][0]["score"].get<double>());
  // Both break designs (a below 0.05 pinches, b past 0.9 makes 6 J impacts), which the targets cannot show:
  // of the 3 trajectories, a's step crosses 0.05 in two (1 / delta = 1.5 each) and b's crosses 0.9 in one.
  EXPECT_DOUBLE_EQ(s["parameters"][0]["feasibility"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(s["parameters"][1]["feasibility"].get<double>(), 0.5);
  EXPECT_EQ(s["infeasible"].size(), 6u);

  const DeviceCalibrationOutcome again = calibrate_device(stand_in_spec(dir, "screen"), options, log);
  EXPECT_EQ(again.reused, 54u);
  EXPECT_EQ(calls(dir), 54);  // nothing run twice

  // A run killed before it wrote its outcome is run again; the others are kept.
  const fs::path one = dir / "out" / "screen" / "screen_t0_p1" / "rf_low" / "seed2";
  ASSERT_TRUE(fs::exists(one / "outcome.json"));
  fs::remove(one / "outcome.json");
  const DeviceCalibrationOutcome resumed = calibrate_device(stand_in_spec(dir, "screen"), options, log);
  EXPECT_EQ(resumed.reused, 53u);
  EXPECT_EQ(calls(dir), 55);

  // The campaign file changed under the campaign: its runs are not mixed with the new design's.
  DeviceCalibrationSpec changed = stand_in_spec(dir, "screen");
  changed.campaign.parameters[0].high = 0.9;
  try {
    calibrate_device(changed, options, log);
    ADD_FAILURE() << "a changed campaign was run into the old folder";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("job.json"));
    EXPECT_THAT(e.what(), HasSubstr("other overrides"));
  }
  // So did the scene: its runs are not mixed with the new scene's either.
  write_file(dir, "scene.yaml", "# edited\n");
  try {
    calibrate_device(stand_in_spec(dir, "screen"), options, log);
    ADD_FAILURE() << "a changed scene was run into the old folder";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("another version of"));
    EXPECT_THAT(e.what(), HasSubstr("scene.yaml"));
  }
}

TEST(DeviceCalibration, TheExplorationNeedsTheWholeScreeningFirst) {
  const fs::path dir = temp_dir();
  SweepRunOptions options;
  options.executable = write_stand_in(dir);
  std::ostringstream log;
  try {
    calibrate_device(stand_in_spec(dir, "explore"), options, log);
    ADD_FAILURE() << "explored without a screening";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("run --stage screen first"));
  }
  EXPECT_EQ(calls(dir), 0);
  EXPECT_THROW(check_stage("fitting"), std::invalid_argument);
}

TEST(DeviceCalibration, AWholeCampaignFindsTheStandInsTruthAndPredictsTheHeldOutLevel) {
  const fs::path dir = temp_dir();
  SweepRunOptions options;
  options.executable = write_stand_in(dir);
  std::ostringstream log;
  const DeviceCalibrationOutcome out = calibrate_device(stand_in_spec(dir, "all"), options, log);
  EXPECT_FALSE(out.stopped);
  EXPECT_EQ(out.failed, 0u);
  const nlohmann::json c = nlohmann::json::parse(file_text(dir / "out" / "calibration.json"));
  ASSERT_TRUE(c["consistent"].get<bool>()) << log.str();
  const double a = c["chosen"][0]["value"].get<double>();
  EXPECT_NEAR(a, 0.6, 0.05);
  EXPECT_LE(c["chosen"][0]["consistent_low"].get<double>(), 0.6);
  EXPECT_GE(c["chosen"][0]["consistent_high"].get<double>(), 0.6);
  // The picks' series noise (sd floor 0.1 seed / sqrt(32)) pins a within a few hundredths.
  EXPECT_LT(c["chosen"][0]["consistent_high"].get<double>() - c["chosen"][0]["consistent_low"].get<double>(), 0.2);
  // Feasibility is emulated from the designs run: the stand-in is infeasible for a < 0.05 or b > 0.9, so
  // 0.95 x 0.9 = 0.855 of the cube is feasible; 19 designs place the boundary to within 0.1 of that.
  EXPECT_TRUE(c["feasibility_emulated"].get<bool>());
  EXPECT_NEAR(c["feasible_draws"].get<double>() / c["draws"].get<double>(), 0.855, 0.1);
  EXPECT_GE(c["chosen_feasibility"].get<double>(), 0.5);
  // Every emulator says b does nothing and a does everything.
  for (const auto& em : c["emulators"]) {
    SCOPED_TRACE(em["output"].get<std::string>());
    EXPECT_GT(em["sensitivity"][0].get<double>(), 0.9);
    EXPECT_LT(em["sensitivity"][1].get<double>(), 0.05);
  }
  // Screening points with b past 0.9 made 6 J impacts: ruled out and listed.
  bool impact_listed = false;
  for (const auto& why : c["infeasible"])
    impact_listed = impact_listed || why.get<std::string>().find("6 J") != std::string::npos;
  EXPECT_TRUE(impact_listed) << c["infeasible"].dump();
  // The exploration began at the scene's own values: its base design ran at every fitted level.
  EXPECT_TRUE(fs::exists(dir / "out" / "explore" / "explore_base" / "rf_high" / "seed2" / "summary.json"));
  EXPECT_THAT(file_text(dir / "out" / "explore" / "explore_base" / "rf_high" / "seed2" / "job.json"),
              HasSubstr("device.layout.a=0.5"));
  // The held-out level was run at the chosen geometry: its picks are the stand-in's at a (about 3.06 at
  // SF 0.1 for a = 0.6, from the formula above).
  const nlohmann::json p = nlohmann::json::parse(file_text(dir / "out" / "prediction.json"));
  bool held_out_seen = false;
  for (const auto& row : p["rows"])
    if (row["level"] == "sf_low") {
      held_out_seen = true;
      const double expected = (1 + 3 * a * (1 - 4 * 0.02)) * (1.2 - 0.04) / (1.2 - 0.4 * 0.48);
      // Seeds 1-3 add +0.01, -0.01, +0.01: their mean is expected + 0.0033.
      EXPECT_NEAR(row["runs_mean"].get<double>(), expected + 0.01 / 3, 1e-3);
      EXPECT_TRUE(row["emulated"].is_null());  // not fitted: nothing emulates it
      EXPECT_EQ(row["runs"].get<int>(), 3);    // design.predict_replicates
      // The stand-in's picks there (3.06) are not the campaign's 3.0, and 3 runs tell them apart.
      EXPECT_FALSE(row["inside"].get<bool>());
    } else if (row["level"] == "rf_low" && row["target"] == "picks") {
      EXPECT_TRUE(row["inside"].get<bool>());  // the truth the fit found
    }
  EXPECT_TRUE(held_out_seen);
  EXPECT_THAT(file_text(dir / "out" / "calibration.md"), HasSubstr("## Sensitivities"));
}

TEST(DeviceCalibration, AGuardStopRulesTheDesignOutAndIsKeptOnResumption) {
  const fs::path dir = temp_dir();
  const DeviceCampaign c = parse_device_campaign(kCampaign, (dir / "campaign.yaml").string());
  const std::vector<CampaignPoint> points = {make_point(c, "explore", "low_a", {0.01, 0.5}),
                                             make_point(c, "explore", "fine", {0.5, 0.5})};
  std::vector<CampaignJob> jobs = plan_campaign(c, points, {1}, (dir / "out").string());
  ASSERT_EQ(jobs.size(), 4u);
  write_job_records(jobs);
  SweepRunOptions options;
  options.executable = write_stand_in(dir);
  std::vector<SweepJob> plan;
  for (const CampaignJob& j : jobs) plan.push_back(j.job);
  const std::vector<JobResult> results = execute_jobs(c.scene, plan, 2, options);
  for (std::size_t i = 0; i < jobs.size(); ++i) write_outcome(jobs[i].job, results[i]);
  const std::vector<PointResponse> r = gather_campaign(c, points, jobs, results);
  EXPECT_FALSE(r[0].feasible);
  EXPECT_THAT(r[0].infeasible, HasSubstr("blow-up guard"));
  EXPECT_EQ(r[0].levels[1].stopped, 2);
  EXPECT_TRUE(r[1].feasible);
  EXPECT_EQ(r[1].levels[1].runs, 2);
  EXPECT_NEAR(r[1].levels[1].mean.at("picks"), 1 + 1.5 * 0.96, 1e-6);  // the seeds' +-0.01 cancel
  // Replicates 2.45 and 2.43: sample variance 2e-4, so the mean's variance is 1e-4.
  EXPECT_NEAR(r[1].levels[1].mean_var.at("picks"), 1e-4, 1e-9);
  // Both are kept when the campaign is planned again: the guard's stop is the design's, not the machine's.
  for (const CampaignJob& j : plan_campaign(c, points, {1}, (dir / "out").string())) EXPECT_TRUE(j.reused);
}

}  // namespace
}  // namespace spudsim

namespace spudsim {
namespace {

TEST(DeviceCalibration, AShortRunWithoutDSaysNothingOfItAndASummaryOfNoMeteringRunIsRefused) {
  const fs::path dir = temp_dir();
  const DeviceCampaign c = parse_device_campaign(kCampaign, (dir / "campaign.yaml").string());
  const std::vector<CampaignPoint> points = {make_point(c, "screen", "p", {0.5, 0.5})};
  const std::vector<CampaignJob> jobs = plan_campaign(c, points, {0}, (dir / "out").string());
  ASSERT_EQ(jobs.size(), 2u);
  // As `spudsim run` writes it before a whole chain lap has passed: no D, no M1.
  const std::string before_a_lap = R"({"passages": 11, "complete_passages": 0, "mean_picked_per_large_spoon": 3.9,
    "missing_per_32_after_collecting": 0, "missing_per_32_after_bridging": 0, "strays": 0,
    "impacts": {"max_energy_J": 1.2}})";
  for (const CampaignJob& j : jobs) {
    fs::create_directories(j.job.out_dir);
    write_file(j.job.out_dir, "summary.json", before_a_lap);
  }
  JobResult ok;
  ok.status = JobStatus::kOk;
  ok.exit_code = 0;
  const std::vector<PointResponse> r = gather_campaign(c, points, jobs, {ok, ok});
  EXPECT_EQ(r[0].levels[0].runs, 2);
  EXPECT_EQ(r[0].levels[0].mean.count("D"), 0u);
  EXPECT_TRUE(r[0].feasible);

  write_file(jobs[1].job.out_dir, "summary.json", R"({"scene": "drum.yaml", "steps": 10})");
  try {
    gather_campaign(c, points, jobs, {ok, ok});
    ADD_FAILURE() << "a summary without passages was read as a metering run";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("seed2/summary.json"));
    EXPECT_THAT(e.what(), HasSubstr("not the summary of a metering run"));
  }
}

TEST(DeviceCalibration, AnIntegerParameterIsRoundedBeforeTheEmulatorsAreAsked) {
  DeviceCampaign c = parse_device_campaign(kCampaign, "campaign.yaml");
  c.parameters[1] = {"device.chain.sprockets[1].teeth", 24, 36, 30, "teeth", true};
  const MatchedDesign m = evaluate_design(c, {}, nullptr, {0.5, 0.54});  // 24 + 0.54 x 12 = 30.48
  EXPECT_DOUBLE_EQ(m.values[1], 30.0);
  EXPECT_DOUBLE_EQ(m.unit[1], 0.5);
  EXPECT_DOUBLE_EQ(m.values[0], 0.5);                                            // the real one as drawn
  EXPECT_DOUBLE_EQ(make_point(c, "explore", "p", {0.5, 0.54}).values[1], 30.0);  // and as run
}

// The shipped campaign loads, its scene takes every level's overrides at the base values, and a key the
// scene does not know is refused before anything runs, naming the key.
TEST(DeviceCalibration, TheShippedCampaignValidatesAndAWrongKeyIsRefusedBeforeAnyRun) {
  DeviceCampaign c = read_device_campaign(SPUDSIM_SOURCE_DIR "/scenes/paper/calibration/device_campaign.yaml");
  EXPECT_EQ(c.parameters.size(), 10u);
  EXPECT_EQ(c.levels.size(), 7u);
  EXPECT_NO_THROW(validate_campaign(c));
  c.parameters[0].key = "device.spoons.dimensions.large_spoon_deep";
  try {
    validate_campaign(c);
    ADD_FAILURE() << "a wrong key was not refused";
  } catch (const SceneError& e) {
    EXPECT_THAT(e.what(), HasSubstr("large_spoon_deep"));
  }
}

}  // namespace
}  // namespace spudsim
