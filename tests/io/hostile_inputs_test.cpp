// The inputs that once crashed, hung or ran on with nonsense (tracker issue #20): each is now refused
// with a message that names the file, the key and what was wrong.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/clump_template.h"
#include "experiments/diagnosis/measurements_file.h"
#include "io/mesh_loader.h"
#include "io/scene.h"
#include "io/scene_error.h"
#include "io/yaml_field.h"
#include "test_support.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;

std::string mesh_error_of(const std::string& name, const std::string& bytes) {
  const std::string path = write_file(temp_dir(), name, bytes);
  try {
    load_mesh(path, 1e-3);
  } catch (const MeshError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no MeshError for " << name;
  return "";
}

const std::string kPlyHead =
    "ply\nformat binary_little_endian 1.0\nelement vertex 1000\nproperty float x\nproperty float y\n"
    "property float z\nelement face 10\nproperty list uchar int vertex_indices\nend_header\n";

TEST(HostileInputs, ATruncatedBinaryPlyIsRefusedBeforeAssimpProcessesIt) {
  // The header announces 1000 vertices (12000 bytes) and 10 faces (at least 10 bytes); 37 bytes follow.
  const std::string message = mesh_error_of("truncated.ply", kPlyHead + std::string(37, '\x01'));
  EXPECT_THAT(message, HasSubstr("truncated.ply is truncated: its PLY header announces at least 12010 bytes of "
                                 "data, but 37 bytes follow the header"));
}

TEST(HostileInputs, APlyWithADamagedHeaderThatCrashedAssimpIsRefused) {
  // Found by fuzz_mesh: a binary PLY whose header has a damaged keyword segfaulted inside assimp's own
  // reader. The strict header check refuses it first; assimp also runs in a child process, so a crash
  // that gets past the checks is an error too. The fuzz input's first byte picks the extension (2: .ply).
  const std::string input =
      file_text(std::string(SPUDSIM_SOURCE_DIR) + "/fuzz/regressions/mesh/assimp_ply_reader_segv_on_damaged_header");
  ASSERT_GT(input.size(), 1u);
  EXPECT_THAT(
      mesh_error_of("damaged.ply", input.substr(1)),
      HasSubstr("damaged.ply: its PLY header is malformed at line 8 ('prkperty list uchar int\"vertex_indices'): "
                "expected format, element, property, comment, obj_info or end_header"));
}

TEST(HostileInputs, APlyHeaderWithoutEndHeaderIsRefusedNotReadForEver) {
  // Found by fuzz_mesh: assimp's ASCII PLY reader loops for ever on a header whose end_header is damaged.
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\n\xff\xffd_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  EXPECT_THAT(mesh_error_of("endless.ply", ply),
              HasSubstr("endless.ply: its PLY header is malformed at line 9 ('\xff\xffd_header'): expected format, "
                        "element, property, comment, obj_info or end_header"));
}

TEST(HostileInputs, AFaceIndexPastTheVerticesIsRefused) {
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n";
  EXPECT_THAT(mesh_error_of("index.ply", ply),
              HasSubstr("index.ply, mesh 0: face 0 refers to vertex 7, but the mesh has 3 vertices"));
}

TEST(HostileInputs, NonFiniteAndFarVerticesAreRefused) {
  EXPECT_THAT(mesh_error_of("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"),
              HasSubstr("nan.obj, mesh 0: vertex 1 is not finite (nan, 0.000000, 0.000000)"));
  EXPECT_THAT(mesh_error_of("inf.obj", "v 0 0 0\nv 0 inf 0\nv 0 1 0\nf 1 2 3\n"),
              HasSubstr("inf.obj, mesh 0: vertex 1 is not finite"));
  // 1e308 overflows assimp's float to inf; 1e8 mm is 100 km.
  EXPECT_THAT(mesh_error_of("huge.obj", "v 0 0 0\nv 1e308 0 0\nv 0 1 0\nf 1 2 3\n"),
              HasSubstr("huge.obj, mesh 0: vertex 1 is not finite"));
  EXPECT_THAT(mesh_error_of("far.obj", "v 0 0 0\nv 1e8 0 0\nv 0 1 0\nf 1 2 3\n"),
              HasSubstr("m from the origin (more than 10 km: corrupt, or a wrong unit)"));
}

const std::string kBallScene =
    "materials: {builtin: paper_table4}\n"
    "templates:\n"
    "  potato: {material: potato, unit: mm, spheres: [[0, 0, 0, 30], [20, 0, 0, 25]]}\n"
    "particles:\n"
    "  - {template: potato, position: [0, 0, 0.1]}\n"
    "simulation: {duration: 0.005, dt: 1.0e-6, output_interval: 0.005}\n";

TEST(HostileInputs, AListIndexPastTwoToTheSixtyFourIsAnErrorNotAnAbort) {
  EXPECT_THAT(scene_error_of(kBallScene, {"particles[99999999999999999999].template=x"}).message,
              HasSubstr("--set particles[99999999999999999999].template=x: particles[99999999999999999999]"
                        ".template: list index 99999999999999999999 is out of range"));
}

TEST(HostileInputs, ARectangleOfTenBillionCellsIsRefusedBeforeItIsAllocated) {
  const std::string scene = kBallScene +
                            "parts:\n  - {name: floor, material: steel, mesh: {rectangle: {size: [1, 1], cells: "
                            "[100000, 100000]}}}\n";
  EXPECT_THAT(scene_error_of(scene).message,
              HasSubstr("line 8: parts[0].mesh.rectangle.cells: asks for 10000000000 cells; at most 1000000 (nx * "
                        "ny) are allowed"));
}

TEST(HostileInputs, ATemplateWithATinySphereLoadsWithTheUnionsVolume) {
  // A 1 mm sphere inside a 30 mm one: the dense grid would be 10^10 cells (it hung). The bounded grid gives
  // the two-sphere union's volume (the 1 mm sphere lies inside the 30 mm one) to within 0.5 %.
  const std::vector<Sphere> spheres = {{Vec3(0, 0, 0), 0.030}, {Vec3(0.020, 0, 0), 0.025}, {Vec3(0.010, 0, 0), 0.001}};
  const ClumpTemplate t = make_clump_template("tiny", spheres, 1000.0, 0);
  // Union of two spheres R, r at distance d: V = V_R + V_r - lens, lens by the standard formula.
  const double R = 0.030, r = 0.025, d = 0.020;
  const double lens =
      M_PI * std::pow(R + r - d, 2) * (d * d + 2 * d * r - 3 * r * r + 2 * d * R + 6 * r * R - 3 * R * R) / (12 * d);
  const double exact = 4.0 / 3.0 * M_PI * (R * R * R + r * r * r) - lens;
  EXPECT_NEAR(t.volume / exact, 1.0, 5e-3);
  EXPECT_TRUE(t.principal_inertia.allFinite());
}

TEST(HostileInputs, ATemplateWithAFarSphereLoadsWithTheUnionsVolume) {
  // Two overlapping spheres and one 0.5 m away: the dense grid spanned the whole 0.5 m at r / 24 (10^10
  // cells). The bounded grid visits each sphere's box only: the two-sphere union plus the far sphere.
  const double R = 0.030, r = 0.025, d = 0.020, far = 0.021;
  const std::vector<Sphere> spheres = {{Vec3(0, 0, 0), R}, {Vec3(d, 0, 0), r}, {Vec3(0.5, 0, 0), far}};
  const ClumpTemplate t = make_clump_template("far", spheres, 1000.0, 0);
  const double lens =
      M_PI * std::pow(R + r - d, 2) * (d * d + 2 * d * r - 3 * r * r + 2 * d * R + 6 * r * R - 3 * R * R) / (12 * d);
  const double exact = 4.0 / 3.0 * M_PI * (R * R * R + r * r * r + far * far * far) - lens;
  EXPECT_NEAR(t.volume / exact, 1.0, 5e-3);
  EXPECT_TRUE(t.principal_inertia.allFinite());
}

TEST(HostileInputs, ARenamedSprocketIsAnErrorNotAnAbort) {
  // Found by fuzz_scene: the baseline with sprocket II renamed; the default sensors' stages look for II,
  // and the exception escaped the scene loader (std::terminate).
  const std::string baseline = std::string(SPUDSIM_SOURCE_DIR) + "/scenes/paper/baseline.yaml";
  try {
    load_scene(baseline, {"device.chain.sprockets[2].name=IY", "device.chain.drive=I"});
    FAIL() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_THAT(e.what(), HasSubstr("device.chain: the metering sensors need sprockets named III (bottom), I (top "
                                    "rear) and II (top front): chain: no sprocket named 'II'"));
  }
}

TEST(HostileInputs, AFillOfAMeshTooLargeForItsCellIsRefusedNotRunForMinutes) {
  // Found by fuzz_scene: every_key.yaml's potato mesh scaled by 4.5 at 1.5 mm cells asked for 1.2e7 voxels
  // per size variant and took over a minute to load.
  const std::string every_key = std::string(SPUDSIM_SOURCE_DIR) + "/scenes/examples/every_key.yaml";
  try {
    load_scene(every_key, {"templates.potato_cad.mesh.scale=4.5"});
    FAIL() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("templates.potato_cad.fill: cannot fill the mesh: fill_with_spheres: cell 0.001500 m "
                          "gives "));
    EXPECT_THAT(e.what(), HasSubstr("voxels, more than 2e6: use a larger cell (or check the mesh's unit and scale)"));
  }
}

