// Scene `fill:` entries: random insertion with random_packing and the run's RNG, once at t = 0 or again
// every `every` seconds until `count` are in; overlap-free, reproducible from the seed, continued bit for
// bit by a restart, and every bad input named with file, line and key.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/checkpoint.h"
#include "io/scene.h"
#include "io/scene_error.h"
#include "run/runner.h"
#include "run/simulation.h"
#include "test_support.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;

// Three 8 mm potato spheres (bounding radius about 15 mm) in a closed 70 x 70 x 300 mm steel box; the
// fill region is the box's inside. Lines 1-15; a test appends its fill entry.
const std::string kHead =
    "materials: paper_table4\n"                                                                       // 1
    "interactions:\n"                                                                                 // 2
    "  - {pair: [potato, potato], restitution: 0.2, static_friction: 0.5, rolling_friction: 0.05}\n"  // 3
    "  - {pair: [potato, steel], restitution: 0.2, static_friction: 0.4, rolling_friction: 0.1}\n"    // 4
    "templates:\n"                                                                                    // 5
    "  tri:\n"                                                                                        // 6
    "    material: potato\n"                                                                          // 7
    "    unit: mm\n"                                                                                  // 8
    "    spheres: [[-8, 0, 0, 8], [8, 0, 0, 8], [0, 12, 0, 8]]\n"                                     // 9
    "parts:\n"                                                                                        // 10
    "  - name: box\n"                                                                                 // 11
    "    material: steel\n"                                                                           // 12
    "    mesh: {box: {lo: [-0.035, -0.035, 0], hi: [0.035, 0.035, 0.3]}}\n"                           // 13
    "simulation: {dt: 5.0e-5, duration: 0.4, output_interval: 0.1, seed: 3}\n"                        // 14
    "fill:\n";                                                                                        // 15

// 40 clumps wanted, a pass every 0.05 s (1000 steps): the first pass cannot place them all.
const std::string kSettle = kHead +
                            "  - template: tri\n"
                            "    count: 40\n"
                            "    region: {lo: [-0.035, -0.035, 0.0], hi: [0.035, 0.035, 0.3]}\n"
                            "    velocity: [0, 0, -0.5]\n"
                            "    every: 0.05\n";
constexpr int kPeriod = 1000;  // steps: 0.05 s / 5e-5 s

Scene load_text(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return load_scene(write_file(temp_dir(), "scene.yaml", text), overrides);
}

std::vector<FillEvent> events;
void record(const FillEvent& e) { events.push_back(e); }

void run(Simulation& sim, int steps) {
  for (int i = 0; i < steps; ++i) sim.step();
}

std::string state_bytes(const Simulation& sim) { return encode_checkpoint(sim.checkpoint()); }

// World sphere centres of clump i, from its pose.
std::vector<Vec3> sphere_centres(const World& w, std::size_t i) {
  const ClumpTemplate& t = w.model().templates[std::size_t(w.particles().template_id[i])];
  std::vector<Vec3> out;
  for (const Sphere& s : t.spheres) out.push_back(w.particles().position[i] + w.particles().orientation[i] * s.centre);
  return out;
}

TEST(SceneFill, EntryIsRead) {
  const Scene s = load_text(kHead +
                            "  - template: tri\n"
                            "    count: 7\n"
                            "    region: {lo: [-0.03, -0.03, 0.1], hi: [0.03, 0.03, 0.2]}\n"
                            "    velocity: [0, 0.1, -0.5]\n"
                            "    every: 0.02\n"
                            "    until: 0.3\n"
                            "    overlap_by_spheres: true\n"
                            "    max_attempts: 50\n"
                            "    over_parts: true\n"
                            "  - {template: tri, count: 1,\n"
                            "     region: {lo: [-0.03, -0.03, 0.2], hi: [0.03, 0.03, 0.25]}}\n");
  ASSERT_EQ(s.fills.size(), 2u);
  const FillSpec& f = s.fills[0];
  EXPECT_EQ(f.template_id, 0);
  EXPECT_EQ(f.count, 7);
  EXPECT_EQ(f.region_lo, Vec3(-0.03, -0.03, 0.1));
  EXPECT_EQ(f.region_hi, Vec3(0.03, 0.03, 0.2));
  EXPECT_EQ(f.velocity, Vec3(0, 0.1, -0.5));
  ASSERT_TRUE(f.every.has_value());
  EXPECT_EQ(*f.every, 0.02);
  EXPECT_EQ(f.until, 0.3);
  EXPECT_TRUE(f.overlap_by_spheres);
  EXPECT_EQ(f.max_attempts, 50);
  EXPECT_TRUE(f.over_parts);
  const FillSpec& g = s.fills[1];  // defaults
  EXPECT_FALSE(g.over_parts);
  EXPECT_FALSE(g.every.has_value());
  EXPECT_EQ(g.until, std::numeric_limits<double>::infinity());
  EXPECT_FALSE(g.overlap_by_spheres);
  EXPECT_EQ(g.max_attempts, 500);
  EXPECT_EQ(g.velocity, Vec3::Zero());
  EXPECT_TRUE(s.particles.empty());
  // The fill is part of what a checkpoint is checked against.
  EXPECT_NE(load_text(kSettle).hash, load_text(kSettle, {"fill[0].count=41"}).hash);
}

