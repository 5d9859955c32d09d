// The blow-up guard (run/blow_up_guard.h): the run stops at the first step that breaks a limit, with
// the clump named (id, template, time, step, what it touches), after writing that step as its last frame
// and its checkpoint; warn mode names it once and runs on; off does nothing.
#include "run/blow_up_guard.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "io/checkpoint.h"
#include "io/results_reader.h"
#include "io/scene.h"
#include "io/scene_error.h"
#include "run/runner.h"
#include "run/simulation.h"
#include "test_support.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;

// Two ten-millimetre three-sphere clumps over a steel floor, `particles` placing them, at dt 1e-5 s.
std::string scene_text(const std::string& particles, const std::string& guard = "") {
  return R"(materials: paper_table4
interactions:
  - {pair: [potato, potato], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.02}
  - {pair: [potato, steel], restitution: 0.5, static_friction: 0.4, rolling_friction: 0.1}
templates:
  tri:
    material: potato
    unit: mm
    spheres: [[-8, 0, 0, 10], [8, 0, 0, 10], [0, 12, 0, 10]]
parts:
  - name: floor
    material: steel
    mesh: {rectangle: {size: [0.4, 0.4], cells: [2, 2]}}
particles:
)" + particles +
         R"(
simulation:
  dt: 1.0e-5
  duration: 0.02
  output_interval: 0.005
  seed: 3
)" + guard;
}

struct Outcome {
  std::string error;  // BlowUpError's message; empty when the run ended
  BlowUp blow_up;
  std::filesystem::path dir;
};

Outcome run(const std::string& text, std::vector<std::string>* messages = nullptr) {
  Outcome o;
  o.dir = temp_dir();
  const std::string path = write_file(o.dir, "scene.yaml", text);
  const Scene scene = load_scene(path);
  RunOptions options;
  options.out_dir = (o.dir / "out").string();
  options.on_message = [messages](const std::string& line) {
    if (messages) messages->push_back(line);
  };
  options.on_warning = options.on_message;
  try {
    run_scene(scene, options);
  } catch (const BlowUpError& e) {
    o.error = e.what();
    o.blow_up = e.blow_up();
  }
  return o;
}

// The second 15 mm above the first: each sphere overlaps the one below it by about 4.9 mm, half its radius.
const char* kOverlapping =
    "  - {template: tri, position: [0, 0, 0.05]}\n  - {template: tri, position: [0, 0.002, 0.065]}\n";

TEST(BlowUpGuard, TwoPotatoesPlacedIntoEachOtherAreRefusedBeforeTheFirstStep) {
  const Outcome o = run(scene_text(kOverlapping));
  ASSERT_FALSE(o.error.empty()) << "the run started";
  EXPECT_EQ(o.blow_up.step, 0u);
  EXPECT_THAT(o.error, HasSubstr("overlapping placement at t = 0 s, before the first step: clump 0 (template tri) is "
                                 "placed into clump 1: they overlap by "));
  EXPECT_THAT(o.error, HasSubstr("above simulation.guard.max_initial_overlap = 0.05 (move them apart)"));
  EXPECT_FALSE(std::filesystem::exists(o.dir / "out" / "results.h5"));  // nothing ran
}

// Two potatoes thrown at each other at 3 m/s: their impact stays inside the default limit; a limit of 0.03
// of the radius stops the run at the step it is passed, writing that step.
const char* kColliding =
    "  - {template: tri, position: [-0.05, 0, 0.1], velocity: [3, 0, 0]}\n"
    "  - {template: tri, position: [0.05, 0, 0.1], velocity: [-3, 0, 0]}\n";

