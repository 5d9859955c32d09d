// `spudsim diagnose` without the simulator (experiments/diagnosis/diagnosis_run.h): the plan's runs,
// folders, overrides and errors; a simulated run's stage table read from a results file; and the whole
// analysis and report on results files written from the stand-in model, where a withheld soil adhesion
// must be named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "experiments/diagnosis/diagnosis_run.h"
#include "experiments/diagnosis/effect_library.h"
#include "experiments/diagnosis/simulated_run.h"
#include "experiments/diagnosis/stand_in_model.h"
#include "experiments/diagnosis/synthetic_bench.h"
#include "io/hdf5_handle.h"
#include "io/scene.h"
#include "render/frames/png_reader.h"
#include "render/plots/diagnosis_plot.h"
#include "run/simulation.h"
#include "test_support.h"

namespace spudsim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// The device of tests/run/device_run_test.cpp (committed meshes, a 10-sphere potato written as spheres).
std::string device_scene(bool potato_pair_first = true) {
  const std::string models = std::string(SPUDSIM_SOURCE_DIR) + "/models/device/";
  return std::string("materials: {builtin: paper_table4}\n") +
         (potato_pair_first ? "interactions:\n  - {pair: [potato, potato], restitution: 0.79, static_friction: 0.483, "
                              "rolling_friction: 0.022}\n"
                            : "interactions:\n  - {pair: [potato, steel], restitution: 0.71, static_friction: 0.445, "
                              "rolling_friction: 0.269}\n") +
         "templates:\n"
         "  potato: {material: potato, unit: mm, spheres: [[-12, 0, 0, 28], [12, 0, 0, 28]]}\n"
         "parts:\n"
         "  - {name: seed_box, material: steel, mesh: {file: " +
         models +
         "seed_box.obj, unit: mm}}\n"
         "device:\n"
         "  spoons: {material: plastic, mesh: {file: " +
         models +
         "spoon_assembly.obj, unit: mm}}\n"
         "fill:\n"
         "  - {template: potato, count: 20, region: {lo: [-0.3, -0.1, 0.3], hi: [0.0, 0.1, 0.5]}}\n"
         "simulation: {dt: 1.11e-4, duration: 2.0, output_interval: 0.1}\n";
}

const char* kMeasured =
    "conditions:\n"
    "  - name: slow run\n"
    "    chain_speed: 0.4\n"
    "    forward_speed: 0.868\n"
    "    fill_level: 25\n"
    "    runs:\n"
    "      - counts: {missing: 1, single: 30, multiple: 1}\n"
    "      - counts: {missing: 2, single: 30, multiple: 0}\n";

TEST(DiagnosisRun, ThePlanSimulatesEveryEffectAtEveryMagnitudeWithItsOwnSeeds) {
  const auto dir = temp_dir();
  DiagnosisSpec spec;
  spec.scene = write_file(dir, "device.yaml", device_scene());
  spec.out_dir = (dir / "diag").string();
  spec.effects = {"soil_adhesion", "chain_vibration"};
  spec.magnitudes["chain_vibration"] = {0.003};
  spec.replicates = 3;
  spec.first_seed = 7;
  spec.extra_overrides = {"simulation.duration=1.5"};
  const Measurements measured = parse_measurements(kMeasured, "bench.yaml");
  const std::vector<DiagnosisJob> plan = plan_diagnosis(spec, measured);
  // base + soil at its 2 defaults + vibration at 1: 4 settings x 3 seeds.
  ASSERT_EQ(plan.size(), 12u);
  EXPECT_EQ(plan[0].effect, "");
  EXPECT_EQ(plan[0].job.out_dir, (dir / "diag" / "slow_run" / "base" / "seed7").string());
  EXPECT_EQ(plan[3].effect, "soil_adhesion");
  EXPECT_EQ(plan[3].magnitude, 5000.0);
  EXPECT_EQ(plan[3].job.out_dir, (dir / "diag" / "slow_run" / "soil_adhesion=5000" / "seed10").string());
  EXPECT_EQ(plan[11].effect, "chain_vibration");
  for (std::size_t i = 0; i < plan.size(); ++i) EXPECT_EQ(plan[i].job.seed, 7u + i);  // every run its own
  // The condition, the extra overrides, the effect and the seed, in that order.
  EXPECT_THAT(plan[3].job.overrides,
              ::testing::ElementsAre("device.chain.speed=0.4", "device.forward_speed_ratio=2.17", "fill[0].count=25",
                                     "simulation.duration=1.5", "interactions[0].cohesion_energy_density=5000",
                                     "simulation.seed=10"));
  EXPECT_THAT(plan[11].job.overrides, ::testing::Contains("device.chain.vibration.amplitude=0.003"));
}

