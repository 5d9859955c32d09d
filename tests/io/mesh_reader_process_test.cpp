// The process that reads meshes: kept from read to read, replaced after a crash, a kill or a deadline,
// and every failure a MeshError naming the file and why.
#include "io/mesh_reader_process.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <stdexcept>
#include <string>

#include "io/mesh_loader.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;

// Readers that run in the child: each gives a mesh whose one vertex carries the unit it was asked for.
TriangleMesh one_triangle(const std::string&, double metres_per_unit) {
  TriangleMesh m;
  m.vertices = {Vec3(metres_per_unit, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  m.triangles = {{0, 1, 2}};
  return m;
}
TriangleMesh refuses(const std::string& path, double) { throw MeshError("mesh file " + path + ": no, thanks"); }
TriangleMesh crashes(const std::string&, double) {
  ::raise(SIGSEGV);
  return {};
}
TriangleMesh hangs(const std::string&, double) {
  for (;;) ::pause();
}

// The MeshError a read gives, or "no error".
std::string error_reading(const std::string& path, MeshFileReader read, int deadline_seconds = 10) {
  try {
    read_in_child(path, 1.0, read, deadline_seconds);
  } catch (const MeshError& e) {
    return e.what();
  }
  return "no error";
}

TEST(MeshReaderProcess, OneChildReadsOneFileAfterAnother) {
  const TriangleMesh a = read_in_child("a.obj", 0.25, one_triangle, 10);
  const pid_t child = mesh_reader_pid();
  ASSERT_GT(child, 0);
  EXPECT_NE(child, ::getpid());
  const TriangleMesh b = read_in_child("b.obj", 0.5, one_triangle, 10);
  EXPECT_EQ(mesh_reader_pid(), child);  // no fork for the second file
  ASSERT_EQ(a.vertices.size(), 3u);
  ASSERT_EQ(b.triangles.size(), 1u);
  EXPECT_EQ(a.vertices[0].x(), 0.25);
  EXPECT_EQ(b.vertices[0].x(), 0.5);
  EXPECT_EQ(b.triangles[0][2], 2);
}

TEST(MeshReaderProcess, AReaderThatRefusesTheFileGivesItsMessage) {
  EXPECT_EQ(error_reading("bad.ply", refuses), "mesh file bad.ply: no, thanks");
  EXPECT_EQ(read_in_child("good.ply", 2.0, one_triangle, 10).vertices[0].x(), 2.0);  // the child goes on
}

TEST(MeshReaderProcess, ACrashIsAnErrorNamingTheFileAndTheNextReadGetsAFreshChild) {
  read_in_child("warm.obj", 1.0, one_triangle, 10);
  const pid_t before = mesh_reader_pid();
  EXPECT_THAT(error_reading("crash.ply", crashes),
              HasSubstr("mesh file crash.ply: assimp crashed reading it (signal " + std::to_string(SIGSEGV) + ")"));
  EXPECT_EQ(mesh_reader_pid(), -1);  // reaped
  EXPECT_EQ(read_in_child("after.obj", 3.0, one_triangle, 10).vertices[0].x(), 3.0);
  EXPECT_GT(mesh_reader_pid(), 0);
  EXPECT_NE(mesh_reader_pid(), before);
}

TEST(MeshReaderProcess, AChildKilledFromOutsideIsReplacedBeforeTheNextRead) {
  read_in_child("warm.obj", 1.0, one_triangle, 10);
  const pid_t before = mesh_reader_pid();
  ASSERT_EQ(::kill(before, SIGKILL), 0);
  ::usleep(200000);  // let it die
  EXPECT_EQ(read_in_child("next.obj", 4.0, one_triangle, 10).vertices[0].x(), 4.0);
  EXPECT_NE(mesh_reader_pid(), before);
}

TEST(MeshReaderProcess, AReadPastTheDeadlineIsAnErrorAndTheChildIsKilled) {
  EXPECT_EQ(error_reading("slow.stl", hangs, 1), "mesh file slow.stl: assimp did not finish reading it in 1 s");
  EXPECT_EQ(mesh_reader_pid(), -1);
  EXPECT_EQ(read_in_child("quick.stl", 5.0, one_triangle, 10).vertices[0].x(), 5.0);
}

TEST(MeshReaderProcess, NoReaderIsAProgrammingError) {
  EXPECT_THROW(read_in_child("x.obj", 1.0, nullptr, 10), std::invalid_argument);
  EXPECT_THROW(read_in_child("x.obj", 1.0, one_triangle, 0), std::invalid_argument);
}

}  // namespace
}  // namespace spudsim