TEST(BlowUpGuard, AnOverlapPastTheLimitStopsTheRunAtThatStepWithItsOutputs) {
  EXPECT_TRUE(run(scene_text(kColliding)).error.empty());
  const Outcome o = run(scene_text(kColliding, "  guard: {max_overlap: 0.03}\n"));
  ASSERT_FALSE(o.error.empty()) << "the run did not stop";
  EXPECT_GT(o.blow_up.step, 1000u);  // they meet after about 11 ms
  EXPECT_EQ(o.blow_up.template_name, "tri");
  EXPECT_THAT(o.error, HasSubstr("(template tri) overlaps clump "));
  EXPECT_THAT(o.error,
              HasSubstr("% of the smaller radius, above simulation.guard.max_overlap = 0.03; touching clump "));
  // The outputs hold the step it stopped at: the checkpoint and the results' last frame.
  const Checkpoint c = read_checkpoint((o.dir / "out" / "checkpoint.bin").string());
  EXPECT_EQ(c.step, o.blow_up.step);
  const ResultsReader results((o.dir / "out" / "results.h5").string());
  EXPECT_EQ(results.frame_count(), 4u);  // t = 0, 5 ms, 10 ms and the step it stopped at
}

TEST(BlowUpGuard, AShotPotatoIsStoppedByItsSpeedAndAFastOneByItsTravel) {
  const Outcome fast = run(scene_text("  - {template: tri, position: [0, 0, 0.1], velocity: [802, 0, 0]}\n"));
  EXPECT_THAT(fast.error, HasSubstr("moves at 802 m/s, above simulation.guard.max_speed = 50 m/s; touching nothing"));
  EXPECT_EQ(fast.blow_up.step, 1u);
  // 40 m/s is below the speed limit, and its 0.4 mm a step below the default travel limit (half the 10 mm
  // radius); with the limit lowered to 0.01 of the radius (0.1 mm) the travel is what stops it.
  const Outcome travel = run(scene_text("  - {template: tri, position: [0, 0, 0.1], velocity: [40, 0, 0]}\n",
                                        "  guard: {max_step_travel: 0.01}\n"));
  EXPECT_THAT(travel.error, HasSubstr("travels 0.4 mm in one step, more than simulation.guard.max_step_travel = 0.01 "
                                      "of its smallest sphere's radius (10 mm): it could tunnel"));
}

TEST(BlowUpGuard, ANonFiniteStateIsStopped) {
  const Outcome o = run(scene_text("  - {template: tri, position: [0, 0, 0.1], angular_velocity: [1e300, 0, 0]}\n"));
  EXPECT_THAT(o.error, HasSubstr("has a non-finite position, orientation or velocity"));
}

TEST(BlowUpGuard, WarnNamesTheClumpOnceAndRunsOnAndOffSaysNothing) {
  std::vector<std::string> messages;
  const Outcome warned = run(scene_text(kColliding, "  guard: {mode: warn, max_overlap: 0.03}\n"), &messages);
  EXPECT_TRUE(warned.error.empty());
  int warnings = 0;
  for (const std::string& m : messages)
    if (m.rfind("warning: blow-up at", 0) == 0) ++warnings;
  EXPECT_GE(warnings, 1);
  EXPECT_LE(warnings, 2);  // once a clump: at most the two of the pair
  messages.clear();
  const Outcome off = run(scene_text(kOverlapping, "  guard: {mode: off, max_overlap: 0.03}\n"), &messages);
  EXPECT_TRUE(off.error.empty());
  for (const std::string& m : messages) EXPECT_THAT(m, ::testing::Not(HasSubstr("blow-up")));
}

TEST(BlowUpGuard, ItsKeysAreChecked) {
  const std::filesystem::path dir = temp_dir();
  const auto error_of = [&](const std::string& guard) {
    try {
      load_scene(write_file(dir, "scene.yaml", scene_text(kOverlapping, guard)));
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_THAT(error_of("  guard: {mode: loud}\n"), HasSubstr("mode"));
  EXPECT_THAT(error_of("  guard: {max_overlap: 2}\n"), HasSubstr("expected a fraction of the radius in (0, 1]"));
  EXPECT_THAT(error_of("  guard: {max_speed: -1}\n"), HasSubstr("max_speed"));
  EXPECT_THAT(error_of("  guard: {max_sped: 10}\n"), HasSubstr("max_sped"));
  // The guard does not change the dynamics: a checkpoint of one guard restarts under another.
  const Scene a = load_scene(write_file(dir, "a.yaml", scene_text(kOverlapping)));
  const Scene b = load_scene(write_file(dir, "b.yaml", scene_text(kOverlapping, "  guard: {mode: warn}\n")));
  EXPECT_EQ(a.state_hash, b.state_hash);
}

}  // namespace
}  // namespace spudsim
