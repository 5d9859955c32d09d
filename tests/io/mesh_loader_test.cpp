// Mesh files through assimp: vertex counts after joining, unit conversion, bounding boxes, and errors.
#include "io/mesh_loader.h"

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

// A tetrahedron with corners (0,0,0), (10,0,0), (0,20,0), (0,0,30) mm: 4 faces, 12 corners in the file.
const char* kTetraStl = R"(solid tetra
facet normal 0 0 -1
 outer loop
  vertex 0 0 0
  vertex 0 20 0
  vertex 10 0 0
 endloop
endfacet
facet normal 0 -1 0
 outer loop
  vertex 0 0 0
  vertex 10 0 0
  vertex 0 0 30
 endloop
endfacet
facet normal -1 0 0
 outer loop
  vertex 0 0 0
  vertex 0 0 30
  vertex 0 20 0
 endloop
endfacet
facet normal 0.86 0.43 0.29
 outer loop
  vertex 10 0 0
  vertex 0 20 0
  vertex 0 0 30
 endloop
endfacet
endsolid tetra
)";

// A 40 x 20 mm rectangle as one quad, at z = 5 mm.
const char* kQuadObj = "v -20 -10 5\nv 20 -10 5\nv 20 10 5\nv -20 10 5\nf 1 2 3 4\n";

void expect_vec(const Vec3& a, const Vec3& b) { EXPECT_NEAR((a - b).norm(), 0.0, 1e-9) << a.transpose(); }

TEST(MeshLoader, AsciiStlInMillimetres) {
  const LoadedMesh m = load_mesh(write_file(temp_dir(), "tetra.stl", kTetraStl), 1e-3);
  EXPECT_EQ(m.mesh.triangles.size(), 4u);
  EXPECT_EQ(m.mesh.vertices.size(), 4u);  // corners joined by position, despite per-face normals
  expect_vec(m.bounds.lo, Vec3(0, 0, 0));
  expect_vec(m.bounds.hi, Vec3(0.010, 0.020, 0.030));
}

TEST(MeshLoader, ObjQuadIsTriangulated) {
  const LoadedMesh m = load_mesh(write_file(temp_dir(), "quad.obj", kQuadObj), 1e-3);
  EXPECT_EQ(m.mesh.triangles.size(), 2u);
  EXPECT_EQ(m.mesh.vertices.size(), 4u);
  expect_vec(m.bounds.lo, Vec3(-0.020, -0.010, 0.005));
  expect_vec(m.bounds.hi, Vec3(0.020, 0.010, 0.005));
}

TEST(MeshLoader, ShippedChuteObj) {
  const LoadedMesh m = load_mesh(std::string(SPUDSIM_SOURCE_DIR) + "/tests/data/chute_mm.obj", 1e-3);
  EXPECT_EQ(m.mesh.triangles.size(), 4u);
  EXPECT_EQ(m.mesh.vertices.size(), 6u);
  expect_vec(m.bounds.hi, Vec3(0.1, 0.05, 0.0));
}

// Corrupt inputs whose rejection does not leak: assimp 5.2's STL reader leaks its half-built mesh when a
// recognised STL is cut short, which the LeakSanitizer job (run_tests.sh) would report, so truncated STLs
// are not used here. spudsim's behaviour is the same for them (MeshError), as any assimp failure.
TEST(MeshLoader, CorruptFilesAreErrors) {
  const auto dir = temp_dir();
  EXPECT_THROW(load_mesh(write_file(dir, "garbage.stl", "this is not a mesh at all"), 1.0), MeshError);
  EXPECT_THROW(load_mesh(write_file(dir, "bad_index.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n"), 1.0), MeshError);
  EXPECT_THROW(load_mesh(write_file(dir, "empty.obj", "# nothing here\n"), 1.0), MeshError);
  try {
    load_mesh(write_file(dir, "garbage.ply", "ply\nformat nonsense\n"), 1.0);
    FAIL() << "no MeshError";
  } catch (const MeshError& e) {
    EXPECT_THAT(e.what(), HasSubstr("mesh file " + (dir / "garbage.ply").string() +
                                    ": its PLY header is malformed at line 2 ('format nonsense'): expected 'format "
                                    "ascii|binary_little_endian|binary_big_endian 1.0'"));
  }
}

TEST(MeshLoader, MissingFile) {
  try {
    load_mesh("/nonexistent/part.stl", 1.0);
    FAIL() << "no MeshError";
  } catch (const MeshError& e) {
    EXPECT_THAT(e.what(), HasSubstr("mesh file not found: /nonexistent/part.stl"));
  }
}

const std::string kSceneHead =
    "materials: paper_table4\n"
    "parts:\n"
    "  - name: wedge\n"
    "    material: steel\n";
const std::string kSceneTail = "simulation: {dt: 1.0e-5, duration: 0.01, output_interval: 0.005}\n";

TEST(MeshLoader, SceneAppliesUnitAndScaleAndReportsTheBox) {
  const auto dir = temp_dir();
  write_file(dir, "tetra.stl", kTetraStl);
  const std::string scene =
      write_file(dir, "scene.yaml", kSceneHead + "    mesh: {file: tetra.stl, unit: cm, scale: 2}\n" + kSceneTail);
  const Scene s = load_scene(scene);
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.meshes[0].vertices, 4u);
  EXPECT_EQ(s.meshes[0].triangles, 4u);
  EXPECT_EQ(s.meshes[0].source, (dir / "tetra.stl").string());
  expect_vec(s.meshes[0].hi, Vec3(0.2, 0.4, 0.6));  // 10 cm * 2 = 0.2 m
}

TEST(MeshLoader, CorruptMeshInASceneNamesSceneLineKeyAndMesh) {
  const auto dir = temp_dir();
  write_file(dir, "bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 x\n");
  const std::string scene =
      write_file(dir, "scene.yaml", kSceneHead + "    mesh: {file: bad.obj, unit: mm}\n" + kSceneTail);
  try {
    load_scene(scene);
    FAIL() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_THAT(e.what(), HasSubstr(scene + ": line 5: parts[0].mesh.file: "));
    EXPECT_THAT(e.what(), HasSubstr((dir / "bad.obj").string()));
  }
}

}  // namespace
}  // namespace spudsim