TEST(HostileInputs, SpheresTwoThousandKilometresApartAreAUnitMistake) {
  // 2^31 mm overflowed the int voxel count: mass 0, NaN inertia, NaN positions from frame 0.
  const std::string scene =
      "materials: {builtin: paper_table4}\n"
      "templates:\n"
      "  potato: {material: potato, unit: mm, spheres: [[0, 0, 0, 30], [20, 0, 0, 25], [2147483648, 0, 0, 20]]}\n"
      "particles:\n  - {template: potato, position: [0, 0, 0.1]}\n"
      "simulation: {duration: 0.005, dt: 1.0e-6, output_interval: 0.005}\n";
  EXPECT_THAT(scene_error_of(scene).message, HasSubstr("line 3: templates.potato: clump template 'potato': its spheres "
                                                       "span 2147483.698000 m, more than 1 km (a unit mistake?"));
}

TEST(HostileInputs, ADeviceNotAFileIsNotReadForEver) {
  try {
    load_scene("/dev/zero");
    FAIL() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/dev/zero: cannot open scene file: not a regular file"));
  }
  try {
    read_measurements("/dev/zero");
    FAIL() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/dev/zero: cannot open the measurements file: not a regular file"));
  }
}

TEST(HostileInputs, AChainSpeedOfTenToTheThreeHundredIsRefused) {
  const std::string baseline = std::string(SPUDSIM_SOURCE_DIR) + "/scenes/paper/baseline.yaml";
  try {
    load_scene(baseline, {"device.chain.speed=1e308"});
    FAIL() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_THAT(e.what(), HasSubstr("device.chain.speed: expected a number in [0.001, 20] (the paper's chains run at "
                                    "0.26-0.64 m/s; past 20 m/s the value is a unit mistake), got 1e308"));
  }
}