TEST(SceneFill, PlacesExactlyTheCountWhenRoomAllows) {
  const Scene s = load_text(kHead +
                            "  - {template: tri, count: 12, region: {lo: [-0.035, -0.035, 0.0], hi: "
                            "[0.035, 0.035, 0.3]}, velocity: [0, 0, -0.5]}\n"
                            "particles:\n  - {template: tri, position: [0, 0, 0.02]}\n");
  events.clear();
  Simulation sim = Simulation::from_scene(s, record);
  ASSERT_EQ(sim.world().particles().size(), 13u);  // the explicit clump, then the fill's
  EXPECT_EQ(sim.filled(), std::vector<int>{12});
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(fill_line(events[0]), "fill[0] tri: +12 at t = 0.000 s (12/12)");
  for (std::size_t i = 1; i < 13; ++i) {
    EXPECT_EQ(sim.world().particles().id[i], i);  // one entry: ids follow the particles' without a gap
    EXPECT_EQ(sim.world().particles().velocity[i], Vec3(0, 0, -0.5));
  }
  // One pass only: no more clumps later.
  run(sim, 2 * kPeriod);
  EXPECT_EQ(sim.world().particles().size(), 13u);
  EXPECT_EQ(events.size(), 1u);
}

// Every pair of clumps: bounding spheres apart, or (by_spheres) every pair of their spheres apart; every
// bounding sphere inside the region.
void expect_no_overlap(const World& w, bool by_spheres, const Vec3& lo, const Vec3& hi) {
  const ParticleState& p = w.particles();
  const auto& templates = w.model().templates;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double ri = templates[std::size_t(p.template_id[i])].bounding_radius;
    EXPECT_TRUE(((p.position[i] - lo).array() >= ri).all() && ((hi - p.position[i]).array() >= ri).all()) << i;
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double rj = templates[std::size_t(p.template_id[j])].bounding_radius;
      if (!by_spheres) {
        EXPECT_GE((p.position[i] - p.position[j]).norm(), ri + rj) << i << " " << j;
        continue;
      }
      const auto a = sphere_centres(w, i), b = sphere_centres(w, j);
      const auto& sa = templates[std::size_t(p.template_id[i])].spheres;
      const auto& sb = templates[std::size_t(p.template_id[j])].spheres;
      for (std::size_t k = 0; k < a.size(); ++k)
        for (std::size_t l = 0; l < b.size(); ++l)
          EXPECT_GE((a[k] - b[l]).norm(), (sa[k].radius + sb[l].radius) * (1.0 - 1e-12)) << i << " " << j;
    }
  }
}

TEST(SceneFill, ClumpsDoNotOverlap) {
  const Vec3 lo(-0.035, -0.035, 0.0), hi(0.035, 0.035, 0.3);
  const Scene bounding = load_text(kSettle);
  const Scene spheres = load_text(kSettle + "    overlap_by_spheres: true\n");
  Simulation a = Simulation::from_scene(bounding);
  Simulation b = Simulation::from_scene(spheres);
  SCOPED_TRACE(std::to_string(a.filled()[0]) + " by bounding spheres, " + std::to_string(b.filled()[0]) +
               " by spheres");
  EXPECT_GE(a.filled()[0], 5);
  EXPECT_LT(a.filled()[0], 40);
  EXPECT_GT(b.filled()[0], a.filled()[0]);  // the spheres' own test packs denser
  expect_no_overlap(a.world(), false, lo, hi);
  expect_no_overlap(b.world(), true, lo, hi);
}

