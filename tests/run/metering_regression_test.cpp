// Regression tests on seed counts of the full paper device (scenes/paper/baseline.yaml), CI-sized: each run
// restarts from a committed checkpoint of the baseline and runs 2.5 s more, about 9 spoon passages:
//   tests/data/baseline_filled_1s.bin   the filled, settled box (310 potatoes at t = 1 s)
//   tests/data/baseline_8s.bin          the box after 7 s of metering, its bed stirred by the chain
// Regenerate both whenever the scene's clumps, parts, fill or dt change (the state hash check then fails
// loudly), with
//   spudsim run scenes/paper/baseline.yaml --set simulation.duration=1.0 --out /tmp/fill
//   cp /tmp/fill/checkpoint.bin tests/data/baseline_filled_1s.bin
//   spudsim run scenes/paper/baseline.yaml --set simulation.duration=8.0 --out /tmp/fill8
//   cp /tmp/fill8/checkpoint.bin tests/data/baseline_8s.bin
// and measure the bands below again. Replicates are restarts with simulation.restart_jitter = 0.01 m/s
// and their own seed. These tests take minutes under the sanitizers, so run_tests.sh runs them in the
// optimised build only (their names contain "Regression").
#include <array>
#include <cmath>
#include <cstring>
#include <numeric>

#include <gtest/gtest.h>

#include "io/scene.h"
#include "run/simulation.h"