// plan_diagnosis's error message, "no error" when it plans.
std::string plan_error(const DiagnosisSpec& spec, const Measurements& measured) {
  try {
    plan_diagnosis(spec, measured);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

TEST(DiagnosisRun, BadInputIsNamedBeforeAnythingRuns) {
  const auto dir = temp_dir();
  DiagnosisSpec spec;
  spec.scene = write_file(dir, "device.yaml", device_scene());
  spec.out_dir = (dir / "diag").string();
  const Measurements measured = parse_measurements(kMeasured, "bench.yaml");
  auto error_of = [&](const DiagnosisSpec& s) { return plan_error(s, measured); };
  DiagnosisSpec s = spec;
  s.effects = {"gremlins"};
  EXPECT_THAT(error_of(s),
              HasSubstr("unknown effect 'gremlins'; the library has size_variation, friction_variability"));
  s = spec;
  s.replicates = 1;
  EXPECT_THAT(error_of(s), HasSubstr("replicates must be >= 2"));
  s = spec;
  s.effects = {"size_variation"};  // a template written as spheres cannot vary in size
  EXPECT_THAT(error_of(s), HasSubstr("size_variation needs a template filled from a mesh or shape"));
  s = spec;
  s.effects = {"soil_adhesion"};
  s.scene = write_file(dir, "steel_first.yaml", device_scene(false));
  EXPECT_THAT(error_of(s), HasSubstr("interactions[0] is not the potato-potato pair"));
  s = spec;
  s.effects = {"chain_vibration"};
  s.magnitudes["chain_vibration"] = {0.004, 0.002};
  EXPECT_THAT(error_of(s), HasSubstr("chain_vibration: magnitudes must be > 0 and increasing"));
  s = spec;
  s.magnitudes["soil_adhesion"] = {1.0};
  s.effects = {"chain_vibration"};
  EXPECT_THAT(error_of(s), HasSubstr("magnitudes given for 'soil_adhesion', which is not among the effects"));
  s = spec;
  s.extra_overrides = {"simulation.dtt=1"};
  EXPECT_THAT(error_of(s), HasSubstr("unknown key 'dtt'"));
}

TEST(DiagnosisRun, ARestartIsCheckedForEverySettingAndGoesToEveryRun) {
  const auto dir = temp_dir();
  DiagnosisSpec spec;
  spec.scene = write_file(dir, "device.yaml", device_scene());
  spec.out_dir = (dir / "diag").string();
  spec.replicates = 2;
  spec.restart = (dir / "start.bin").string();
  const Measurements measured = parse_measurements(kMeasured, "bench.yaml");
  // The scene at t = 0, at the measured condition's chain speed and fill (they are part of the state).
  const Scene scene = load_scene(spec.scene, condition_overrides(measured.conditions[0]));
  Simulation::from_scene(scene).write_checkpoint(spec.restart);
  auto error_of = [&](const DiagnosisSpec& s) { return plan_error(s, measured); };
  DiagnosisSpec s = spec;
  s.effects = {"soil_adhesion", "friction_variability"};
  EXPECT_THAT(error_of(s), HasSubstr("add --set simulation.restart_jitter=0.01"));
  s.extra_overrides = {"simulation.restart_jitter=0.01"};
  const std::vector<DiagnosisJob> plan = plan_diagnosis(s, measured);
  ASSERT_FALSE(plan.empty());
  for (const DiagnosisJob& j : plan) EXPECT_EQ(j.job.restart, spec.restart) << j.job.value;
  s.effects = {"chain_vibration"};  // moves the parts: the checkpoint's state no longer holds
  EXPECT_THAT(error_of(s), HasSubstr("the checkpoint is of another state"));
  EXPECT_THAT(error_of(s), HasSubstr("chain_vibration cannot continue from a checkpoint: leave it out with --effects"));
}

// A results file holding only what read_simulated_run reads: /device/passages/held and complete.
void write_stage_table(const std::string& path, const RunCounts& run, int incomplete_extra = 0) {
  fs::create_directories(fs::path(path).parent_path());
  const H5Id file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, "create " + path);
  const H5Id device = create_group(file.get(), "device");
  const H5Id passages = create_group(device.get(), "passages");
  std::vector<std::int32_t> held, complete;
  for (const PassageCounts& p : run.passages) {
    held.insert(held.end(), p.held.begin(), p.held.end());
    complete.push_back(1);
  }
  for (int i = 0; i < incomplete_extra; ++i) {
    held.insert(held.end(), {2, 1, -1, -1});
    complete.push_back(0);
  }
  write_int32s(passages.get(), "held", held.data(), {complete.size(), 4}, "-");
  write_int32s(passages.get(), "complete", complete.data(), {complete.size()}, "-");
}

// Each planned run's results file written from the stand-in model instead of the simulator: soil
// adhesion's magnitudes 5000 and 10000 J/m^3 as the stand-in's 0.2 and 0.4, chain vibration's 2 and 4 mm
// as 0.02 and 0.04; 250 spoons, seed seed_base + 100 x condition + the run's seed. Every run "ok".
std::vector<JobResult> stand_in_results(const std::vector<DiagnosisJob>& plan, std::uint64_t seed_base) {
  std::vector<JobResult> results(plan.size());
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const DiagnosisJob& j = plan[i];
    std::vector<EffectSetting> effect;
    if (j.effect == "soil_adhesion") effect = {{StandInEffect::soil_adhesion, j.magnitude / 5000.0 * 0.2}};
    if (j.effect == "chain_vibration") effect = {{StandInEffect::chain_vibration, j.magnitude / 0.002 * 0.02}};
    write_stage_table(j.job.out_dir + "/results.h5",
                      simulate_stand_in_run(StandInParams{}, effect, 250, seed_base + 100 * j.condition + j.job.seed));
    results[i].status = JobStatus::kOk;
  }
  return results;
}