TEST(SceneFill, RepeatedPassesReachTheCountAsTheBedSettles) {
  const Scene s = load_text(kSettle);
  events.clear();
  Simulation sim = Simulation::from_scene(s, record);
  const int first = sim.filled()[0];
  EXPECT_LT(first, 40);
  for (int pass = 1; pass <= 8 && sim.filled()[0] < 40; ++pass) {
    run(sim, kPeriod - 1);
    EXPECT_EQ(events.size(), std::size_t(pass)) << "a pass between two pass times";
    run(sim, 1);
    EXPECT_EQ(events.size(), std::size_t(pass + 1));
  }
  EXPECT_EQ(sim.filled()[0], 40);
  EXPECT_EQ(sim.world().particles().size(), 40u);
  ASSERT_GE(events.size(), 2u);
  int total = 0;
  for (std::size_t k = 0; k < events.size(); ++k) {
    EXPECT_DOUBLE_EQ(events[k].time, double(k) * kPeriod * 5.0e-5);
    total += events[k].added;
    EXPECT_EQ(events[k].total, total);
  }
  EXPECT_EQ(total, 40);
  // Count reached: no more passes.
  const std::size_t n = events.size();
  run(sim, 2 * kPeriod);
  EXPECT_EQ(events.size(), n);
  EXPECT_EQ(sim.world().particles().size(), 40u);
}

TEST(SceneFill, NoPassAfterUntil) {
  const Scene s = load_text(kSettle + "    until: 0.12\n");  // passes at 0, 0.05, 0.10 only
  events.clear();
  Simulation sim = Simulation::from_scene(s, record);
  run(sim, 4 * kPeriod);
  ASSERT_EQ(events.size(), 3u);
  EXPECT_FALSE(events[1].last);
  EXPECT_TRUE(events[2].last);
  EXPECT_LT(sim.filled()[0], 40);
  EXPECT_THAT(fill_line(events[2]),
              HasSubstr("; no further pass: " + std::to_string(40 - sim.filled()[0]) + " not placed"));
}

TEST(SceneFill, SameSeedSamePositionsOtherSeedOthers) {
  const Scene sa = load_text(kSettle), sb = load_text(kSettle), sc = load_text(kSettle, {"simulation.seed=4"});
  Simulation a = Simulation::from_scene(sa);  // a Simulation keeps a pointer to its Scene
  Simulation b = Simulation::from_scene(sb);
  Simulation c = Simulation::from_scene(sc);
  EXPECT_EQ(state_bytes(a), state_bytes(b));
  ASSERT_EQ(a.world().particles().size(), b.world().particles().size());
  bool differs = c.world().particles().size() != a.world().particles().size();
  for (std::size_t i = 0; i < a.world().particles().size() && !differs; ++i)
    differs = a.world().particles().position[i] != c.world().particles().position[i];
  EXPECT_TRUE(differs);
}

// Entry 0 wants 100 but one pass places fewer; entry 1's ids still start after entry 0's block, and a
// restart reads both counters back from the ids.
TEST(SceneFill, TwoEntriesKeepTheirOwnIdBlocksAndCounts) {
  const auto dir = temp_dir();
  const Scene s = load_scene(write_file(
      dir, "two.yaml",
      kHead +
          "  - {template: tri, count: 100, region: {lo: [-0.035, -0.035, 0.2], hi: [0.035, 0.035, 0.3]}}\n"
          "  - {template: tri, count: 4, region: {lo: [-0.035, -0.035, 0.0], hi: [0.035, 0.035, 0.1]}, every: 0.05}\n"
          "particles:\n  - {template: tri, position: [0, 0, 0.15]}\n"));
  Simulation sim = Simulation::from_scene(s);
  const int n = sim.filled()[0];
  EXPECT_GT(n, 0);
  EXPECT_LT(n, 100);
  EXPECT_EQ(sim.filled()[1], 4);
  std::vector<std::uint64_t> expected{0};
  for (int i = 0; i < n; ++i) expected.push_back(std::uint64_t(1 + i));
  for (int i = 0; i < 4; ++i) expected.push_back(std::uint64_t(101 + i));
  EXPECT_EQ(sim.world().particles().id, expected);
  EXPECT_EQ(sim.world().next_id(), 105u);
  run(sim, 10);
  const std::string path = (dir / "checkpoint.bin").string();
  sim.write_checkpoint(path);
  EXPECT_EQ(Simulation::from_checkpoint(s, path).filled(), (std::vector<int>{n, 4}));
}

