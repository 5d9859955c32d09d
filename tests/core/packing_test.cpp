// Random packing of clumps (core/packing.h): no overlaps, inside the region, reproducible, bounded.
#include "core/packing.h"
#include "core/part_clearance.h"

#include <gtest/gtest.h>

#include <cmath>

namespace spudsim {
namespace {

// A world with a small two-sphere template (bounding radius about 1 cm) and a 3 cm ball.
Model test_model() {
  Model m;
  const auto potato = m.materials.add(Material::from_youngs("potato", 1048.0, 4.42e6, 0.49));
  m.materials.set_interaction(potato, potato, Interaction{0.79, 0.5, 0.022});
  m.templates.push_back(make_clump_template(
      "pair", {Sphere{Vec3(-0.004, 0, 0), 0.006}, Sphere{Vec3(0.004, 0, 0), 0.005}}, 1048.0, int(potato)));
  m.templates.push_back(make_clump_template("ball", {Sphere{Vec3::Zero(), 0.03}}, 1048.0, int(potato)));
  m.dt = 1e-5;
  return m;
}

PackingRequest box_request(int count) {
  PackingRequest r;
  r.template_id = 0;
  r.count = count;
  r.region_lo = Vec3(-0.2, -0.2, 0.0);
  r.region_hi = Vec3(0.2, 0.2, 0.4);
  r.velocity = Vec3(0, 0, -0.5);
  return r;
}

void expect_disjoint_and_inside(const World& world, const std::vector<ClumpInit>& clumps, const PackingRequest& r) {
  const auto& templates = world.model().templates;
  const double rad = templates[r.template_id].bounding_radius;
  for (std::size_t i = 0; i < clumps.size(); ++i) {
    const Vec3& x = clumps[i].pose.position;
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(x[a] - rad, r.region_lo[a]) << "clump " << i;
      EXPECT_LE(x[a] + rad, r.region_hi[a]) << "clump " << i;
    }
    EXPECT_NEAR(clumps[i].pose.orientation.norm(), 1.0, 1e-12);
    EXPECT_EQ(clumps[i].velocity, r.velocity);
    for (std::size_t j = 0; j < i; ++j)
      ASSERT_GE((x - clumps[j].pose.position).norm(), 2.0 * rad * (1.0 - 1e-12)) << i << " vs " << j;
    const ParticleState& p = world.particles();
    for (std::size_t k = 0; k < p.size(); ++k)
      ASSERT_GE((x - p.position[k]).norm(), (rad + templates[p.template_id[k]].bounding_radius) * (1.0 - 1e-12))
          << "clump " << i << " vs existing " << k;
  }
}

TEST(RandomPacking, NoOverlapsAllInsideCountRespected) {
  World world(test_model());
  const PackingRequest r = box_request(1500);
  std::mt19937_64 rng(7);
  const auto clumps = random_packing(world, r, rng);
  EXPECT_EQ(clumps.size(), 1500u);  // a volume fraction of about 10 %: all fit
  expect_disjoint_and_inside(world, clumps, r);
}

TEST(RandomPacking, SaturatesBelowCountWithoutOverlaps) {
  World world(test_model());
  PackingRequest r = box_request(100000);
  r.region_hi.z() = 0.1;  // room for about 3800 bounding spheres at 100 %, about 1400 at saturation
  r.max_attempts = 200000;
  std::mt19937_64 rng(3);
  const auto clumps = random_packing(world, r, rng);
  EXPECT_LT(clumps.size(), 100000u);
  EXPECT_GT(clumps.size(), 1000u);
  expect_disjoint_and_inside(world, clumps, r);
}

TEST(RandomPacking, AvoidsClumpsAlreadyInTheWorld) {
  World world(test_model());
  std::mt19937_64 rng(11);
  PackingRequest big = box_request(40);
  big.template_id = 1;
  for (const ClumpInit& c : random_packing(world, big, rng)) world.add_clump(c);
  ASSERT_EQ(world.particles().size(), 40u);
  const PackingRequest r = box_request(3000);
  const auto clumps = random_packing(world, r, rng);
  EXPECT_GT(clumps.size(), 500u);
  expect_disjoint_and_inside(world, clumps, r);
}

TEST(RandomPacking, SameSeedSameOutputDifferentSeedDifferent) {
  World world(test_model());
  const PackingRequest r = box_request(300);
  std::mt19937_64 a(42), b(42), c(43);
  const auto pa = random_packing(world, r, a), pb = random_packing(world, r, b), pc = random_packing(world, r, c);
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i) {
    EXPECT_EQ(pa[i].pose.position, pb[i].pose.position);
    EXPECT_EQ(pa[i].pose.orientation.coeffs(), pb[i].pose.orientation.coeffs());
  }
  EXPECT_EQ(a(), b());  // the generators advanced identically
  EXPECT_NE(pa[0].pose.position, pc[0].pose.position);
}