namespace spudsim {
namespace {

const std::string kScene = std::string(SPUDSIM_SOURCE_DIR) + "/scenes/paper/baseline.yaml";
const std::string kFilled = std::string(SPUDSIM_SOURCE_DIR) + "/tests/data/baseline_filled_1s.bin";
const std::string kStirred = std::string(SPUDSIM_SOURCE_DIR) + "/tests/data/baseline_8s.bin";

struct Counts {
  std::vector<std::array<int, 4>> held;  // per passage, stages I-IV
  int picked = 0;                        // seeds in the large spoons at stage I, summed
  int passages = 0;                      // passages whose stage I was counted
  std::vector<Vec3> positions;
};

Counts run_from(const std::string& checkpoint, double start, double seconds,
                const std::vector<std::string>& overrides) {
  std::vector<std::string> all = overrides;
  all.push_back("simulation.duration=" + std::to_string(start + seconds));
  const Scene scene = load_scene(kScene, all);
  Simulation sim = Simulation::from_checkpoint(scene, checkpoint);
  const std::uint64_t end = std::uint64_t(std::llround((start + seconds) / scene.model.dt));
  while (sim.world().step_count() < end) sim.step();
  Counts c;
  for (const PassageRecord& r : sim.sensors()->passages()) {
    c.held.push_back({r.held[0], r.held[1], r.held[2], r.held[3]});
    if (r.held[0] >= 0) {
      c.picked += r.held[0];
      ++c.passages;
    }
  }
  c.positions = sim.world().particles().position;
  return c;
}

Counts run_from_filled(double seconds, const std::vector<std::string>& overrides) {
  return run_from(kFilled, 1.0, seconds, overrides);
}

std::vector<std::string> replicate(int seed, double rolling_friction) {
  return {"simulation.restart_jitter=0.01", "simulation.seed=" + std::to_string(seed),
          "interactions[0].rolling_friction=" + std::to_string(rolling_friction)};
}

TEST(MeteringRegression, SameBinarySameCountsTwice) {
  const Counts a = run_from_filled(0.6, replicate(1, 0.022));
  const Counts b = run_from_filled(0.6, replicate(1, 0.022));
  ASSERT_GT(a.passages, 0);
  EXPECT_EQ(a.held, b.held);
  ASSERT_EQ(a.positions.size(), b.positions.size());
  EXPECT_EQ(std::memcmp(a.positions.data(), b.positions.data(), a.positions.size() * sizeof(Vec3)), 0);
}

// The band: 6 replicate restarts (seeds 1-6, rolling friction 0.01 between potatoes, 2.5 s) picked
// 16, 18, 18, 14, 15 and 15 seeds in all (measured 2026-12-17 with the spoon geometry and co-moving count
// of that day, docs/device.md): mean 16.0, sd 1.67. The 99 % prediction interval for one more replicate,
// mean +- t(0.995, 5) sd sqrt(1 + 1/6) with t = 4.032, [8.7, 23.3], is the band: a correct model fails it
// with probability 0.01 if the totals are normal. It catches a device that stops picking or floods.
constexpr double kBandMean = 16.0;
constexpr double kBandSd = 1.67;

TEST(MeteringRegression, FixedSeedPicksStayInTheReplicateBand) {
  const Counts c = run_from_filled(2.5, replicate(1, 0.01));
  const double half_width = 4.032 * kBandSd * std::sqrt(1.0 + 1.0 / 6.0);
  EXPECT_GE(c.passages, 8);
  EXPECT_GE(c.picked, kBandMean - half_width);
  EXPECT_LE(c.picked, kBandMean + half_width);
}

// The RF trend of the paper (more rolling friction between potatoes, fewer seeds picked: 2.47 / 1.75 /
// 1.41 per spoon for RF 0.01 / 0.06 / 0.12), from the stirred bed (the 8 s checkpoint), where the chain
// has set the bed moving. Measured 2026-12-17, 6 replicates each of 2.5 s (10 passages) from
// baseline_8s.bin: RF 0.01 picked 12, 14, 8, 9, 6, 8 (mean 9.5, sd 2.95); RF 0.3 picked 2, 7, 6, 6, 2, 5
// (mean 4.67, sd 2.16). Only seeds that ride with the spoon count since that day, and spoons leave this
// bed with about one seed, so the difference is 4.8 with a standard error of 2.1 for the 3 replicates a
// level this test runs (pooled sd 2.6). The test asks only that the sign holds (mean difference > 0): a
// correct model fails it with probability about 0.01 (the difference 2.3 standard errors below its
// mean), and a model whose trend is reversed as strongly passes it with the same probability; a model
// without any trend passes half the time, so this guards the direction, not the size, of the trend.
TEST(MeteringRegression, MoreRollingFrictionPicksFewerSeeds) {
  double low = 0.0, high = 0.0;
  for (int seed = 1; seed <= 3; ++seed) {
    low += run_from(kStirred, 8.0, 2.5, replicate(seed, 0.01)).picked / 3.0;
    high += run_from(kStirred, 8.0, 2.5, replicate(seed, 0.3)).picked / 3.0;
  }
  EXPECT_GT(low - high, 0.0) << "mean picks: RF 0.01 " << low << ", RF 0.3 " << high;
}

// The factory must not create a potato inside a part (the spoons sweep the fill region's corner near
// sprocket I): such a clump is shot out at tens of m/s (27 m/s before fills were checked against parts).
// No potato may move faster than a fall from the top of the fill region (1.40 m, thrown down at 1.5 m/s:
// 5.46 m/s) plus the chain speed, over the fill and the settling after it.
TEST(MeteringRegression, TheFillShootsNoPotato) {
  const Scene scene = load_scene(kScene, {"simulation.duration=0.5"});
  Simulation sim = Simulation::from_scene(scene);
  const double bound = std::sqrt(1.5 * 1.5 + 2.0 * 9.81 * 1.40) + 0.6;
  double fastest = 0.0;
  while (sim.world().time() < 0.5) {
    sim.step();
    for (const Vec3& v : sim.world().particles().velocity) fastest = std::max(fastest, v.norm());
  }
  EXPECT_EQ(sim.filled()[0], 310);
  EXPECT_LT(fastest, bound);
  for (const ImpactTotals& t : sim.impacts().totals()) EXPECT_LT(t.max_speed, 2.0 * bound) << "id " << t.id;
}

}  // namespace
}  // namespace spudsim