// Checkpoint at step 1500, half way between the passes at 1000 and 2000 steps; the restart must take
// the counter and the pass times from the checkpoint and end in the same bytes as a straight run.
TEST(SceneFill, RestartBetweenPassesContinuesBitIdentically) {
  const auto dir = temp_dir();
  const Scene scene = load_scene(write_file(dir, "settle.yaml", kSettle));
  Simulation straight = Simulation::from_scene(scene);
  run(straight, 1500);
  const std::vector<int> at_checkpoint = straight.filled();
  const std::string path = (dir / "checkpoint.bin").string();
  straight.write_checkpoint(path);
  run(straight, 3000);
  EXPECT_GT(straight.filled()[0], at_checkpoint[0]);  // passes happened after the checkpoint

  events.clear();
  Simulation restarted = Simulation::from_checkpoint(scene, path, record);
  EXPECT_EQ(restarted.filled(), at_checkpoint);
  run(restarted, 3000);
  ASSERT_EQ(events.size(), 3u);  // at 2000, 3000 and 4000 steps, unless the count was reached earlier
  EXPECT_DOUBLE_EQ(events[0].time, 0.1);
  EXPECT_EQ(restarted.filled(), straight.filled());
  EXPECT_EQ(state_bytes(restarted), state_bytes(straight));
  EXPECT_EQ(restarted.rng()(), straight.rng()());
}

// The same through `spudsim run`'s loop: stopped between two passes and restarted, the final checkpoint
// file is byte for byte that of an uninterrupted run; each pass is reported as a line.
TEST(SceneFill, StoppedAndRestartedRunEndsWithTheSameCheckpointBytes) {
  const auto dir = temp_dir();
  const Scene scene = load_scene(write_file(dir, "settle.yaml", kSettle), {"simulation.duration=0.2"});
  std::vector<std::string> lines;
  RunOptions straight_options;
  straight_options.out_dir = (dir / "straight").string();
  straight_options.on_message = [&](const std::string& line) { lines.push_back(line); };
  const RunSummary straight = run_scene(scene, straight_options);
  ASSERT_EQ(lines.size(), 5u);  // t = 0, 0.05, 0.10, 0.15, 0.20
  EXPECT_THAT(lines[0], HasSubstr("fill[0] tri: +"));
  EXPECT_THAT(lines[4], HasSubstr(" at t = 0.200 s ("));

  volatile std::sig_atomic_t stop = 0;
  RunOptions options;
  options.out_dir = (dir / "stopped").string();
  options.stop = &stop;
  options.on_message = [](const std::string&) {};
  options.on_step = [&](const RunProgress& p) {
    if (p.world.step_count() == 1700) stop = SIGINT;
  };
  EXPECT_TRUE(run_scene(scene, options).interrupted);
  stop = 0;
  options.on_step = nullptr;
  options.restart = (dir / "stopped" / "checkpoint.bin").string();
  const RunSummary second = run_scene(scene, options);
  EXPECT_EQ(second.last_step, straight.last_step);

  const auto bytes = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  };
  EXPECT_EQ(bytes(second.checkpoint_path), bytes(straight.checkpoint_path));
}

// ---- bad inputs ----

// Entry lines: 16 template, 17 count, 18 region, then the extra keys from line 19.
std::string entry(const std::string& count, const std::string& region, const std::string& extra = "",
                  const std::string& name = "tri") {
  return kHead + "  - template: " + name + "\n    count: " + count + "\n    region: " + region + "\n" + extra;
}
const std::string kRegion = "{lo: [-0.035, -0.035, 0.0], hi: [0.035, 0.035, 0.3]}";

