// The README's first command, `spudsim run scenes/quickstart/device.yaml`: the paper's baseline device
// continued from its committed checkpoint. A change to the device or the engine that invalidates that
// checkpoint fails here, not in a new user's first run.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/scene.h"
#include "run/simulation.h"
#include "test_support.h"

namespace spudsim {
namespace {

std::string source_path(const std::string& relative) { return std::string(SPUDSIM_SOURCE_DIR) + "/" + relative; }

TEST(QuickstartScene, IsTheBaselineButForWhereItStartsAndHowLongItRuns) {
  const Scene quick = load_scene(source_path("scenes/quickstart/device.yaml"));
  const Scene baseline = load_scene(source_path("scenes/paper/baseline.yaml"));
  EXPECT_EQ(quick.hash, baseline.hash);  // the hash leaves out duration and restart_from
  EXPECT_EQ(quick.state_hash, baseline.state_hash);
  EXPECT_TRUE(quick.warnings.empty());
  EXPECT_EQ(std::filesystem::canonical(quick.run.restart_from),
            std::filesystem::canonical(source_path("tests/data/baseline_8s.bin")));
  EXPECT_DOUBLE_EQ(quick.run.duration, 14.0);
}

TEST(QuickstartScene, ItsCheckpointLoadsAndLeavesAboutTwoChainLapsToRun) {
  const Scene quick = load_scene(source_path("scenes/quickstart/device.yaml"));
  const Simulation sim = Simulation::from_checkpoint(quick, quick.run.restart_from);
  EXPECT_NEAR(sim.world().time(), 8.0, 1e-3);
  EXPECT_GT(sim.world().particles().size(), 200u);  // the bed, after the outlet took its share
  // Two laps of the 12 spoons at 0.6 m/s: the 6 s left give a rate, not "not enough passages".
  const MeteringDevice& device = *quick.device;
  const double lap_seconds = device.spec.spoons.count * device.spacing() / device.spec.chain.speed;
  EXPECT_GT(quick.run.duration - sim.world().time(), 1.8 * lap_seconds);
}

TEST(QuickstartScene, ARestartFromThatIsNotAFileIsNamed) {
  const std::string path = source_path("scenes/quickstart/device.yaml");
  try {
    load_scene(path, {"simulation.restart_from=no_such.bin"});
    FAIL() << "expected a SceneError";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()), path +
                                         ": --set simulation.restart_from=no_such.bin: simulation.restart_from: no "
                                         "checkpoint file " +
                                         source_path("scenes/quickstart/no_such.bin"));
  }
}

}  // namespace
}  // namespace spudsim