TEST(HostileInputs, NamesThatAreNotUtf8AreRefusedAtLoad) {
  try {
    parse_measurements(std::string("conditions:\n  - name: a\xff\xfe\n    runs:\n      - outlet: [1]\n"), "m.yaml");
    FAIL() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_THAT(e.what(), HasSubstr("m.yaml: line 2: conditions[0].name: is not valid UTF-8 text"));
  }
  EXPECT_THAT(scene_error_of(kBallScene + "parts:\n  - {name: \"fl\xc3\", material: steel, mesh: {rectangle: {size: "
                                          "[1, 1]}}}\n")
                  .message,
              HasSubstr("parts[0].name: is not valid UTF-8 text"));
}

TEST(HostileInputs, Utf8CheckAcceptsTextAndRefusesMalformedSequences) {
  EXPECT_TRUE(is_valid_utf8("potato_round"));
  EXPECT_TRUE(is_valid_utf8("Kartoffel \xc3\xa4 \xe2\x82\xac \xf0\x9f\xa5\x94"));  // a, euro sign, potato emoji
  EXPECT_FALSE(is_valid_utf8("\xff"));
  EXPECT_FALSE(is_valid_utf8("\xc3"));              // cut short
  EXPECT_FALSE(is_valid_utf8("\xc0\xaf"));          // overlong '/'
  EXPECT_FALSE(is_valid_utf8("\xed\xa0\x80"));      // a surrogate
  EXPECT_FALSE(is_valid_utf8("\xf4\x90\x80\x80"));  // past U+10FFFF
}

}  // namespace
}  // namespace spudsim
