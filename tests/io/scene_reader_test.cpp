// Valid scene files: every section is read into the Model, the initial clumps and the run settings.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/timestep.h"
#include "io/scene.h"
#include "run/simulation.h"
#include "test_support.h"

namespace spudsim {
namespace {

Scene load_text(const std::string& text, const std::vector<std::string>& overrides = {}) {
  const std::string path = (temp_dir() / "scene.yaml").string();
  std::ofstream(path) << text;
  return load_scene(path, overrides);
}

const char* kScene = R"(
materials:
  builtin: paper_table4
  rubber: {density: 1100, youngs_modulus: 6.0e6, poisson_ratio: 0.45}
  steel: {density: 7850, shear_modulus: 8.0e10, poisson_ratio: 0.29}   # replaces the builtin steel
interactions:
  - {pair: [rubber, rubber], restitution: 0.6, static_friction: 0.7, rolling_friction: 0.05}
  - {pair: [rubber, steel], restitution: 0.5, static_friction: 0.6, rolling_friction: 0.04}
  - {pair: [rubber, potato], restitution: 0.5, static_friction: 0.6, rolling_friction: 0.04}
  - {pair: [potato, steel], restitution: 0.7, static_friction: 0.3, rolling_friction: 0.2}
templates:
  pair:
    material: potato
    unit: mm
    spheres: [[-10, 0, 0, 10], [10, 0, 0, 10]]
  ball:
    material: rubber
    density: 1000
    spheres: [[0.5, 0, 0, 0.01]]
parts:
  - name: floor
    material: steel
    mesh: {rectangle: {size: [0.4, 0.2], cells: [4, 2]}}
  - name: pusher
    material: rubber
    mesh: {box: {lo: [0, 0, 0], hi: [0.01, 0.1, 0.05]}}
    pose: {position: [0.1, 0, 0], rotation_deg: {axis: [0, 0, 1], angle: 90}}
    motion: {type: linear, velocity: [0.2, 0, 0]}
  - name: disc
    material: steel
    mesh: {rectangle: {size: [0.1, 0.1]}}
    pose: {position: [0, 0, 0.2]}
    motion: {type: rotating, pivot: [0, 0, 0.2], axis: [0, 0, 2], rate: 3.0}
particles:
  - {template: pair, position: [0, 0, 0.05]}
  - template: pair
    position: [0.1, 0, 0.05]
    rotation_deg: {axis: [0, 0, 1], angle: 90}
    velocity: [1, 2, 3]
    angular_velocity: [0, 0, 4]
  - {template: ball, position: [0, 0, 0.1]}
simulation:
  dt: 2.0e-5
  duration: 0.5
  output_interval: 0.01
  checkpoint_interval: 0.1
  gravity: [0, 0, -9.8]
  seed: 42
  max_rayleigh_fraction: 0.3
  broadphase_margin: 0.001
  contact:
    coulomb_cap: total_tangential
    friction_load: absolute_normal
    clip_attractive_normal: true
    rolling_model: liggghts
)";

TEST(SceneReader, MaterialsExtendAndReplaceTheBuiltinTable) {
  const Scene s = load_text(kScene);
  const MaterialTable& m = s.model.materials;
  ASSERT_EQ(m.size(), 4u);  // potato, steel, plastic, rubber
  EXPECT_EQ(m.material(m.find("potato")).shear_modulus, 1.336e6);
  EXPECT_EQ(m.material(m.find("steel")).density, 7850.0);
  EXPECT_EQ(m.material(m.find("steel")).shear_modulus, 8.0e10);
  const Material& rubber = m.material(m.find("rubber"));
  EXPECT_DOUBLE_EQ(rubber.youngs_modulus(), 6.0e6);
  EXPECT_DOUBLE_EQ(rubber.shear_modulus, 6.0e6 / (2.0 * 1.45));
  // The replaced steel keeps the builtin pairs it does not override (steel-plastic), and user pairs win.
  EXPECT_EQ(m.interaction(m.find("steel"), m.find("plastic")).static_friction, 0.3);
  EXPECT_EQ(m.interaction(m.find("potato"), m.find("steel")).static_friction, 0.3);
  EXPECT_EQ(m.interaction(m.find("potato"), m.find("potato")).static_friction, kPaperPotatoPotatoStaticFriction);
  EXPECT_EQ(m.interaction(m.find("rubber"), m.find("steel")).restitution, 0.5);
}

TEST(SceneReader, TemplatesInFileOrderWithUnitsAndDensity) {
  const Scene s = load_text(kScene);
  ASSERT_EQ(s.model.templates.size(), 2u);
  const ClumpTemplate& pair = s.model.templates[0];
  EXPECT_EQ(pair.name, "pair");
  ASSERT_EQ(pair.spheres.size(), 2u);
  EXPECT_DOUBLE_EQ(pair.spheres[0].radius, 0.01);
  // Two disjoint 10 mm spheres of potato: exact mass.
  EXPECT_NEAR(pair.mass, 1048.0 * 2.0 * 4.0 / 3.0 * M_PI * 1e-6, 1e-12);
  const ClumpTemplate& ball = s.model.templates[1];
  EXPECT_NEAR(ball.mass, 1000.0 * 4.0 / 3.0 * M_PI * 1e-6, 1e-12);  // density overrides rubber's 1100
  EXPECT_EQ(ball.material, s.model.materials.find("rubber"));
}

TEST(SceneReader, PartsMeshesPosesAndMotions) {
  const Scene s = load_text(kScene);
  ASSERT_EQ(s.model.parts.size(), 3u);
  EXPECT_EQ(s.model.parts[0].mesh.triangles.size(), 2u * 4u * 2u);
  EXPECT_EQ(s.meshes[0].source, "rectangle");
  EXPECT_DOUBLE_EQ(s.meshes[0].hi.x(), 0.2);
  EXPECT_DOUBLE_EQ(s.meshes[0].lo.y(), -0.1);
  EXPECT_EQ(s.meshes[1].triangles, 12u);

  const PartMotion& pusher = *s.model.parts[1].motion;
  const Pose p = pusher.pose_at(0.5);
  EXPECT_NEAR(p.position.x(), 0.1 + 0.2 * 0.5, 1e-15);
  EXPECT_NEAR((p.orientation * Vec3::UnitX() - Vec3::UnitY()).norm(), 0.0, 1e-12);  // 90 deg about z
  EXPECT_NEAR(pusher.twist_at(0.0).linear.x(), 0.2, 1e-15);

  const PartMotion& disc = *s.model.parts[2].motion;
  EXPECT_NEAR(disc.twist_at(0.0).angular.z(), 3.0, 1e-15);  // axis normalised, rate in rad/s
  EXPECT_NEAR(disc.pose_at(0.0).position.z(), 0.2, 1e-15);
}

TEST(SceneReader, ParticlesArePlacedByTheirInputFrame) {
  const Scene s = load_text(kScene);
  ASSERT_EQ(s.particles.size(), 3u);
  const ClumpTemplate& pair = s.model.templates[0];
  // Each sphere ends up where position + rotation * (its centre as written) puts it, whatever principal
  // frame make_clump_template chose.
  const Vec3 written[2] = {Vec3(-0.01, 0, 0), Vec3(0.01, 0, 0)};
  const Quat turn(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()));
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR((s.particles[0].pose.to_world(pair.spheres[i].centre) - (Vec3(0, 0, 0.05) + written[i])).norm(), 0.0,
                1e-12);
    EXPECT_NEAR(
        (s.particles[1].pose.to_world(pair.spheres[i].centre) - (Vec3(0.1, 0, 0.05) + turn * written[i])).norm(), 0.0,
        1e-12);
  }
  EXPECT_EQ(s.particles[1].velocity, Vec3(1, 2, 3));
  EXPECT_EQ(s.particles[1].angular_velocity, Vec3(0, 0, 4));
  // The ball's only sphere was written at x = 0.5 m: its centre of mass is there.
  EXPECT_NEAR((s.particles[2].pose.position - Vec3(0.5, 0, 0.1)).norm(), 0.0, 1e-12);
  EXPECT_EQ(s.particles[2].template_id, 1);
}