TEST(DiagnosisRun, ASimulatedRunIsItsCompletePassagesWithGainsCapped) {
  const auto dir = temp_dir();
  RunCounts run;
  run.passages.push_back({{{1, 1, 1, 1}}});
  run.passages.push_back({{{2, 3, 1, 1}}});  // a seed gained at bridging: capped to 2
  run.passages.push_back({{{0, 0, 0, 0}}});
  const std::string path = (dir / "r" / "results.h5").string();
  write_stage_table(path, run, 2);
  const SimulatedRun read = read_simulated_run(path);
  ASSERT_EQ(read.run.passages.size(), 3u);
  EXPECT_EQ(read.capped, 1);
  EXPECT_EQ(read.run.passages[1].held[1], 2);
  EXPECT_EQ(read.run.passages[1].held[3], 1);
  try {
    read_simulated_run((dir / "none.h5").string());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("none.h5: no such file"));
  }
  const std::string plain = (dir / "plain.h5").string();
  { const H5Id f(H5Fcreate(plain.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, "create"); }
  try {
    read_simulated_run(plain);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("no /device group: not the results of a metering run"));
  }
}

TEST(DiagnosisRun, AWithheldSoilAdhesionIsNamedAndTheReportWritten) {
  // The plan of a real diagnosis, its runs' results written from the stand-in model (soil adhesion's
  // magnitudes 5000 and 10000 J/m^3 read as the stand-in's 0.2 and 0.4) and a bench with the stand-in's
  // 0.3 (outlet counts only, seeds the ensemble never used): the verdict names soil adhesion (or is
  // ambiguous with it; the stand-in test measured 58 of 60 named for this design), the interval holds the
  // truth, and the gap in multiples shrinks. (With seeds shared between levels the interval covered the
  // truth in 8 of 12 bench seeds; with a seed per setting, as plan_diagnosis makes them, in 20 of 20.)
  const auto dir = temp_dir();
  DiagnosisSpec spec;
  spec.scene = write_file(dir, "device.yaml", device_scene());
  spec.out_dir = (dir / "diag").string();
  spec.effects = {"soil_adhesion", "chain_vibration"};
  spec.replicates = 4;
  Measurements measured = parse_measurements(kMeasured, "bench.yaml");
  measured.conditions[0].runs =
      outlet_only(simulate_stand_in_runs(StandInParams{}, {{StandInEffect::soil_adhesion, 0.3}}, 4, 250, 424242));
  measured.conditions[0].runs[0].zone_velocity = ZoneVelocity{0.12, 0.03};  // the stand-in's runs have none
  const std::vector<DiagnosisJob> plan = plan_diagnosis(spec, measured);
  std::vector<JobResult> results = stand_in_results(plan, 1000);
  results.back().status = JobStatus::kFailed;  // one run failed: left out and reported
  const Diagnosis d = analyse_diagnosis(spec, measured, plan, results);
  ASSERT_EQ(d.conditions.size(), 1u);
  const ConditionDiagnosis& c = d.conditions[0];
  ASSERT_TRUE(c.analysed) << c.error;
  EXPECT_EQ(c.failed_runs, 1);
  EXPECT_TRUE(c.ranking.global.significant);
  const bool among = (c.ranking.kind == VerdictKind::named && c.ranking.named == "soil_adhesion") ||
                     (c.ranking.kind == VerdictKind::ambiguous &&
                      (c.ranking.named == "soil_adhesion" || c.ranking.alternative == "soil_adhesion"));
  EXPECT_TRUE(among) << c.ranking.verdict;
  const RankedEffect* soil = nullptr;
  for (const RankedEffect& e : c.ranking.ranking)
    if (e.effect == "soil_adhesion") soil = &e;
  ASSERT_NE(soil, nullptr);
  EXPECT_LE(soil->estimate.lower, 7500.0);  // 0.3 of the stand-in is 7500 J/m^3 on this scale
  EXPECT_GE(soil->estimate.upper, 7500.0) << soil->estimate.magnitude << " [" << soil->estimate.lower << ", "
                                          << soil->estimate.upper << "] " << c.ranking.verdict;
  ASSERT_EQ(c.gaps.size(), 2u);
  EXPECT_LT(std::abs(c.gaps[1].multiple_gap), std::abs(c.gaps[0].multiple_gap));
  const std::vector<std::string> files = write_diagnosis_report(spec, measured, d);
  std::ifstream md(files[0]);
  std::stringstream text;
  text << md.rdbuf();
  EXPECT_THAT(text.str(), HasSubstr("**Verdict: " + c.ranking.verdict + "**"));
  EXPECT_THAT(text.str(), HasSubstr("failed: slow run chain_vibration=0.004 seed 20"));
  // Outlet counts, 4 runs a side (one level lost a run): both caveats, in the report and the JSON.
  ASSERT_EQ(c.ranking.caveats.size(), 2u) << c.ranking.verdict;
  for (const std::string& caveat : c.ranking.caveats) EXPECT_THAT(text.str(), HasSubstr("- Caveat: " + caveat + ".\n"));
  EXPECT_THAT(c.ranking.caveats[1], HasSubstr("with 3 runs in the smallest group"));
  EXPECT_THAT(
      text.str(),
      HasSubstr("| zone speed (m/s) | 0.12 (1) | 0 (0, 0) | not tested: fewer than 2 simulated runs have it | - |"));
  EXPECT_THAT(text.str(), HasSubstr("- What " + c.ranking.ranking[std::size_t(c.ranking.best)].effect +
                                    " leaves (Holm over the spans):"));
  std::ifstream js(files[1]);
  const nlohmann::json j = nlohmann::json::parse(js);
  EXPECT_EQ(j["conditions"][0]["verdict"], c.ranking.verdict);
  EXPECT_EQ(j["conditions"][0]["caveats"].size(), 2u);
  EXPECT_EQ(j["conditions"][0]["caveats"][0], c.ranking.caveats[0]);
  EXPECT_EQ(j["conditions"][0]["secondary_measures"][0]["quantity"], "zone speed (m/s)");
  EXPECT_EQ(j["conditions"][0]["residual"]["significant"], c.ranking.residual_significant);
  EXPECT_EQ(j["failed"], 1);
  EXPECT_EQ(j["conditions"][0]["ranking"][0]["profile"].size(), 41u);  // the fit's grid
  // The figure: one PNG for the one condition, of the script's size; a missing JSON is named.
  const std::vector<std::string> pngs = plot_diagnosis_profiles(files[1], spec.out_dir);
  ASSERT_EQ(pngs.size(), 1u);
  const Image image = read_png(pngs[0]);
  EXPECT_EQ(image.width, 900);
  EXPECT_EQ(image.height, 560);
  try {
    plot_diagnosis_profiles((dir / "none.json").string(), spec.out_dir);
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_THAT(e.what(), HasSubstr("none.json: no such file"));
  }
}

