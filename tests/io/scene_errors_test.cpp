// Bad scene files: every kind of error names the file, the line, the key path and what was expected.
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

// Lines 1-9 of every scene below; errors are placed after them.
const std::string kHead =
    "materials:\n"                   // 1
    "  builtin: paper_table4\n"      // 2
    "templates:\n"                   // 3
    "  round:\n"                     // 4
    "    material: potato\n"         // 5
    "    spheres:\n"                 // 6
    "      - [0, 0, 0, 0.01]\n"      // 7
    "      - [0.01, 0, 0, 0.01]\n"   // 8
    "      - [0.02, 0, 0, 0.01]\n";  // 9

const std::string kSimulation =
    "simulation:\n"
    "  dt: 1.0e-5\n"
    "  duration: 0.01\n"
    "  output_interval: 0.005\n";

TEST(SceneErrors, ValidBaseSceneLoads) {
  const std::string path = (temp_dir() / "scene.yaml").string();
  std::ofstream(path) << kHead + kSimulation;
  EXPECT_NO_THROW(load_scene(path));
}

TEST(SceneErrors, UnknownKeyNamesKeyLineAndAllowedKeys) {
  const SceneFailure f = scene_error_of(kHead + kSimulation + "  dtt: 1.0e-5\n");  // line 14
  expect_names(f, 14, "simulation.dtt", "unknown key 'dtt'");
  EXPECT_THAT(f.message, HasSubstr("dt, duration"));
}

TEST(SceneErrors, NegativeImpactSpeedFloorNamesTheKey) {
  const SceneFailure f = scene_error_of(kHead + kSimulation + "  impact_speed_floor: -0.05\n");  // line 14
  expect_names(f, 14, "simulation.impact_speed_floor", "expected a number >= 0, got -0.05");
}

TEST(SceneErrors, UnknownTopLevelSection) {
  const SceneFailure f = scene_error_of(kHead + kSimulation + "partz: []\n");  // line 14
  expect_names(f, 14, "partz", "unknown key 'partz'");
}

TEST(SceneErrors, WrongTypeNamesTheValue) {
  const SceneFailure f =
      scene_error_of(kHead + "simulation:\n  dt: 1.0e-5\n  duration: soon\n  output_interval: 0.005\n");
  expect_names(f, 12, "simulation.duration", "expected a finite number, got 'soon'");
}

TEST(SceneErrors, SequenceWhereANumberBelongs) {
  const SceneFailure f = scene_error_of(kHead + "simulation:\n  dt: [1, 2]\n  duration: 1\n  output_interval: 0.005\n");
  expect_names(f, 11, "simulation.dt", "expected a number, got a sequence");
}

TEST(SceneErrors, MissingKeyNamesTheMap) {
  const SceneFailure f = scene_error_of(kHead + "simulation:\n  duration: 0.01\n  output_interval: 0.005\n");
  expect_names(f, 11, "simulation.dt", "missing required key 'dt'");
}

TEST(SceneErrors, MissingMeshFileNamesTheResolvedPath) {
  const SceneFailure f = scene_error_of(kHead +
                                        "parts:\n"                             // 10
                                        "  - name: hopper\n"                   // 11
                                        "    material: steel\n"                // 12
                                        "    mesh: {file: nope/hopper.stl}\n"  // 13
                                        + kSimulation);
  expect_names(f, 13, "parts[0].mesh.file", "mesh file not found");
  EXPECT_THAT(f.message, HasSubstr((std::filesystem::path(f.file).parent_path() / "nope/hopper.stl").string()));
}

TEST(SceneErrors, NegativeRadiusNamesTheSphere) {
  const SceneFailure f = scene_error_of(
      "materials: paper_table4\n"
      "templates:\n"
      "  round:\n"
      "    material: potato\n"
      "    spheres:\n"
      "      - [0, 0, 0, 0.01]\n"
      "      - [0.01, 0, 0, 0.01]\n"
      "      - [0.02, 0, 0, -0.01]\n" +  // line 8
      kSimulation);
  expect_names(f, 8, "templates.round.spheres[2]", "radius r > 0, got r = -0.01");
}

TEST(SceneErrors, SphereWithThreeValues) {
  const SceneFailure f = scene_error_of(
      "materials: paper_table4\ntemplates:\n  round:\n    material: potato\n"
      "    spheres: [[0, 0, 0]]\n" +
      kSimulation);
  expect_names(f, 5, "templates.round.spheres[0]", "expected a list of 4 numbers, got 3 values");
}

TEST(SceneErrors, DensityMustBePositive) {
  const SceneFailure f = scene_error_of(
      "materials:\n"
      "  rubber:\n"
      "    density: 0\n"  // line 3
      "    youngs_modulus: 5.0e6\n"
      "    poisson_ratio: 0.45\n" +
      kSimulation);
  expect_names(f, 3, "materials.rubber.density", "expected a number > 0, got 0");
}

TEST(SceneErrors, TemplateDensityMustBePositive) {
  const SceneFailure f = scene_error_of(
      "materials: paper_table4\ntemplates:\n  round:\n    material: potato\n"
      "    density: -5\n    spheres: [[0, 0, 0, 0.01]]\n" +
      kSimulation);
  expect_names(f, 5, "templates.round.density", "expected a number > 0, got -5");
}

const std::string kInteractionHead =
    "materials:\n"
    "  builtin: paper_table4\n"
    "interactions:\n"
    "  - pair: [potato, steel]\n";  // line 4

TEST(SceneErrors, RestitutionAboveOne) {
  const SceneFailure f = scene_error_of(kInteractionHead +
                                        "    restitution: 1.5\n    static_friction: 0.4\n"
                                        "    rolling_friction: 0.1\n" +
                                        kSimulation);
  expect_names(f, 5, "interactions[0].restitution", "expected a coefficient of restitution in (0, 1], got 1.5");
}