// Golden values: the first clump for seed 1 depends only on mt19937_64 (fully specified by the
// standard) and IEEE arithmetic, so it must be bit-identical on every platform and standard library.
TEST(RandomPacking, GoldenFirstClump) {
  World world(test_model());
  PackingRequest r = box_request(1);
  std::mt19937_64 rng(1);
  const auto clumps = random_packing(world, r, rng);
  ASSERT_EQ(clumps.size(), 1u);
  const double rad = world.model().templates[0].bounding_radius;
  std::mt19937_64 check(1);
  Vec3 expected;
  for (int a = 0; a < 3; ++a) {
    const double lo = r.region_lo[a] + rad, hi = r.region_hi[a] - rad;
    expected[a] = lo + double(check() >> 11) * 0x1.0p-53 * (hi - lo);
  }
  EXPECT_EQ(clumps[0].pose.position, expected);
  // mt19937_64(1)'s first output is 2469588189546311528 (fixed by the engine's definition).
  std::mt19937_64 first(1);
  EXPECT_EQ(first(), 2469588189546311528ull);
  // Marsaglia's rotation uses no trigonometric functions, so its bits are fixed too.
  std::mt19937_64 rot(1);
  const Quat q = uniform_random_rotation(rot);
  EXPECT_EQ(q.w(), -0x1.8fa5c310a338p-4);
  EXPECT_EQ(q.x(), -0x1.ea789fea1b29p-1);
  EXPECT_EQ(q.y(), -0x1.78a077323da2p-4);
  EXPECT_EQ(q.z(), 0x1.03c4fc1c4d1ap-2);
}

// World-frame spheres of a packed clump.
std::vector<Sphere> world_spheres(const World& world, const ClumpInit& c) {
  std::vector<Sphere> out;
  for (const Sphere& s : world.model().templates[c.template_id].spheres)
    out.push_back(Sphere{c.pose.to_world(s.centre), s.radius});
  return out;
}

TEST(RandomPacking, OverlapBySpheresIsDenserAndSphereDisjoint) {
  Model m = test_model();
  // An elongated clump (bounding sphere much larger than its spheres), like heap_ms' potato.
  m.templates.push_back(make_clump_template(
      "rod", {Sphere{Vec3(-0.02, 0, 0), 0.008}, Sphere{Vec3(0, 0, 0), 0.008}, Sphere{Vec3(0.02, 0, 0), 0.008}}, 1048.0,
      0));
  World world(m);
  std::mt19937_64 rng(21);
  PackingRequest existing = box_request(60);
  existing.template_id = 1;  // balls already in the world
  for (const ClumpInit& c : random_packing(world, existing, rng)) world.add_clump(c);

  PackingRequest r = box_request(100000);
  r.template_id = 2;
  r.region_hi.z() = 0.15;
  r.max_attempts = 100000;
  std::mt19937_64 rng_a(4), rng_b(4);
  const auto bounding = random_packing(world, r, rng_a);
  r.overlap_by_spheres = true;
  const auto by_spheres = random_packing(world, r, rng_b);
  EXPECT_GT(by_spheres.size(), bounding.size() * 3 / 2);

  const double rad = world.model().templates[2].bounding_radius;
  std::vector<std::vector<Sphere>> placed;
  for (const ClumpInit& c : by_spheres) {
    for (int a = 0; a < 3; ++a) {
      ASSERT_GE(c.pose.position[a] - rad, r.region_lo[a]);
      ASSERT_LE(c.pose.position[a] + rad, r.region_hi[a]);
    }
    placed.push_back(world_spheres(world, c));
  }
  for (std::size_t k = 0; k < world.particles().size(); ++k) {
    ClumpInit e;
    e.template_id = world.particles().template_id[k];
    e.pose = Pose{world.particles().position[k], world.particles().orientation[k]};
    placed.push_back(world_spheres(world, e));  // existing clumps last
  }
  for (std::size_t i = 0; i < by_spheres.size(); ++i)
    for (std::size_t j = i + 1; j < placed.size(); ++j)
      for (const Sphere& si : placed[i])
        for (const Sphere& sj : placed[j])
          ASSERT_GE((si.centre - sj.centre).norm(), (si.radius + sj.radius) * (1.0 - 1e-12)) << i << " vs " << j;
}

