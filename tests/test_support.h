#pragma once
// Helpers shared by the tests: a fresh folder per test and files in it, scene-error checks, and the
// verification-case check.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io/scene.h"
#include "io/scene_error.h"
#include "verify/verification_case.h"

namespace spudsim {

// A new, empty folder named after the running test (and the process, so parallel ctest runs differ).
inline std::filesystem::path temp_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = std::filesystem::temp_directory_path() /
                   ("spudsim_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
                    std::to_string(getpid()));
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

// A scene file written from `text` and the SceneError loading it raised.
struct SceneFailure {
  std::string file;      // the scene file written
  std::string message;   // SceneError::what()
};

// Writes `text` as a scene file and returns the SceneError it raises (fails the test if none).
inline SceneFailure scene_error_of(const std::string& text) {
  const std::string path = write_file(temp_dir(), "scene.yaml", text);
  try {
    load_scene(path);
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

// Every verification case passes; a failure prints the case, its numbers and its conventions.
inline void expect_all_pass(const CaseResults& results) {
  ASSERT_FALSE(results.empty());
  for (const CaseResult& r : results)
    EXPECT_TRUE(r.passed()) << r.name << ": " << r.quantity << " measured " << r.measured << " expected "
                            << r.expected << " error " << r.error() << " > " << r.tolerance << " ("
                            << r.convention << ")";
}

}  // namespace spudsim
