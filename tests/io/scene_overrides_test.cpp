// --set overrides: dotted paths into the YAML before it is read; unknown paths are errors naming them.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "io/scene.h"
#include "io/scene_error.h"
#include "test_support.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const char* kScene = R"(materials:
  builtin: paper_table4
interactions:
  - {pair: [potato, steel], restitution: 0.7, static_friction: 0.3, rolling_friction: 0.2}
templates:
  round: {material: potato, spheres: [[0, 0, 0, 0.01]]}
simulation:
  dt: 1.0e-5
  duration: 0.01
  output_interval: 0.005
)";

std::string scene_file() {
  const std::string path = (temp_dir() / "scene.yaml").string();
  std::ofstream(path) << kScene;
  return path;
}

std::string error_of(const std::vector<std::string>& overrides) {
  try {
    load_scene(scene_file(), overrides);
  } catch (const SceneError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no SceneError";
  return "";
}

TEST(SceneOverrides, ScalarsInMapsAndLists) {
  const Scene s = load_scene(scene_file(), {"simulation.dt=2e-5", "interactions[0].static_friction=0.1"});
  EXPECT_EQ(s.model.dt, 2e-5);
  const MaterialTable& m = s.model.materials;
  EXPECT_EQ(m.interaction(m.find("potato"), m.find("steel")).static_friction, 0.1);
  EXPECT_EQ(m.interaction(m.find("potato"), m.find("steel")).restitution, 0.7);  // untouched
  ASSERT_EQ(s.overrides.size(), 2u);
  EXPECT_EQ(s.overrides[1], "interactions[0].static_friction=0.1");
}

TEST(SceneOverrides, SequenceValueAndNewOptionalKeys) {
  const Scene s =
      load_scene(scene_file(), {"simulation.gravity=[0, 0, -1.62]", "simulation.contact.rolling_model=liggghts",
                                "templates.round.spheres[0]=[0, 0, 0, 0.02]"});
  EXPECT_EQ(s.model.gravity, Vec3(0, 0, -1.62));
  EXPECT_EQ(s.model.contact.rolling_model, RollingModel::kLiggghtsRelative);
  EXPECT_EQ(s.model.templates[0].spheres[0].radius, 0.02);
}

TEST(SceneOverrides, LaterOverrideWins) {
  const Scene s = load_scene(scene_file(), {"simulation.duration=1", "simulation.duration=2"});
  EXPECT_EQ(s.run.duration, 2.0);
}

TEST(SceneOverrides, UnknownKeyNamesTheOverride) {
  const std::string m = error_of({"simulation.dtt=1e-5"});
  EXPECT_THAT(m, HasSubstr("scene.yaml: --set simulation.dtt=1e-5: simulation.dtt: unknown key 'dtt'"));
}

TEST(SceneOverrides, UnknownSectionNamesTheOverride) {
  const std::string m = error_of({"simulashun.dt=1e-5"});
  EXPECT_THAT(m, HasSubstr("--set simulashun.dt=1e-5"));
  EXPECT_THAT(m, HasSubstr("unknown key 'simulashun'"));
}

TEST(SceneOverrides, IndexPastTheEndOfAList) {
  const std::string m = error_of({"interactions[3].static_friction=0.1"});
  EXPECT_THAT(m, HasSubstr("--set interactions[3].static_friction=0.1: interactions[3]: interactions has 1 entries"));
}

TEST(SceneOverrides, PathThroughAScalar) {
  EXPECT_THAT(error_of({"simulation.dt.value=1"}), HasSubstr("simulation.dt is not a map"));
  EXPECT_THAT(error_of({"simulation[0]=1"}), HasSubstr("simulation is not a list"));
}

TEST(SceneOverrides, BadValueIsCheckedLikeTheFileAndNamesTheOverride) {
  const std::string m = error_of({"simulation.dt=-1"});
  EXPECT_THAT(m, HasSubstr("--set simulation.dt=-1: simulation.dt: expected a number > 0, got -1"));
  EXPECT_THAT(m, Not(HasSubstr("line ")));
}

TEST(SceneOverrides, MalformedOverride) {
  EXPECT_THAT(error_of({"simulation.dt"}), HasSubstr("expected key.path=value"));
  EXPECT_THAT(error_of({"simulation..dt=1"}), HasSubstr("malformed key"));
  EXPECT_THAT(error_of({"interactions[x].restitution=1"}), HasSubstr("expected a list index [N]"));
}

TEST(SceneOverrides, ErrorsElsewhereStillNameTheirLine) {
  // The override is fine; the file's own error keeps its line.
  const std::string path = (temp_dir() / "scene.yaml").string();
  std::ofstream(path) << std::string(kScene) + "  seed: -3\n";  // line 11
  try {
    load_scene(path, {"simulation.dt=2e-5"});
    FAIL() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_THAT(e.what(), HasSubstr("line 11: simulation.seed: expected a whole number >= 0"));
  }
}

}  // namespace
}  // namespace spudsim