TEST(SceneErrors, RestitutionZero) {
  const SceneFailure f = scene_error_of(kInteractionHead +
                                        "    restitution: 0\n    static_friction: 0.4\n"
                                        "    rolling_friction: 0.1\n" +
                                        kSimulation);
  expect_names(f, 5, "interactions[0].restitution", "in (0, 1], got 0");
}

TEST(SceneErrors, NegativeFriction) {
  const SceneFailure f = scene_error_of(kInteractionHead +
                                        "    restitution: 0.5\n    static_friction: -0.1\n"
                                        "    rolling_friction: 0.1\n" +
                                        kSimulation);
  expect_names(f, 6, "interactions[0].static_friction", "expected a number >= 0, got -0.1");
}

TEST(SceneErrors, NegativeRollingFriction) {
  const SceneFailure f = scene_error_of(kInteractionHead +
                                        "    restitution: 0.5\n    static_friction: 0.1\n"
                                        "    rolling_friction: -1\n" +
                                        kSimulation);
  expect_names(f, 7, "interactions[0].rolling_friction", "expected a number >= 0, got -1");
}

TEST(SceneErrors, NonPositiveDt) {
  const SceneFailure f = scene_error_of(kHead + "simulation:\n  dt: 0\n  duration: 0.01\n  output_interval: 0.005\n");
  expect_names(f, 11, "simulation.dt", "expected a number > 0, got 0");
}

TEST(SceneErrors, DtPastTheRayleighLimit) {
  // Rayleigh time of a 10 mm potato sphere: about 9.1e-4 s; 40 % of it is 3.6e-4 s.
  const SceneFailure f =
      scene_error_of(kHead + "simulation:\n  dt: 5.0e-4\n  duration: 0.01\n  output_interval: 0.005\n");
  expect_names(f, 11, "simulation.dt", "expected dt <= 0.000363");
  EXPECT_THAT(f.message, HasSubstr("Rayleigh time 0.000907"));
}

TEST(SceneErrors, RaisedRayleighFractionAcceptsLargerDt) {
  const std::string path = (temp_dir() / "scene.yaml").string();
  std::ofstream(path) << kHead +
                             "simulation:\n  dt: 5.0e-4\n  duration: 0.01\n  output_interval: 0.005\n"
                             "  max_rayleigh_fraction: 0.6\n";
  EXPECT_NO_THROW(load_scene(path));
}

TEST(SceneErrors, UnknownMaterialListsTheKnownOnes) {
  const SceneFailure f = scene_error_of(
      "materials: paper_table4\ntemplates:\n  round:\n    material: rubber\n"
      "    spheres: [[0, 0, 0, 0.01]]\n" +
      kSimulation);
  expect_names(f, 4, "templates.round.material", "unknown material 'rubber'; expected potato, steel or plastic");
}

TEST(SceneErrors, MissingInteractionPair) {
  const SceneFailure f = scene_error_of(
      "materials:\n  rubber: {density: 1100, youngs_modulus: 5.0e6, poisson_ratio: 0.45}\n"
      "templates:\n  ball:\n    material: rubber\n    spheres: [[0, 0, 0, 0.01]]\n" +
      kSimulation);
  expect_names(f, 5, "templates.ball.material", "no interaction between materials 'rubber' and 'rubber'");
}

TEST(SceneErrors, UnknownChoice) {
  const SceneFailure f = scene_error_of(kHead + kSimulation + "  contact:\n    rolling_model: edm\n");
  expect_names(f, 15, "simulation.contact.rolling_model", "expected edem or liggghts, got 'edm'");
}

TEST(SceneErrors, DuplicateKey) {
  const SceneFailure f = scene_error_of(kHead + kSimulation + "  dt: 2.0e-5\n");
  expect_names(f, 14, "simulation.dt", "duplicate key 'dt'");
}

TEST(SceneErrors, YamlSyntaxErrorHasALine) {
  const SceneFailure f = scene_error_of(kHead + "simulation: {dt: 1.0e-5, duration: [0.01\n");
  EXPECT_THAT(f.message, HasSubstr(f.file));
  EXPECT_THAT(f.message, HasSubstr("line "));
  EXPECT_THAT(f.message, HasSubstr("YAML syntax error"));
}

TEST(SceneErrors, MissingSceneFile) {
  try {
    load_scene("/nonexistent/scene.yaml");
    FAIL() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/scene.yaml: cannot open scene file"));
  }
}

TEST(SceneErrors, ExposesFileLineAndKey) {
  const std::string path = (temp_dir() / "scene.yaml").string();
  std::ofstream(path) << kHead + "simulation:\n  dt: -1\n  duration: 0.01\n  output_interval: 0.005\n";
  try {
    load_scene(path);
    FAIL() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 11);
    EXPECT_EQ(e.key(), "simulation.dt");
  }
}

TEST(SceneErrors, PartWithTwoMeshKinds) {
  const SceneFailure f = scene_error_of(kHead +
                                        "parts:\n  - name: a\n    material: steel\n"
                                        "    mesh: {box: {lo: [0, 0, 0], hi: [1, 1, 1]}, rectangle: {size: [1, 1]}}\n" +
                                        kSimulation);
  expect_names(f, 13, "parts[0].mesh", "expected exactly one of file, box, rectangle or tube");
}

TEST(SceneErrors, FillInsideParticlesPointsToTheFillSection) {
  const SceneFailure f = scene_error_of(kHead + "particles:\n  - fill: {template: round}\n" + kSimulation);
  expect_names(f, 11, "particles[0].fill", "belongs in the top-level `fill:` section");
}

}  // namespace
}  // namespace spudsim