TEST(DiagnosisRun, AHeldOutConditionsGapShrinksWithTheEffectFittedOnTheOthers) {
  // Two conditions whose benches both carry the stand-in's soil adhesion 0.3 (7500 J/m^3 on this scale);
  // holding out the second, soil adhesion is fitted on the first alone, and on the second its simulated
  // level nearest that estimate must fit better than the base model (its own deviance falls) and shrink
  // the gap in multiples, the effect's signature. (Measured over bench seeds 1-15: every check held for
  // 14; in one the joint interval ended at 7014, short of the truth, as a 95 % interval may.)
  const auto dir = temp_dir();
  DiagnosisSpec spec;
  spec.scene = write_file(dir, "device.yaml", device_scene());
  spec.out_dir = (dir / "diag").string();
  spec.effects = {"soil_adhesion", "chain_vibration"};
  spec.replicates = 4;
  spec.hold_out = "fast";
  Measurements measured = parse_measurements(
      "conditions:\n"
      "  - {name: slow, chain_speed: 0.4, runs: [{counts: {missing: 1, single: 30, multiple: 1}}]}\n"
      "  - {name: fast, chain_speed: 0.6, runs: [{counts: {missing: 1, single: 30, multiple: 1}}]}\n",
      "bench.yaml");
  for (std::size_t c = 0; c < 2; ++c)
    measured.conditions[c].runs = outlet_only(
        simulate_stand_in_runs(StandInParams{}, {{StandInEffect::soil_adhesion, 0.3}}, 4, 250, 5000 + 17 * c));
  const std::vector<DiagnosisJob> plan = plan_diagnosis(spec, measured);
  const std::vector<JobResult> results = stand_in_results(plan, 3000);
  const Diagnosis d = analyse_diagnosis(spec, measured, plan, results);
  const HeldOutCheck& h = d.held_out;
  ASSERT_TRUE(h.done) << h.error;
  EXPECT_THAT(h.fitted_on, ::testing::ElementsAre("slow"));
  ASSERT_FALSE(h.joint.empty());
  EXPECT_EQ(h.joint.front().effect, "soil_adhesion");
  EXPECT_LE(h.joint.front().lower, 7500.0);
  EXPECT_GE(h.joint.front().upper, 7500.0);
  EXPECT_TRUE(h.shrinks);
  EXPECT_LT(h.deviance_at_joint, h.deviance_at_zero);
  EXPECT_LT(std::abs(h.after.multiple_gap), std::abs(h.before.multiple_gap));
  const std::vector<std::string> files = write_diagnosis_report(spec, measured, d);
  std::ifstream md(files[0]);
  std::stringstream text;
  text << md.rdbuf();
  EXPECT_THAT(text.str(), HasSubstr("## Held-out condition fast"));
  EXPECT_THAT(text.str(), HasSubstr("the effect explains part of the held-out gap"));

  DiagnosisSpec unknown = spec;
  unknown.hold_out = "medium";
  EXPECT_THROW(plan_diagnosis(unknown, measured), std::invalid_argument);
}