TEST(SceneFillErrors, UnknownKey) {
  expect_names(scene_error_of(entry("5", kRegion, "    evry: 0.1\n")), 19, "fill[0].evry",
               "unknown key 'evry'; expected template, count, region, velocity, every, until, overlap_by_spheres, "
               "max_attempts, top_up, clear_of_parts or over_parts");
}

TEST(SceneFillErrors, CountBelowOne) {
  expect_names(scene_error_of(entry("0", kRegion)), 17, "fill[0].count",
               "expected a whole number in [1, 100000000], got 0");
  expect_names(scene_error_of(entry("2.5", kRegion)), 17, "fill[0].count", "2.5");
}

TEST(SceneFillErrors, RegionLoNotBelowHi) {
  expect_names(scene_error_of(entry("5", "{lo: [0, 0, 0.3], hi: [0.035, 0.035, 0.0]}")), 18, "fill[0].region",
               "expected lo < hi in every coordinate");
}

TEST(SceneFillErrors, RegionTooSmallForOneClump) {
  const SceneFailure f = scene_error_of(entry("5", "{lo: [0, 0, 0], hi: [0.02, 0.2, 0.2]}"));
  expect_names(f, 18, "fill[0].region", "a region of 0.02 x 0.2 x 0.2 m cannot hold one 'tri' clump");
  EXPECT_THAT(f.message, HasSubstr("needs 0.0"));
}

TEST(SceneFillErrors, UnknownTemplate) {
  expect_names(scene_error_of(entry("5", kRegion, "", "tater")), 16, "fill[0].template",
               "unknown template 'tater'; expected tri");
}

TEST(SceneFillErrors, EveryMustBePositive) {
  expect_names(scene_error_of(entry("5", kRegion, "    every: 0\n")), 19, "fill[0].every",
               "expected a number > 0, got 0");
  expect_names(scene_error_of(entry("5", kRegion, "    every: -0.1\n")), 19, "fill[0].every", "expected a number > 0");
}

TEST(SceneFillErrors, OtherValues) {
  expect_names(scene_error_of(entry("5", kRegion, "    until: -1\n")), 19, "fill[0].until", "expected a number >= 0");
  expect_names(scene_error_of(entry("5", kRegion, "    max_attempts: 0\n")), 19, "fill[0].max_attempts",
               "expected a whole number in [1, 1000000], got 0");
  expect_names(scene_error_of(entry("5", kRegion, "    velocity: [0, 0]\n")), 19, "fill[0].velocity", "3 numbers");
  expect_names(scene_error_of(entry("5", kRegion, "    overlap_by_spheres: maybe\n")), 19, "fill[0].overlap_by_spheres",
               "maybe");
  expect_names(scene_error_of(kHead + "  - {template: tri, count: 5}\n"), 16, "fill[0].region",
               "missing required key 'region'");
  expect_names(scene_error_of(kHead + "  template: tri\n"), 16, "fill", "sequence");
}

TEST(SceneFillErrors, FillInsideParticlesPointsToTheSection) {
  expect_names(scene_error_of(kHead + "  - {template: tri, count: 1, region: " + kRegion + "}\n" +
                              "particles:\n  - fill: {template: tri}\n"),  // line 18
               18, "particles[0].fill", "belongs in the top-level `fill:` section");
}

// A region already taken (here by an explicit clump in its middle) places nothing: a runtime error naming
// the entry and saying how many were placed.
TEST(SceneFillErrors, RegionThatCannotHoldOneClumpAtRunTime) {
  const Scene s = load_text(kHead +
                            "  - {template: tri, count: 5,\n"
                            "     region: {lo: [-0.02, -0.02, 0.23], hi: [0.02, 0.02, 0.27]}}\n"
                            "particles:\n  - {template: tri, position: [0, 0, 0.25]}\n");
  try {
    Simulation::from_scene(s);
    FAIL() << "no FillError";
  } catch (const FillError& e) {
    EXPECT_THAT(e.what(), HasSubstr("fill[0] tri: 0 of 5 clumps placed at t = 0.000 s: the region [-0.02, -0.02, 0.23] "
                                    ".. [0.02, 0.02, 0.27] m cannot hold even one"));
  }
}

}  // namespace
}  // namespace spudsim
