// A fill entry's top-up (TopUpSpec, scene `fill[].top_up`): the zone is brought back to `keep` clumps at
// each top-up step, never beyond; top-up clumps take fresh ids; a restart continues it bit for bit; bad
// keys are named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "io/checkpoint.h"
#include "io/scene.h"
#include "run/simulation.h"
#include "test_support.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;

// Ten three-sphere clumps dropped into a closed 70 x 70 x 300 mm steel box at t = 0; the top-up keeps ten
// in the box, checking every 0.05 s (1000 steps). Lines 1-20; a test may append keys to the top_up map.
std::string scene_text(
    const std::string& top_up = "{keep: 10, zone: {lo: [-0.035, -0.035, 0], hi: [0.035, 0.035, 0.3]}, every: 0.05}") {
  return "materials: paper_table4\n"
         "interactions:\n"
         "  - {pair: [potato, potato], restitution: 0.2, static_friction: 0.5, rolling_friction: 0.05}\n"
         "  - {pair: [potato, steel], restitution: 0.2, static_friction: 0.4, rolling_friction: 0.1}\n"
         "templates:\n"
         "  tri:\n"
         "    material: potato\n"
         "    unit: mm\n"
         "    spheres: [[-8, 0, 0, 8], [8, 0, 0, 8], [0, 12, 0, 8]]\n"
         "parts:\n"
         "  - name: box\n"
         "    material: steel\n"
         "    mesh: {box: {lo: [-0.035, -0.035, 0], hi: [0.035, 0.035, 0.3]}}\n"
         "simulation: {dt: 5.0e-5, duration: 0.2, output_interval: 0.1, seed: 5}\n"
         "fill:\n"
         "  - template: tri\n"
         "    count: 10\n"
         "    region: {lo: [-0.035, -0.035, 0.1], hi: [0.035, 0.035, 0.3]}\n"
         "    velocity: [0, 0, -0.5]\n"
         "    top_up: " +
         top_up + "\n";  // line 20
}

std::vector<FillEvent> events;
void record(const FillEvent& e) { events.push_back(e); }
void run_to(Simulation& sim, std::uint64_t step) {
  while (sim.world().step_count() < step) sim.step();
}

TEST(FillTopUp, RestoresTheZoneToKeepAtTheNextTopUpStep) {
  const Scene scene = load_scene(write_file(temp_dir(), "scene.yaml", scene_text()));
  events.clear();
  Simulation sim = Simulation::from_scene(scene, record);
  ASSERT_EQ(sim.world().particles().size(), 10u);
  run_to(sim, 500);
  sim.world().remove_clumps({0, 2, 5, 7});  // as a sink would
  run_to(sim, 999);
  EXPECT_EQ(sim.world().particles().size(), 6u);  // nothing before the top-up step
  run_to(sim, 1000);
  EXPECT_EQ(sim.world().particles().size(), 10u);
  EXPECT_EQ(sim.topped_up()[0], 4);
  EXPECT_EQ(sim.filled()[0], 10);  // the entry's own count is unchanged
  // Fresh ids after the entry's block 0..9.
  const auto& ids = sim.world().particles().id;
  EXPECT_EQ(std::count_if(ids.begin(), ids.end(), [](std::uint64_t id) { return id >= 10; }), 4);
  ASSERT_EQ(events.size(), 2u);  // the t = 0 pass, then the top-up
  EXPECT_TRUE(events[1].top_up);
  EXPECT_EQ(events[1].in_zone, 6);
  EXPECT_EQ(events[1].added, 4);
  EXPECT_EQ(fill_line(events[1]), "fill[0] tri: top-up +4 at t = 0.050 s (6 -> 10 wanted in the zone)");
  // A full zone is left alone.
  run_to(sim, 4000);
  EXPECT_EQ(sim.topped_up()[0], 4);
  EXPECT_EQ(sim.world().particles().size(), 10u);
}

TEST(FillTopUp, WaitsForFrom) {
  const Scene scene = load_scene(write_file(
      temp_dir(), "scene.yaml",
      scene_text("{keep: 12, zone: {lo: [-0.035, -0.035, 0], hi: [0.035, 0.035, 0.3]}, every: 0.05, from: 0.1}")));
  Simulation sim = Simulation::from_scene(scene);
  run_to(sim, 1999);
  EXPECT_EQ(sim.world().particles().size(), 10u);
  run_to(sim, 2000);  // t = 0.1 s
  EXPECT_EQ(sim.world().particles().size(), 12u);
  EXPECT_EQ(sim.topped_up()[0], 2);
}

TEST(FillTopUp, RestartContinuesTheTopUpsBitForBit) {
  const auto dir = temp_dir();
  const Scene scene = load_scene(write_file(dir, "scene.yaml", scene_text()));
  Simulation straight = Simulation::from_scene(scene);
  run_to(straight, 500);
  straight.world().remove_clumps({1, 3, 4});
  run_to(straight, 800);
  const std::string path = (dir / "checkpoint.bin").string();
  straight.write_checkpoint(path);
  run_to(straight, 2500);
  ASSERT_EQ(straight.topped_up()[0], 3);

  Simulation restarted = Simulation::from_checkpoint(scene, path);
  run_to(restarted, 2500);
  EXPECT_EQ(restarted.topped_up()[0], 3);
  EXPECT_EQ(encode_checkpoint(restarted.checkpoint()), encode_checkpoint(straight.checkpoint()));
}

TEST(FillTopUpErrors, MissingEveryAndBadZoneAreNamed) {
  expect_names(scene_error_of(scene_text("{keep: 10, zone: {lo: [0, 0, 0], hi: [1, 1, 1]}}")), 20,
               "fill[0].top_up.every", "missing required key 'every'");
  expect_names(scene_error_of(scene_text("{keep: 10, zone: {lo: [0, 0, 1], hi: [1, 1, 0]}, every: 0.1}")), 20,
               "fill[0].top_up.zone", "expected lo < hi in every coordinate");
  expect_names(scene_error_of(scene_text("{keep: 0, zone: {lo: [0, 0, 0], hi: [1, 1, 1]}, every: 0.1}")), 20,
               "fill[0].top_up.keep", "expected a whole number in [1, 100000000], got 0");
  expect_names(scene_error_of(scene_text("{kep: 10, zone: {lo: [0, 0, 0], hi: [1, 1, 1]}, every: 0.1}")), 20,
               "fill[0].top_up.kep", "unknown key 'kep'; expected keep, zone, every or from");
}

}  // namespace
}  // namespace spudsim