TEST(DiagnosisSyntheticBench, ItsSeedsAreHiddenFromTheDiagnosisAndItsFileReadsBack) {
  const auto dir = temp_dir();
  SyntheticBenchSpec spec;
  spec.scene = write_file(dir, "device.yaml", device_scene());
  spec.out_dir = (dir / "bench").string();
  ConditionData slow;
  slow.name = "slow";
  slow.chain_speed = 0.4;
  spec.conditions = {slow};
  spec.effect = "soil_adhesion";
  spec.magnitude = 8000.0;
  spec.runs = 2;
  spec.seed = 3;
  const std::vector<SweepJob> plan = plan_synthetic_bench(spec);
  ASSERT_EQ(plan.size(), 2u);
  EXPECT_EQ(plan[0].seed, 1000003000u);  // 10^9 + 1000 x seed + run: never a diagnosis' seed
  EXPECT_THAT(plan[1].overrides, ::testing::Contains("interactions[0].cohesion_energy_density=8000"));
  spec.effect = "gremlins";
  EXPECT_THROW(plan_synthetic_bench(spec), std::invalid_argument);
  spec.effect = "soil_adhesion";
  spec.magnitude = 0.0;
  EXPECT_THROW(plan_synthetic_bench(spec), std::invalid_argument);

  // The file: outlet counts per spoon, and the stages when asked; it parses back to the same counts.
  Measurements m;
  m.file = "x";
  m.conditions = {slow};
  m.conditions[0].runs = simulate_stand_in_runs(StandInParams{}, {}, 2, 40, 9);
  for (const bool stages : {false, true}) {
    const Measurements back = parse_measurements(measurements_yaml(m, stages, "made by a test\nsecond line"), "b.yaml");
    ASSERT_EQ(back.conditions.size(), 1u);
    EXPECT_EQ(back.conditions[0].name, "slow");
    EXPECT_EQ(back.conditions[0].chain_speed, 0.4);
    ASSERT_EQ(back.conditions[0].runs.size(), 2u);
    for (std::size_t r = 0; r < 2; ++r) {
      ASSERT_EQ(back.conditions[0].runs[r].passages.size(), 40u);
      for (std::size_t i = 0; i < 40; ++i) {
        const auto& want = m.conditions[0].runs[r].passages[i].held;
        const auto& got = back.conditions[0].runs[r].passages[i].held;
        EXPECT_EQ(got[3], want[3]);
        EXPECT_EQ(got[0], stages ? want[0] : -1);
        EXPECT_EQ(got[1], stages ? want[1] : -1);
      }
    }
  }
}

}  // namespace
}  // namespace spudsim
