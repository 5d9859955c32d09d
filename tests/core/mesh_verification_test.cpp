// Mesh-contact verification (src/verify/mesh_cases.cpp) and the merge rule for one contact seen
// through several triangles.
#include <gtest/gtest.h>

#include "test_support.h"
#include "verify/mesh_cases.h"
#include "verify/test_worlds.h"

namespace spudsim {
namespace {

TEST(MeshVerification, AllCasesPass) { expect_all_pass(mesh_contact_cases()); }

TEST(MeshVerification, FinerCupMeshKeepsExactlyTheFourGenuineContacts) {
  for (int n : {1, 3, 10}) {
    const CupRecord r = sphere_in_pyramid_cup(n, 50.0);
    EXPECT_EQ(r.contacts, 4) << n << " subdivisions";
    EXPECT_NEAR(r.support_over_weight, 1.0, 0.005) << n << " subdivisions";
  }
}

}  // namespace
}  // namespace spudsim

namespace spudsim {
namespace {

// Contacts of one sphere of radius r at `centre` with a static part made of `mesh`, after one step.
std::vector<SphereWallContact> wall_contacts(const TriangleMesh& mesh, const Vec3& centre, double r) {
  Model model = single_material_model(TestMaterial{}, 1e-6);
  add_sphere_template(model, r);
  KinematicPart part;
  part.name = "part";
  part.mesh = mesh;
  part.motion = std::make_shared<StaticMotion>(Pose{});
  model.parts.push_back(part);
  World world(std::move(model));
  ClumpInit init;
  init.pose.position = centre;
  world.add_clump(init);
  world.step();
  return world.contacts().sphere_wall;
}

TEST(MeshContacts, TrianglesAreTwoSided) {
  const TriangleMesh plate = make_rectangle_mesh(0.2, 0.2, 3, 3);
  const auto above = wall_contacts(plate, Vec3(0.01, 0.02, 0.019), 0.02);
  const auto below = wall_contacts(plate, Vec3(0.01, 0.02, -0.019), 0.02);
  ASSERT_EQ(above.size(), 1u);
  ASSERT_EQ(below.size(), 1u);
  EXPECT_NEAR(above[0].normal.z(), 1.0, 1e-12);   // pushed up from above ...
  EXPECT_NEAR(below[0].normal.z(), -1.0, 1e-12);  // ... and down from below
  EXPECT_NEAR(above[0].overlap, 0.001, 1e-12);
  EXPECT_NEAR(below[0].overlap, 0.001, 1e-12);
}

TEST(MeshContacts, SphereOverAConvexEdgeOrCornerHasOneContact) {
  const TriangleMesh box = make_box_mesh(Vec3(0, 0, 0), Vec3(0.1, 0.1, 0.1));
  // Over the edge x = 0.1, z = 0.1 (shared by the top and side faces, each of two triangles).
  const auto edge = wall_contacts(box, Vec3(0.1 + 0.01, 0.05, 0.1 + 0.01), 0.0145);
  ASSERT_EQ(edge.size(), 1u);
  EXPECT_NEAR(edge[0].normal.x(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(edge[0].normal.z(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(edge[0].overlap, 0.0145 - 0.01 * std::sqrt(2.0), 1e-12);
  // Over the corner (0.1, 0.1, 0.1), shared by three faces and up to six triangles.
  const auto corner = wall_contacts(box, Vec3(0.11, 0.11, 0.11), 0.018);
  ASSERT_EQ(corner.size(), 1u);
  EXPECT_NEAR(corner[0].overlap, 0.018 - 0.01 * std::sqrt(3.0), 1e-12);
}

TEST(MeshContacts, SphereInAConcaveBoxCornerTouchesEachWall) {
  // Inside the box near its floor corner: floor and two walls are three genuine contacts.
  const TriangleMesh box = make_box_mesh(Vec3(0, 0, 0), Vec3(0.1, 0.1, 0.1));
  const auto inside = wall_contacts(box, Vec3(0.009, 0.009, 0.009), 0.01);
  EXPECT_EQ(inside.size(), 3u);
}

}  // namespace
}  // namespace spudsim
