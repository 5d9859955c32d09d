// A linear motion with a time window (a drum lifted once its heap has settled) and the tube mesh, read
// from a scene and checked against hand values.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/kinematic_part.h"
#include "io/scene.h"
#include "test_support.h"

namespace spudsim {
namespace {

TEST(LinearMotionWindow, AtRestThenMovingThenAtRestWhereItGot) {
  Pose start;
  start.position = Vec3(0.1, 0.2, 0.0);
  const LinearMotion m(start, Vec3(0, 0, 0.05), 2.5, 9.5);
  EXPECT_EQ(m.pose_at(0.0).position, start.position);
  EXPECT_EQ(m.pose_at(2.5).position, start.position);
  EXPECT_EQ(m.twist_at(1.0).linear, Vec3::Zero());
  EXPECT_NEAR(m.pose_at(4.5).position.z(), 0.1, 1e-15);
  EXPECT_EQ(m.twist_at(4.5).linear, Vec3(0, 0, 0.05));
  EXPECT_NEAR(m.pose_at(20.0).position.z(), 0.35, 1e-15);
  EXPECT_EQ(m.twist_at(20.0).linear, Vec3::Zero());
  EXPECT_THROW(LinearMotion(start, Vec3::UnitZ(), 2.0, 1.0), std::invalid_argument);
}

TEST(TubeMesh, VerticesOnTheRadiusAndOutwardFaces) {
  const TriangleMesh m = make_tube_mesh(0.11, 0.3, 64);
  EXPECT_EQ(m.vertices.size(), 128u);
  EXPECT_EQ(m.triangles.size(), 128u);
  for (const Vec3& v : m.vertices) {
    EXPECT_NEAR(std::hypot(v.x(), v.y()), 0.11, 1e-15);
    EXPECT_TRUE(v.z() == 0.0 || v.z() == 0.3);
  }
  for (const auto& t : m.triangles) {  // counter-clockwise seen from outside: normals point away from the axis
    const Vec3 a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
    const Vec3 n = (b - a).cross(c - a);
    const Vec3 mid = (a + b + c) / 3.0;
    EXPECT_GT(n.dot(Vec3(mid.x(), mid.y(), 0.0)), 0.0);
  }
  EXPECT_THROW(make_tube_mesh(0.1, 0.3, 2), std::invalid_argument);
}

const std::string kScene =
    "materials: {builtin: paper_table4}\n"                                         // 1
    "parts:\n"                                                                     // 2
    "  - name: drum\n"                                                             // 3
    "    material: steel\n"                                                        // 4
    "    mesh: {tube: {radius: 0.11, height: 0.3, segments: 16}}\n"                // 5
    "    motion: {type: linear, velocity: [0, 0, 0.05], from: 2.5, until: 9.5}\n"  // 6
    "simulation: {dt: 1.0e-4, duration: 1.0, output_interval: 0.5}\n";             // 7

TEST(LinearMotionWindow, ReadFromTheScene) {
  const Scene scene = load_scene(write_file(temp_dir(), "scene.yaml", kScene));
  ASSERT_EQ(scene.model.parts.size(), 1u);
  const KinematicPart& drum = scene.model.parts[0];
  EXPECT_EQ(drum.mesh.vertices.size(), 32u);
  EXPECT_NEAR(drum.motion->pose_at(12.0).position.z(), 0.35, 1e-12);
  EXPECT_EQ(drum.motion->twist_at(1.0).linear, Vec3::Zero());
}

TEST(LinearMotionWindow, BadWindowAndTubeAreNamed) {
  std::string text = kScene;
  text.replace(text.find("from: 2.5, until: 9.5"), 21, "from: 2.5, until: 1.0");
  expect_names(scene_error_of(text), 6, "parts[0].motion.until", "expected until >= from");
  text = kScene;
  text.replace(text.find("segments: 16"), 12, "segments: 2");
  expect_names(scene_error_of(text), 5, "parts[0].mesh.tube.segments", "expected a whole number in [3, 4096], got 2");
  text = kScene;
  text.replace(text.find("radius: 0.11"), 12, "radius: -0.1");
  expect_names(scene_error_of(text), 5, "parts[0].mesh.tube.radius", "-0.1");
}

}  // namespace
}  // namespace spudsim
