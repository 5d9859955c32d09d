#pragma once
// Helpers shared by the tests: a fresh folder per test and files in it, scene-error checks, and the
// verification-case check.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "io/scene.h"
#include "io/scene_error.h"
#include "verify/verification_case.h"

namespace spudsim {

// A new, empty folder named after the running test (and the process, so parallel ctest runs differ).
inline std::filesystem::path temp_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = std::filesystem::temp_directory_path() / ("spudsim_" + std::string(info->test_suite_name()) + "_" +
                                                             info->name() + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Writes `text` to dir/name (bytes as given) and returns the path.
inline std::string write_file(const std::filesystem::path& dir, const std::string& name, const std::string& text) {
  const std::string path = (dir / name).string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// The whole file as bytes ("" when it cannot be read).
inline std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

struct Shell {
  int status = -1;
  std::string output;
};

// Runs `command` with stdout and stderr to a file in `dir`; the exit status and the output.
inline Shell shell(const std::filesystem::path& dir, const std::string& command) {
  const std::filesystem::path log = dir / "shell.log";
  const int raw = std::system((command + " > '" + log.string() + "' 2>&1").c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, file_text(log)};
}

// Three balls dropped on a steel plate, 0.01 s (100 steps): a whole run through the executable takes a
// fraction of a second (the sweep and MPI tests).
inline const char* const kThreeBallsScene = R"(materials:
  builtin: paper_table4
interactions:
  - {pair: [potato, steel], restitution: 0.7, static_friction: 0.3, rolling_friction: 0.2}
templates:
  ball: {material: potato, spheres: [[0, 0, 0, 0.01]]}
parts:
  - {name: plate, material: steel, mesh: {rectangle: {size: [0.2, 0.2]}}}
particles:
  - {template: ball, position: [0, 0, 0.0105]}
  - {template: ball, position: [0.03, 0, 0.02]}
  - {template: ball, position: [-0.03, 0, 0.015], velocity: [0, 0, -0.2]}
simulation:
  dt: 1.0e-4
  duration: 0.01
  output_interval: 0.005
)";

// A scene file written from `text` and the SceneError loading it raised.
struct SceneFailure {
  std::string file;     // the scene file written
  std::string message;  // SceneError::what()
};

// Writes `text` as a scene file and returns the SceneError loading it (with `overrides`) raises (fails the
// test if none).
inline SceneFailure scene_error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  const std::string path = write_file(temp_dir(), "scene.yaml", text);
  try {
    load_scene(path, overrides);
  } catch (const SceneError& e) {
    return {path, e.what()};
  }
  ADD_FAILURE() << "no SceneError for:\n" << text;
  return {path, ""};
}

// The message names the file, the line, the key path and the expectation.
inline void expect_names(const SceneFailure& f, int line, const std::string& key, const std::string& expectation) {
  using ::testing::HasSubstr;
  EXPECT_THAT(f.message, HasSubstr(f.file));
  EXPECT_THAT(f.message, HasSubstr("line " + std::to_string(line) + ":"));
  EXPECT_THAT(f.message, HasSubstr(": " + key + ":"));
  EXPECT_THAT(f.message, HasSubstr(expectation));
}

// A steel plate, one sphere of radius 20 mm resting on it, pulled along +x from 0.2 s at 0.1 N/s, at
// `where` (a loads: key, e.g. "at_height: 0.0"); the potato-steel pair's SF and RF as given, and
// `simulation_extra` (", seed: 2") appended to the simulation: map. For the sliding-friction tests.
inline std::string pulled_sphere_scene(double sf, double rf, const std::string& where, double duration,
                                       const std::string& simulation_extra = "") {
  return "materials: {builtin: paper_table4}\n"
         "interactions:\n"
         "  - {pair: [potato, steel], restitution: 0.3, static_friction: " +
         std::to_string(sf) + ", rolling_friction: " + std::to_string(rf) +
         "}\n"
         "templates:\n"
         "  ball: {material: potato, spheres: [[0, 0, 0, 0.02]]}\n"
         "parts:\n"
         "  - {name: plate, material: steel, mesh: {rectangle: {size: [0.6, 0.4]}}}\n"
         "particles:\n"
         "  - {template: ball, position: [0, 0, 0.0199]}\n"
         "loads:\n"
         "  - {clump: 0, direction: [1, 0, 0], rate: 0.1, from: 0.2, " +
         where +
         "}\n"
         "simulation: {dt: 1.0e-4, duration: " +
         std::to_string(duration) + ", output_interval: 0.005" + simulation_extra + "}\n";
}

// Every verification case passes; a failure prints the case, its numbers and its conventions.
inline void expect_all_pass(const CaseResults& results) {
  ASSERT_FALSE(results.empty());
  for (const CaseResult& r : results)
    EXPECT_TRUE(r.passed()) << r.name << ": " << r.quantity << " measured " << r.measured << " expected " << r.expected
                            << " error " << r.error() << " > " << r.tolerance << " (" << r.convention << ")";
}

}  // namespace spudsim