TEST(SceneReader, SimulationSettings) {
  const Scene s = load_text(kScene);
  EXPECT_EQ(s.model.dt, 2.0e-5);
  EXPECT_EQ(s.model.gravity, Vec3(0, 0, -9.8));
  EXPECT_EQ(s.model.max_rayleigh_fraction, 0.3);
  EXPECT_EQ(s.model.broadphase_margin, 0.001);
  EXPECT_EQ(s.model.contact.coulomb_cap, CoulombCap::kTotalTangential);
  EXPECT_EQ(s.model.contact.friction_load, FrictionLoad::kAbsoluteNormal);
  EXPECT_TRUE(s.model.contact.clip_attractive_normal);
  EXPECT_EQ(s.model.contact.rolling_model, RollingModel::kLiggghtsRelative);
  EXPECT_EQ(s.run.duration, 0.5);
  EXPECT_EQ(s.run.output_interval, 0.01);
  ASSERT_TRUE(s.run.checkpoint_interval.has_value());
  EXPECT_EQ(*s.run.checkpoint_interval, 0.1);
  EXPECT_EQ(s.run.seed, 42u);
  EXPECT_EQ(s.name, "scene");
}

TEST(SceneReader, DefaultsWhenOptionalKeysAreAbsent) {
  const Scene s = load_text("materials: paper_table4\nsimulation: {dt: 1.0e-5, duration: 1, output_interval: 0.1}\n");
  EXPECT_EQ(s.model.gravity, Vec3(0, 0, -9.81));
  EXPECT_EQ(s.model.contact.coulomb_cap, CoulombCap::kTangentialSpring);
  EXPECT_EQ(s.model.contact.rolling_model, RollingModel::kEdemOwnAngularVelocity);
  EXPECT_FALSE(s.run.checkpoint_interval.has_value());
  EXPECT_EQ(s.run.seed, 0u);
  EXPECT_EQ(s.model.materials.size(), 3u);
  EXPECT_TRUE(s.particles.empty());
}

