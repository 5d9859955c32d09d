// The Verlet lists of CollisionDetection (and their partial rebuilds and cached triangles) are an
// optimisation only: every step's contacts must equal, bit for bit and in order, those of a detector
// built from scratch at that step (which always rebuilds).
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "core/collision_detection.h"
#include "core/packing.h"
#include "core/world.h"

namespace spudsim {
namespace {

Model pile_model(double paddle_rate = 3.0, Vec3 gravity = Vec3(0, 0, -9.81)) {
  Model m;
  const int potato = int(m.materials.add(Material::from_youngs("potato", 1048.0, 4.42e6, 0.49)));
  const int steel = int(m.materials.add(Material::from_youngs("steel", 7800.0, 2.1e11, 0.3)));
  m.materials.set_interaction(potato, potato, Interaction{0.5, 0.5, 0.02});
  m.materials.set_interaction(potato, steel, Interaction{0.5, 0.4, 0.2});
  m.materials.set_interaction(steel, steel, Interaction{0.5, 0.4, 0.2});
  m.templates.push_back(
      make_clump_template("pair", {Sphere{Vec3(-0.01, 0, 0), 0.012}, Sphere{Vec3(0.01, 0, 0), 0.01}}, 1048.0, potato));
  KinematicPart floor;
  floor.name = "floor";
  floor.mesh = make_rectangle_mesh(0.3, 0.3, 3, 3);
  floor.material = steel;
  floor.motion = std::make_shared<StaticMotion>(Pose{});
  m.parts.push_back(floor);
  KinematicPart paddle;  // a spinning plate that sweeps through the pile: moving-part rebuilds
  paddle.name = "paddle";
  paddle.mesh = make_box_mesh(Vec3(-0.12, -0.005, 0.0), Vec3(0.12, 0.005, 0.05));
  paddle.material = steel;
  paddle.motion = std::make_shared<RotatingMotion>(Pose{}, Vec3::Zero(), Vec3::UnitZ(), paddle_rate);
  m.parts.push_back(paddle);
  m.dt = 2e-5;
  m.gravity = gravity;
  return m;
}

void expect_same(const ContactList& a, const ContactList& b, int step) {
  ASSERT_EQ(a.sphere_sphere.size(), b.sphere_sphere.size()) << "step " << step;
  ASSERT_EQ(a.sphere_wall.size(), b.sphere_wall.size()) << "step " << step;
  for (std::size_t i = 0; i < a.sphere_sphere.size(); ++i) {
    ASSERT_EQ(a.sphere_sphere[i].key(), b.sphere_sphere[i].key()) << "step " << step;
    ASSERT_EQ(std::memcmp(&a.sphere_sphere[i].overlap, &b.sphere_sphere[i].overlap, sizeof(double)), 0);
    ASSERT_EQ(a.sphere_sphere[i].normal, b.sphere_sphere[i].normal);
    ASSERT_EQ(a.sphere_sphere[i].point, b.sphere_sphere[i].point);
  }
  for (std::size_t i = 0; i < a.sphere_wall.size(); ++i) {
    ASSERT_EQ(a.sphere_wall[i].key(), b.sphere_wall[i].key()) << "step " << step;
    ASSERT_EQ(std::memcmp(&a.sphere_wall[i].overlap, &b.sphere_wall[i].overlap, sizeof(double)), 0);
    ASSERT_EQ(a.sphere_wall[i].normal, b.sphere_wall[i].normal);
    ASSERT_EQ(a.sphere_wall[i].point, b.sphere_wall[i].point);
  }
}

// Every `every`th step, the contacts World found at the start of its last step equal those of a fresh
// detector given the same spheres and part poses. Returns the number of contacts compared.
std::size_t compare_with_fresh_detector(World& world, int steps, int every = 10) {
  std::size_t total = 0;
  for (int step = 0; step < steps; ++step) {
    world.step();
    if (step % every != 0) continue;
    // World::contacts() were found from World::spheres() (centres at the start of the step) and the
    // part poses at the time before the step, recomputed here as World computes it.
    CollisionDetection fresh(world.model().broadphase_margin);
    for (const KinematicPart& p : world.model().parts) fresh.add_part(p.mesh);
    for (std::size_t i = 0; i < world.particles().size(); ++i)
      fresh.add_clump(world.model().templates[world.particles().template_id[i]], world.particles().template_id[i]);
    std::vector<PartState> parts_then = world.parts();
    const double t_then = double(world.step_count() - 1) * world.model().dt;
    for (std::size_t i = 0; i < parts_then.size(); ++i)
      parts_then[i].pose = world.model().parts[i].motion->pose_at(t_then);
    ContactList expected;
    fresh.detect(world.particles(), world.spheres(), world.model().templates, parts_then, expected);
    expect_same(world.contacts(), expected, step);
    if (::testing::Test::HasFatalFailure()) return total;
    total += expected.sphere_sphere.size() + expected.sphere_wall.size();
  }
  return total;
}

TEST(CollisionVerlet, FallingPileMatchesFreshDetector) {
  World world(pile_model());
  std::mt19937_64 rng(17);
  PackingRequest r;
  r.count = 150;
  r.region_lo = Vec3(-0.14, -0.14, 0.0);
  r.region_hi = Vec3(0.14, 0.14, 0.25);
  r.velocity = Vec3(0, 0, -1.0);
  for (const ClumpInit& c : random_packing(world, r, rng)) world.add_clump(c);
  EXPECT_GT(compare_with_fresh_detector(world, 3000), 1000u);  // the comparison saw real contacts
}

// A clump at rest without gravity, reached by the spinning paddle: only the part's motion can bring the
// contact, so a list that missed a part-triggered rebuild would miss it.
TEST(CollisionVerlet, MovingPartReachesARestingClump) {
  World world(pile_model(20.0, Vec3::Zero()));
  ClumpInit c;
  c.pose.position = Vec3(0.077, 0.036, 0.025);  // 25 degrees ahead of the paddle arm: hit after ~600 steps
  world.add_clump(c);
  EXPECT_GT(compare_with_fresh_detector(world, 1500, 1), 100u);
}

// A clump shot along a row of resting clumps (no gravity), each 1 mm from the next: inside the skin, so
// their pairs sit in the lists untouched until the shot clump knocks them on. The lists are rebuilt for
// the clumps that move and kept for the rest, and the contacts still equal a fresh detector's.
TEST(CollisionVerlet, AShotClumpRebuildsOnlyTheMovingClumpsPairs) {
  World world(pile_model(0.0, Vec3::Zero()));
  const double length = 0.044, gap = 0.001;  // a "pair" clump spans 44 mm along x
  for (int row = 0; row < 3; ++row)
    for (int k = 0; k < 8; ++k) {
      ClumpInit c;
      c.pose.position = Vec3(-0.1 + k * (length + gap), 0.03 * (row - 1), 0.1);
      world.add_clump(c);
    }
  ClumpInit shot;
  shot.pose.position = Vec3(-0.1 - length - 0.004, 0.0, 0.1);
  shot.velocity = Vec3(3.0, 0, 0);
  world.add_clump(shot);
  EXPECT_GT(compare_with_fresh_detector(world, 1500, 1), 100u);
  const CollisionCounters& n = world.collision_counters();
  EXPECT_GT(n.partial_rebuilds, 10u);
  // Only the shot row moves: on average fewer than a third of the 25 clumps per rebuild.
  EXPECT_LT(double(n.clumps_rebuilt), 25.0 / 3.0 * double(n.partial_rebuilds));
  EXPECT_LE(n.rebuilds, 2u);  // the first step's, and none for the whole bed after
}

}  // namespace
}  // namespace spudsim
