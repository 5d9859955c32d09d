// Load-time sanity checks (io/scene_plausibility.h): each likely unit mistake is a warning naming the file,
// line, key and the fix, and --strict makes the warnings an error. Every shipped scene loads without one.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "io/scene.h"
#include "io/scene_plausibility.h"
#include "test_support.h"

namespace spudsim {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

// A potato template given by `template_body`, dropped on a plate (line 6 is the template's).
std::string scene_text(const std::string& template_body, const std::string& parts = "",
                       const std::string& materials = "") {
  return "materials:\n  builtin: paper_table4\n" + materials +
         "templates:\n"
         "  potato:\n" +
         template_body +
         "parts:\n"
         "  - {name: plate, material: steel, mesh: {rectangle: {size: [0.4, 0.4]}}}\n" +
         parts + "simulation: {dt: 1.0e-5, duration: 0.01, output_interval: 0.01}\n";
}

std::string source_path(const std::string& relative) { return std::string(SPUDSIM_SOURCE_DIR) + "/" + relative; }

Scene load_text(const std::string& text) { return load_scene(write_file(temp_dir(), "scene.yaml", text)); }

TEST(ScenePlausibility, APotatoInMillimetresWithoutItsUnitIsNamedWithTheFix) {
  const std::string dir = temp_dir().string();
  const std::string path = write_file(dir, "scene.yaml",
                                      scene_text("    material: potato\n"
                                                 "    spheres: [[-24, 0, 0, 21], [24, 0, 0, 21]]\n"));
  EXPECT_THAT(load_scene(path).warnings,
              ElementsAre(path + ": line 5: templates.potato: this clump is 90 m across; a potato larger than 0.5 m "
                                 "is likely a unit mistake: spheres in mm? (`unit: mm` makes it 90 mm)"));
}

TEST(ScenePlausibility, ATinyPotatoIsNamedAndExplainsTheTimestepItFails) {
  const std::string path = write_file(temp_dir(), "scene.yaml",
                                      scene_text("    material: potato\n    unit: mm\n"
                                                 "    spheres: [[-0.024, 0, 0, 0.021], [0.024, 0, 0, 0.021]]\n"));
  try {
    load_scene(path);
    FAIL() << "expected dt's limit to fail";
  } catch (const SceneError& e) {
    EXPECT_THAT(e.what(), HasSubstr("simulation.dt: expected dt <= "));
    EXPECT_THAT(e.what(), HasSubstr("\nwhich may follow from a likely unit mistake the load found:\n  " + path +
                                    ": line 5: templates.potato: this clump is 0.09 mm across; a potato smaller "
                                    "than 5 mm is likely a unit mistake: spheres in m? (`unit: m` makes it 90 mm)"));
  }
}

TEST(ScenePlausibility, ASizeNoUnitExplainsStillWarns) {
  const Scene s = load_text(scene_text("    material: potato\n    unit: mm\n    spheres: [[0, 0, 0, 2000]]\n"));
  EXPECT_THAT(s.warnings, ElementsAre(HasSubstr("templates.potato: this clump is 4 m across; a potato larger than "
                                                "0.5 m is likely a unit mistake: check the spheres")));
}

TEST(ScenePlausibility, ADensityInGramsPerCubicCentimetreIsNamedWithTheKilogramValue) {
  const std::string dir = temp_dir().string();
  const std::string path = write_file(
      dir, "scene.yaml",
      scene_text("    material: clay\n    spheres: [[0, 0, 0, 0.03]]\n", "",
                 "  clay: {density: 1.048, shear_modulus: 1.0e6, poisson_ratio: 0.3}\n"
                 "interactions:\n"
                 "  - {pair: [clay, clay], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.01}\n"
                 "  - {pair: [clay, steel], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.01}\n"));
  EXPECT_THAT(load_scene(path).warnings,
              ElementsAre(path + ": line 3: materials.clay.density: 1.048 kg/m^3 is outside 100-20000 kg/m^3, "
                                 "likely a unit mistake: g/cm^3 or t/m^3 (1048 kg/m^3 if so)"));
}

TEST(ScenePlausibility, ATemplatesOwnDensityIsCheckedAndAnOverrideIsNamed) {
  const std::string dir = temp_dir().string();
  const std::string path =
      write_file(dir, "scene.yaml", scene_text("    material: potato\n    spheres: [[0, 0, 0, 0.03]]\n"));
  EXPECT_THAT(load_scene(path, {"templates.potato.density=1048000"}).warnings,
              ElementsAre(path + ": --set templates.potato.density=1048000: templates.potato.density: 1048000 "
                                 "kg/m^3 is outside 100-20000 kg/m^3, likely a unit mistake: g/m^3 (1048 kg/m^3 if "
                                 "so)"));
}

TEST(ScenePlausibility, AMeshFileInMillimetresReadAsMetresIsNamedWithTheFix) {
  const std::string dir = temp_dir().string();
  std::filesystem::copy_file(source_path("tests/data/chute_mm.obj"), std::filesystem::path(dir) / "chute_mm.obj");
  const std::string path =
      write_file(dir, "scene.yaml",
                 scene_text("    material: potato\n    spheres: [[0, 0, 0, 0.03]]\n",
                            "  - name: chute\n    material: steel\n    mesh: {file: chute_mm.obj}\n"));
  EXPECT_THAT(load_scene(path).warnings,
              ElementsAre(path + ": line 9: parts[1]: part 'chute' is 200 m across; a part larger than 20 m is likely "
                                 "a unit mistake: a mesh file in mm? (`mesh.unit: mm` makes it 0.2 m)"));
}

TEST(ScenePlausibility, AHugeBoxSaysBoxesAreInMetres) {
  const Scene s = load_text(scene_text("    material: potato\n    spheres: [[0, 0, 0, 0.03]]\n",
                                       "  - {name: wall, material: steel, mesh: {box: {lo: [0, 0, 0], hi: [30, 1, "
                                       "1]}}}\n"));
  EXPECT_THAT(s.warnings, ElementsAre(HasSubstr("parts[1]: part 'wall' is 30 m across; a part larger than 20 m is "
                                                "likely a unit mistake: box, rectangle and tube are in m")));
}

TEST(ScenePlausibility, StrictModeMakesEveryWarningAnErrorThatListsThem) {
  const std::string dir = temp_dir().string();
  const std::string path = write_file(dir, "scene.yaml",
                                      scene_text("    material: potato\n    density: 1.048\n"
                                                 "    spheres: [[-24, 0, 0, 21], [24, 0, 0, 21]]\n"));
  const Scene s = load_scene(path);
  ASSERT_EQ(s.warnings.size(), 2u);
  try {
    refuse_warnings(s);
    FAIL() << "expected a SceneError";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()),
              path + ": --strict: 2 warnings are an error:\n  " + s.warnings[0] + "\n  " + s.warnings[1]);
  }
  EXPECT_NO_THROW(refuse_warnings(load_scene(source_path("scenes/default.yaml"))));
}

TEST(ScenePlausibility, EveryShippedSceneLoadsWithoutAUnitWarning) {
  int count = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(source_path("scenes"))) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    Scene s;
    try {
      s = load_scene(entry.path().string());
    } catch (const SceneError&) {
      continue;  // not a scene: scenes/diagnosis/paper_table5.yaml is a table of conditions
    }
    for (const std::string& w : s.warnings) EXPECT_THAT(w, ::testing::Not(HasSubstr("unit mistake")));
    ++count;
  }
  EXPECT_GE(count, 17);  // 18 files in scenes/, one a diagnosis table
}

}  // namespace
}  // namespace spudsim
