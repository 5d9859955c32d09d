// The gap diagnosis end to end on the reduced device (issue #6, "one end-to-end test on the reduced device
// with a large withheld effect"): spudsim makes a bench with chain vibration withheld (synthetic_bench.h,
// seeds the diagnosis never uses), the bench goes through its measurements file, and `run_diagnosis` (real
// child runs of the executable) has to find the gap, locate it, name the effect or keep it among an
// "ambiguous" pair, and bracket its magnitude.
//
// The reduced device is the paper's baseline device (scenes/paper/baseline.yaml) with a bed of 150
// potatoes instead of 310 and 5 s runs (the 1 s fill, then about 9 passages that reach the outlet): about
// half the cost per second of the full bed. The withheld effect is large on purpose: chain vibration of
// 6 mm at 20 Hz (16 g) shakes the seeds off the large spoons as they leave the bed (measured: 0.05 seeds
// per spoon after collecting against 0.63 without), so a bench of 3 runs separates it from noise. Smaller
// effects need hundreds of passages (docs/diagnosis.md, "End to end on the 2026-12-17 device").
// The run is the unit, so the dispersion needs a few runs per group: 4 bench runs and 4 per setting (base,
// vibration 9 mm, soil adhesion 30000 J/m^3), 16 runs of the executable, about 3 minutes on 2 cores (with 3
// and 3, the span tests' Rao-Scott second order left the gap at p = 0.052: its spread a^2 rests on too few
// runs, docs/diagnosis.md, "Unequal overdispersion"): the
// name holds "Regression", so run_tests.sh runs
// it in the optimised build only.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "experiments/diagnosis/diagnosis_run.h"
#include "experiments/diagnosis/measurements_file.h"
#include "experiments/diagnosis/synthetic_bench.h"
#include "test_support.h"

namespace spudsim {
namespace {

using ::testing::Contains;
using ::testing::HasSubstr;

const std::string kScene = std::string(SPUDSIM_SOURCE_DIR) + "/scenes/paper/baseline.yaml";
const std::vector<std::string> kReduced = {"fill[0].count=150", "simulation.duration=5"};
constexpr double kWithheld = 0.006;  // m, chain vibration amplitude at 20 Hz

TEST(DiagnosisEndToEndRegression, AWithheldChainVibrationIsFoundLocatedAndBracketed) {
  const auto dir = temp_dir();
  SweepRunOptions options;
  options.executable = SPUDSIM_EXECUTABLE;

  SyntheticBenchSpec bench;
  bench.scene = kScene;
  ConditionData paper;
  paper.name = "paper";
  paper.chain_speed = 0.6;
  bench.conditions = {paper};
  bench.effect = "chain_vibration";
  bench.magnitude = kWithheld;
  bench.runs = 4;
  bench.seed = 17;
  bench.stage_counts = true;
  bench.extra_overrides = kReduced;
  bench.jobs = 2;
  bench.out_dir = (dir / "bench").string();
  // Through the file, as a user would hand it over: it records neither the effect nor the seeds.
  const std::string text = measurements_yaml(generate_synthetic_bench(bench, options), true, "withheld");
  EXPECT_THAT(text, ::testing::Not(HasSubstr("vibration")));
  const Measurements measured = parse_measurements(text, (dir / "bench.yaml").string());

  DiagnosisSpec spec;
  spec.scene = kScene;
  spec.effects = {"chain_vibration", "soil_adhesion"};
  spec.magnitudes["chain_vibration"] = {0.009};
  spec.magnitudes["soil_adhesion"] = {30000.0};
  spec.replicates = 4;
  spec.extra_overrides = kReduced;
  spec.jobs = 2;
  spec.out_dir = (dir / "diagnosis").string();
  const Diagnosis d = run_diagnosis(spec, measured, options);
  ASSERT_EQ(d.failed, 0u);
  ASSERT_EQ(d.conditions.size(), 1u);
  const ConditionDiagnosis& c = d.conditions[0];
  ASSERT_TRUE(c.analysed) << c.error;
  const EffectRanking& r = c.ranking;
  std::printf("[ measured ] %s\n[ measured ] where: %s\n[ measured ] verdict: %s\n", r.global.summary.c_str(),
              c.localisation.summary.c_str(), r.verdict.c_str());

  // There is a gap, over the stages the bench observed.
  EXPECT_TRUE(r.global.significant) << r.global.summary;
  // It lies where the vibration acts on this device: the spoons leaving the bed.
  EXPECT_THAT(c.localisation.located, Contains("I collecting")) << c.localisation.summary;
  // Chain vibration is named, or is one of an ambiguous pair.
  const bool named = r.kind == VerdictKind::named && r.named == "chain_vibration";
  const bool among =
      r.kind == VerdictKind::ambiguous && (r.named == "chain_vibration" || r.alternative == "chain_vibration");
  EXPECT_TRUE(named || among) << r.verdict;
  // Its magnitude interval holds the withheld amplitude.
  const auto it = std::find_if(r.ranking.begin(), r.ranking.end(),
                               [](const RankedEffect& e) { return e.effect == "chain_vibration"; });
  ASSERT_NE(it, r.ranking.end());
  const MagnitudeEstimate& m = it->estimate;
  std::printf("[ measured ] chain_vibration %.4g [%.4g, %.4g%s] m, withheld %.4g m\n", m.magnitude, m.lower, m.upper,
              m.upper_bounded ? "" : "+", kWithheld);
  EXPECT_LE(m.lower, kWithheld);
  EXPECT_TRUE(!m.upper_bounded || m.upper >= kWithheld) << m.upper;

  // The bench file carried each run's zone speed and drop spacings from the device's own sensors, and the
  // report compares them (not part of the verdict): the zone speed has 3 runs a side, so it is tested.
  ASSERT_FALSE(c.secondary_base.empty());
  for (const MeasureComparison& q : c.secondary_base)
    std::printf("[ measured ] %s: bench %.4g (%d runs), base %.4g (sd %.3g, %d runs), %s, Holm p %.3g\n",
                q.quantity.c_str(), q.bench_mean, q.bench_runs, q.simulated_mean, q.simulated_sd, q.simulated_runs,
                q.method.c_str(), q.p_holm);
  EXPECT_EQ(c.secondary_base[0].quantity, "zone speed (m/s)");
  EXPECT_EQ(c.secondary_base[0].bench_runs, 4);
  EXPECT_TRUE(c.secondary_base[0].tested) << c.secondary_base[0].method;
  EXPECT_GT(c.secondary_base[0].simulated_mean, 0.0);
  const std::vector<std::string> files = write_diagnosis_report(spec, measured, d);
  std::ifstream md(files[0]);
  std::stringstream report;
  report << md.rdbuf();
  EXPECT_THAT(report.str(), HasSubstr("| zone speed (m/s) |"));
}

}  // namespace
}  // namespace spudsim