TEST(RandomPacking, OverlapBySpheresIsDeterministic) {
  World world(test_model());
  PackingRequest r = box_request(500);
  r.overlap_by_spheres = true;
  std::mt19937_64 a(8), b(8);
  const auto pa = random_packing(world, r, a), pb = random_packing(world, r, b);
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i) {
    EXPECT_EQ(pa[i].pose.position, pb[i].pose.position);
    EXPECT_EQ(pa[i].pose.orientation.coeffs(), pb[i].pose.orientation.coeffs());
  }
}

TEST(RandomPacking, RegionTooSmallReturnsNone) {
  World world(test_model());
  PackingRequest r = box_request(10);
  const double rad = world.model().templates[0].bounding_radius;
  r.region_hi = r.region_lo + Vec3(1.0, 1.0, 2.0 * rad * 0.999);  // thinner than one bounding sphere
  std::mt19937_64 rng(5);
  EXPECT_TRUE(random_packing(world, r, rng).empty());
  r.region_hi = r.region_lo;  // empty region
  EXPECT_TRUE(random_packing(world, r, rng).empty());
}

TEST(RandomPacking, ZeroCountAndZeroAttempts) {
  World world(test_model());
  std::mt19937_64 rng(5);
  PackingRequest r = box_request(0);
  EXPECT_TRUE(random_packing(world, r, rng).empty());
  r.count = 10;
  r.max_attempts = 0;
  EXPECT_TRUE(random_packing(world, r, rng).empty());
  r.max_attempts = 3;
  EXPECT_LE(random_packing(world, r, rng).size(), 3u);
}

TEST(RandomPacking, FixedOrientationWhenNotRandom) {
  World world(test_model());
  PackingRequest r = box_request(20);
  r.random_orientation = false;
  std::mt19937_64 rng(5);
  for (const ClumpInit& c : random_packing(world, r, rng))
    EXPECT_EQ(c.pose.orientation.coeffs(), Quat::Identity().coeffs());
}

TEST(RandomPacking, UnknownTemplateThrows) {
  World world(test_model());
  PackingRequest r = box_request(1);
  r.template_id = 5;
  std::mt19937_64 rng(5);
  EXPECT_THROW(random_packing(world, r, rng), std::out_of_range);
}

// Uniform rotations: unit quaternions whose rotated axes average to zero and whose rotated x-axis has
// <x_z^2> = 1/3, as for isotropic directions.
// A plate across the region (z = 0.2, tilted 30 degrees about x), a part the fill must avoid.
Model model_with_plate() {
  Model m = test_model();
  KinematicPart plate;
  plate.name = "plate";
  plate.mesh = make_rectangle_mesh(0.8, 0.8, 6, 6);
  plate.material = 0;
  Pose pose;
  pose.position = Vec3(0, 0, 0.2);
  pose.orientation = Quat(Eigen::AngleAxisd(M_PI / 6, Vec3::UnitX()));
  plate.motion = std::make_shared<StaticMotion>(pose);
  m.parts.push_back(std::move(plate));
  return m;
}

// Distance of a point from the plate's plane.
double plate_distance(const Vec3& x) {
  const Vec3 normal = Quat(Eigen::AngleAxisd(M_PI / 6, Vec3::UnitX())) * Vec3::UnitZ();
  return std::abs((x - Vec3(0, 0, 0.2)).dot(normal));
}

TEST(RandomPacking, ClearOfPartsKeepsEverySphereOffTheirSurfaces) {
  World world(model_with_plate());
  for (const bool by_spheres : {false, true}) {
    PackingRequest r = box_request(800);
    r.overlap_by_spheres = by_spheres;
    std::mt19937_64 rng(11);
    const auto loose = random_packing(world, r, rng);
    r.clear_of_parts = true;
    const auto clear = random_packing(world, r, rng);
    ASSERT_GT(clear.size(), 600u);
    const ClumpTemplate& t = world.model().templates[0];
    int loose_hits = 0;
    for (const ClumpInit& c : loose) loose_hits += plate_distance(c.pose.position) < t.bounding_radius;
    EXPECT_GT(loose_hits, 5) << "without the check, some clumps cut the plate";
    for (const ClumpInit& c : clear) {
      if (!by_spheres) {
        EXPECT_GE(plate_distance(c.pose.position), t.bounding_radius * (1.0 - 1e-12));
        continue;
      }
      for (const Sphere& s : t.spheres) EXPECT_GE(plate_distance(c.pose.to_world(s.centre)), s.radius * (1.0 - 1e-12));
    }
  }
}