TEST(SceneReader, HashIgnoresRunLengthButNotPhysics) {
  const std::string base = "materials: paper_table4\nsimulation: {dt: 1.0e-5, duration: 1, output_interval: 0.1}\n";
  const std::uint64_t h = load_text(base).hash;
  EXPECT_EQ(load_text(base + "# a comment\n").hash, h);
  EXPECT_EQ(load_text(base, {"simulation.duration=2", "simulation.output_interval=0.5"}).hash, h);
  EXPECT_NE(load_text(base, {"simulation.dt=2.0e-5"}).hash, h);
  EXPECT_NE(load_text(base, {"simulation.seed=3"}).hash, h);
}

std::string source_path(const std::string& relative) { return std::string(SPUDSIM_SOURCE_DIR) + "/" + relative; }

TEST(SceneReader, DefaultSceneLoadsWithoutInitialContacts) {
  const Scene s = load_scene(source_path("scenes/default.yaml"));
  EXPECT_EQ(s.particles.size(), 30u);
  ASSERT_EQ(s.model.templates.size(), 1u);
  EXPECT_EQ(s.model.templates[0].spheres.size(), 10u);
  EXPECT_NEAR(rayleigh_time(s.model.materials, s.model.templates), 1.906e-3, 1e-6);
  // No potato may start inside another or inside a wall: one step later there is no contact yet.
  Simulation sim = Simulation::from_scene(s);
  sim.world().step();
  EXPECT_TRUE(sim.world().contacts().sphere_sphere.empty());
  EXPECT_TRUE(sim.world().contacts().sphere_wall.empty());
}

TEST(SceneReader, ExampleScenesLoad) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(source_path("scenes/examples"))) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW(load_scene(entry.path().string()));
    ++count;
  }
  EXPECT_GE(count, 1);
}

}  // namespace
}  // namespace spudsim
