// Identical runs write identical results.h5 bytes (HDF5's object timestamps are off), so a user can
// compare two runs with cmp; and a restart that would do no steps says so instead of silently doing nothing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "io/scene.h"
#include "run/runner.h"
#include "test_support.h"

namespace spudsim {
namespace {

namespace fs = std::filesystem;

RunSummary run_into(const fs::path& out, const std::string& scene_path, const std::string& restart = "",
                    const std::vector<std::string>& overrides = {}) {
  const Scene scene = load_scene(scene_path, overrides);
  RunOptions options;
  options.out_dir = out.string();
  options.restart = restart;
  options.on_message = [](const std::string&) {};
  return run_scene(scene, options);
}

TEST(ResultsBytes, TwoIdenticalRunsWriteIdenticalBytesAlsoAfterARestart) {
  const fs::path dir = temp_dir();
  const std::string scene = write_file(dir, "balls.yaml", kThreeBallsScene);
  for (const char* run : {"a", "b"}) {
    // HDF5's timestamps have a resolution of one second: b starts in another second than a.
    if (run[0] == 'b') std::this_thread::sleep_for(std::chrono::milliseconds(1100));
    run_into(dir / run, scene, "", {"simulation.duration=0.005"});
    // Continued in the same folder: the writer reopens the file and appends.
    run_into(dir / run, scene, (dir / run / "checkpoint.bin").string());
  }
  const std::string a = file_text(dir / "a" / "results.h5"), b = file_text(dir / "b" / "results.h5");
  ASSERT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b) << "results.h5 differ (" << a.size() << " and " << b.size() << " bytes)";
  EXPECT_EQ(file_text(dir / "a" / "checkpoint.bin"), file_text(dir / "b" / "checkpoint.bin"));
}

TEST(ResultsBytes, ARestartThatWouldDoNoStepsSaysSoAndWritesNothing) {
  const fs::path dir = temp_dir();
  const std::string scene = write_file(dir, "balls.yaml", kThreeBallsScene);
  run_into(dir / "run", scene);  // to t = 0.01 s
  const std::string before = file_text(dir / "run" / "results.h5");
  try {
    run_into(dir / "run", scene, (dir / "run" / "checkpoint.bin").string(), {"simulation.duration=0.008"});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("checkpoint.bin: the checkpoint is at t = 0.010000 s (step 100), and "
                                               "simulation.duration = 0.008000 s ends there or before: the restart "
                                               "would do no steps."));
  }
  EXPECT_EQ(file_text(dir / "run" / "results.h5"), before);
}

}  // namespace
}  // namespace spudsim