// over_parts: a fill region that a tilted floor cuts fills only above the floor (a seed box with a
// sloping floor and a box-shaped region: nothing placed under it, whence it would fall out of the machine).
TEST(RandomPacking, OverPartsPlacesOnlyAboveThePlate) {
  World world(model_with_plate());
  PackingRequest r = box_request(800);
  r.clear_of_parts = true;
  std::mt19937_64 rng(13);
  const auto both_sides = random_packing(world, r, rng);
  r.over_parts = true;
  const auto above = random_packing(world, r, rng);
  const double tan30 = std::tan(M_PI / 6);
  const auto over_plate = [&](const ClumpInit& c) { return c.pose.position.z() > 0.2 + c.pose.position.y() * tan30; };
  int under = 0;
  for (const ClumpInit& c : both_sides) under += !over_plate(c);
  EXPECT_GT(under, 50) << "without the check, the region's part under the plate fills too";
  ASSERT_GT(above.size(), 200u);
  for (const ClumpInit& c : above) EXPECT_TRUE(over_plate(c)) << c.pose.position.transpose();
}

TEST(PartClearance, OverATriangleLooksStraightDown) {
  Model m = test_model();
  KinematicPart tri;
  tri.name = "triangle";
  tri.mesh.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0.5), Vec3(0, 1, 0)};  // rises by 0.5 along x
  tri.mesh.triangles = {{0, 1, 2}};
  tri.motion = std::make_shared<StaticMotion>(Pose{});
  m.parts.push_back(std::move(tri));
  World world(std::move(m));
  const PartClearance c(world, Vec3(-1, -1, -1), Vec3(2, 2, 2), 0.1);
  EXPECT_TRUE(c.over_a_triangle(Vec3(0.2, 0.2, 0.11)));   // the face is at z = 0.1 there
  EXPECT_FALSE(c.over_a_triangle(Vec3(0.2, 0.2, 0.09)));  // under it
  EXPECT_FALSE(c.over_a_triangle(Vec3(0.6, 0.6, 1.0)));   // past the hypotenuse: nothing below
  EXPECT_FALSE(c.over_a_triangle(Vec3(-0.1, 0.2, 1.0)));  // beside it
}

TEST(PartClearance, SphereAgainstOneTriangleByFeature) {
  Model m = test_model();
  KinematicPart tri;
  tri.name = "triangle";
  tri.mesh.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  tri.mesh.triangles = {{0, 1, 2}};
  tri.motion = std::make_shared<StaticMotion>(Pose{});
  m.parts.push_back(std::move(tri));
  World world(std::move(m));
  const PartClearance c(world, Vec3(-1, -1, -1), Vec3(2, 2, 1), 0.1);
  EXPECT_EQ(c.triangles(), 1u);
  EXPECT_TRUE(c.overlaps(Vec3(0.2, 0.2, 0.05), 0.06));       // over the face
  EXPECT_FALSE(c.overlaps(Vec3(0.2, 0.2, 0.05), 0.05));      // touching is clear
  EXPECT_TRUE(c.overlaps(Vec3(0.5, -0.03, 0.0), 0.04));      // beyond an edge
  EXPECT_FALSE(c.overlaps(Vec3(-0.03, -0.04, 0.0), 0.049));  // a vertex 0.05 away
  EXPECT_TRUE(c.overlaps(Vec3(-0.03, -0.04, 0.0), 0.051));
  EXPECT_FALSE(c.overlaps(Vec3(0.6, 0.6, 0.0), 0.1));  // past the hypotenuse by 0.2 / sqrt(2)
}

TEST(UniformRandomRotation, IsotropicAndUnit) {
  std::mt19937_64 rng(9);
  const int n = 200000;
  Vec3 mean = Vec3::Zero();
  double z2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const Quat q = uniform_random_rotation(rng);
    ASSERT_NEAR(q.norm(), 1.0, 1e-14);
    const Vec3 v = q * Vec3::UnitX();
    mean += v;
    z2 += v.z() * v.z();
  }
  mean /= n;
  EXPECT_LT(mean.norm(), 0.01);
  EXPECT_NEAR(z2 / n, 1.0 / 3.0, 0.005);
}

TEST(Uniform01, RangeAndMean) {
  std::mt19937_64 rng(2);
  double sum = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double u = uniform01(rng);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / 100000, 0.5, 0.005);
}

}  // namespace
}  // namespace spudsim
