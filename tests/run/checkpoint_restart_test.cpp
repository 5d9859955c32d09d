// Restarts are exact: N + M steps straight equal N steps, checkpoint, a new World, restore, M steps, to the
// last bit of every position, orientation, velocity and angular velocity. And runs are deterministic.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "io/checkpoint.h"
#include "io/hdf5_handle.h"
#include "io/scene.h"
#include "run/runner.h"
#include "run/simulation.h"
#include "test_support.h"

namespace spudsim {
namespace {

// Six three-sphere clumps thrown into a closed box part, onto the floor and onto each other, spinning.
// Low restitution lets them come to rest in contact, so from about step 4000 on the World holds lasting
// sphere-sphere and sphere-wall histories (tangential springs and rolling resistance in play).
const char* kScene = R"(materials: paper_table4
interactions:
  - {pair: [potato, potato], restitution: 0.2, static_friction: 0.5, rolling_friction: 0.05}
  - {pair: [potato, steel], restitution: 0.2, static_friction: 0.4, rolling_friction: 0.1}
templates:
  tri:
    material: potato
    unit: mm
    spheres: [[-8, 0, 0, 8], [8, 0, 0, 8], [0, 12, 0, 8]]
parts:
  - name: box
    material: steel
    mesh: {box: {lo: [-0.04, -0.04, 0], hi: [0.04, 0.04, 0.3]}}
particles:
  - {template: tri, position: [0, 0, 0.00799], angular_velocity: [0, 0, 2]}
  - {template: tri, position: [0.003, 0.002, 0.0245], rotation_deg: {axis: [0, 0, 1], angle: 60}, velocity: [0, 0, -0.1]}
  - {template: tri, position: [-0.002, 0.001, 0.042], rotation_deg: {axis: [1, 0, 0], angle: 20}, velocity: [0.05, 0, -0.2], angular_velocity: [0, 3, 0]}
  - {template: tri, position: [0.022, -0.022, 0.008], rotation_deg: {axis: [0, 0, 1], angle: 45}, velocity: [-0.2, 0.2, 0]}
  - {template: tri, position: [-0.022, -0.02, 0.03], rotation_deg: {axis: [1, 1, 0], angle: 20}, velocity: [0.2, 0.1, -0.3]}
  - {template: tri, position: [0.0, -0.018, 0.065], velocity: [0, 0.2, -0.5], angular_velocity: [3, 0, 2]}
simulation:
  dt: 1.0e-5
  duration: 0.06
  output_interval: 0.005
  checkpoint_interval: 0.02
  seed: 11
  # Clumps 0 and 3 start pressed 1.4 mm (18 % of a radius) into each other, which the guard refuses by
  # default (simulation.guard.max_initial_overlap 0.05): this pile was made so and its runs are compared
  # with each other only.
  guard: {max_initial_overlap: 0.2}
)";

std::string scene_file(const std::filesystem::path& dir) {
  const std::string path = (dir / "falling.yaml").string();
  std::ofstream(path) << kScene;
  return path;
}

void run(Simulation& sim, int steps) {
  for (int i = 0; i < steps; ++i) sim.world().step();
}

// Runs the scene in `dir` for `steps` steps and writes its checkpoint there; returns the path.
std::string checkpoint_after(const std::filesystem::path& dir, int steps) {
  const Scene scene = load_scene(scene_file(dir));  // outlives `sim`, which refers to it
  Simulation sim = Simulation::from_scene(scene);
  run(sim, steps);
  const std::string path = (dir / "checkpoint.bin").string();
  sim.write_checkpoint(path);
  return path;
}

template <typename T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

// Every state field, compared bit for bit (EXPECT_EQ on doubles is exact equality too).
void expect_identical(const World& a, const World& b) {
  EXPECT_EQ(a.step_count(), b.step_count());
  EXPECT_TRUE(same_bits(a.time(), b.time()));
  const ParticleState& p = a.particles();
  const ParticleState& q = b.particles();
  ASSERT_EQ(p.size(), q.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    SCOPED_TRACE("clump " + std::to_string(i));
    EXPECT_EQ(p.id[i], q.id[i]);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(p.position[i][k], q.position[i][k]);
      EXPECT_EQ(p.velocity[i][k], q.velocity[i][k]);
      EXPECT_EQ(p.angular_velocity[i][k], q.angular_velocity[i][k]);
      EXPECT_EQ(p.angular_momentum[i][k], q.angular_momentum[i][k]);
    }
    for (int k = 0; k < 4; ++k) EXPECT_EQ(p.orientation[i].coeffs()[k], q.orientation[i].coeffs()[k]);
    EXPECT_TRUE(same_bits(p.position[i], q.position[i]));
    EXPECT_TRUE(same_bits(p.orientation[i], q.orientation[i]));
    EXPECT_TRUE(same_bits(p.velocity[i], q.velocity[i]));
    EXPECT_TRUE(same_bits(p.angular_velocity[i], q.angular_velocity[i]));
  }
  ASSERT_EQ(a.history().pairs.size(), b.history().pairs.size());
  for (std::size_t i = 0; i < a.history().pairs.size(); ++i) {
    EXPECT_EQ(a.history().pairs[i].key, b.history().pairs[i].key);
    EXPECT_TRUE(same_bits(a.history().pairs[i].displacement, b.history().pairs[i].displacement));
  }
  ASSERT_EQ(a.history().walls.size(), b.history().walls.size());
  for (std::size_t i = 0; i < a.history().walls.size(); ++i) {
    EXPECT_EQ(a.history().walls[i].key, b.history().walls[i].key);
    EXPECT_TRUE(same_bits(a.history().walls[i].displacement, b.history().walls[i].displacement));
  }
}

bool any_position_differs(const World& a, const World& b) {
  for (std::size_t i = 0; i < a.particles().size(); ++i)
    if (!same_bits(a.particles().position[i], b.particles().position[i])) return true;
  return false;
}

constexpr int kN = 4000, kM = 2000;

// The straight run a restart is compared with: kN steps, its checkpoint written to `path`, kM more.
Simulation straight_run_through_checkpoint(const Scene& scene, const std::string& path) {
  Simulation straight = Simulation::from_scene(scene);
  run(straight, kN);
  straight.write_checkpoint(path);
  run(straight, kM);
  return straight;
}

TEST(CheckpointRestart, RestartedRunIsBitIdenticalToStraightRun) {
  const auto dir = temp_dir();
  const Scene scene = load_scene(scene_file(dir));
  Simulation straight = Simulation::from_scene(scene);
  run(straight, kN);
  // The checkpoint must carry live contact histories, or this test would prove little.
  ASSERT_FALSE(straight.world().history().pairs.empty());
  ASSERT_FALSE(straight.world().history().walls.empty());
  const std::string path = (dir / "checkpoint.bin").string();
  straight.write_checkpoint(path);
  straight.rng()();  // the run's stream advances; the restored one must too
  run(straight, kM);

  Simulation restarted = Simulation::from_checkpoint(scene, path);
  EXPECT_EQ(restarted.world().step_count(), std::uint64_t(kN));
  restarted.rng()();
  run(restarted, kM);
  expect_identical(straight.world(), restarted.world());
  EXPECT_EQ(straight.rng()(), restarted.rng()());
}

TEST(CheckpointRestart, LosingTheContactHistoryWouldBeDetected) {
  // The comparison above is sensitive: a restart that forgets the tangential history diverges.
  const auto dir = temp_dir();
  const Scene scene = load_scene(scene_file(dir));
  const std::string path = (dir / "checkpoint.bin").string();
  Simulation straight = straight_run_through_checkpoint(scene, path);
  Simulation restarted = Simulation::from_checkpoint(scene, path);
  restarted.world().mutable_history() = ContactHistory{};
  run(restarted, kM);
  EXPECT_TRUE(any_position_differs(straight.world(), restarted.world()));
}

TEST(CheckpointRestart, SameSceneTwiceIsBitIdentical) {
  const auto dir = temp_dir();
  const Scene scene = load_scene(scene_file(dir));
  Simulation a = Simulation::from_scene(scene);
  const Scene scene_b = load_scene(scene_file(dir));
  Simulation b = Simulation::from_scene(scene_b);
  run(a, kN + kM);
  run(b, kN + kM);
  expect_identical(a.world(), b.world());
}

TEST(CheckpointRestart, CheckpointOfADifferentSceneIsRefused) {
  const auto dir = temp_dir();
  const std::string path = checkpoint_after(dir, 10);
  const Scene other = load_scene(scene_file(dir), {"simulation.gravity=[0, 0, -5]"});
  try {
    Simulation::from_checkpoint(other, path);
    FAIL() << "no CheckpointError";
  } catch (const CheckpointError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr(path + ": written by a different scene"));
  }
  // A longer duration is the same scene: a run may be extended.
  const Scene longer = load_scene(scene_file(dir), {"simulation.duration=1"});
  EXPECT_NO_THROW(Simulation::from_checkpoint(longer, path));
}

// The Verlet skin only says how often the candidate lists are rebuilt, not which contacts are found: a
// restart may change it, and the run continues bit for bit as with the skin it was started with.
TEST(CheckpointRestart, ARestartMayChangeTheSkinAndStaysBitIdentical) {
  const auto dir = temp_dir();
  const Scene scene = load_scene(scene_file(dir));
  const std::string path = (dir / "checkpoint.bin").string();
  Simulation straight = straight_run_through_checkpoint(scene, path);
  const Scene wider = load_scene(scene_file(dir), {"simulation.broadphase_margin=0.007"});
  ASSERT_EQ(wider.model.broadphase_margin, 0.007);
  Simulation restarted = Simulation::from_checkpoint(wider, path);
  run(restarted, kM);
  expect_identical(straight.world(), restarted.world());
}

// One filled checkpoint serves every run of a sweep: contact parameters may change, the state is
// restored as saved, and the continued run then follows the new parameters.
TEST(CheckpointRestart, CheckpointServesASweepOfContactParameters) {
  const auto dir = temp_dir();
  const std::string path = checkpoint_after(dir, 10);
  const Scene scene = load_scene(scene_file(dir));
  const Scene sweep = load_scene(scene_file(dir), {"interactions=[{pair: [potato, potato], restitution: 0.5, "
                                                   "static_friction: 0.1, rolling_friction: 0.0}]",
                                                   "simulation.contact.coulomb_cap=total_tangential"});
  EXPECT_NE(sweep.hash, scene.hash);
  EXPECT_EQ(sweep.state_hash, scene.state_hash);
  Simulation same = Simulation::from_checkpoint(scene, path);
  Simulation continued = Simulation::from_checkpoint(sweep, path);
  EXPECT_EQ(continued.world().model().materials.interaction(0, 0).static_friction, 0.1);
  EXPECT_EQ(continued.world().particles().position, same.world().particles().position);
  run(same, 3000);  // the clumps land on each other within these 0.03 s
  run(continued, 3000);
  EXPECT_NE(continued.world().particles().position, same.world().particles().position);
}

// The whole `spudsim run` loop: stopped by the signal flag part way, then restarted from its checkpoint,
// it ends in the same state, with the same frames, as a run that was never stopped.
TEST(CheckpointRestart, StoppedAndRestartedRunEndsLikeAStraightRun) {
  const auto dir = temp_dir();
  const Scene scene = load_scene(scene_file(dir));
  RunOptions straight_options;
  straight_options.out_dir = (dir / "straight").string();
  const RunSummary straight = run_scene(scene, straight_options);
  EXPECT_FALSE(straight.interrupted);
  EXPECT_EQ(straight.last_step, 6000u);
  EXPECT_EQ(straight.frames, 13u);  // t = 0, 0.005, ..., 0.06

  volatile std::sig_atomic_t stop = 0;
  RunOptions options;
  options.out_dir = (dir / "stopped").string();
  options.stop = &stop;
  options.on_step = [&](const RunProgress& p) {
    if (p.world.step_count() == 4321) stop = SIGINT;
  };
  const RunSummary first = run_scene(scene, options);
  EXPECT_TRUE(first.interrupted);
  EXPECT_EQ(first.last_step, 4321u);
  EXPECT_EQ(first.frames, 9u);  // t = 0, 0.005, ..., 0.04
  EXPECT_EQ(read_checkpoint(first.checkpoint_path).step, 4321u);
  EXPECT_FALSE(read_checkpoint(first.checkpoint_path).history.pairs.empty());

  stop = 0;
  options.on_step = nullptr;
  options.restart = first.checkpoint_path;
  const RunSummary second = run_scene(scene, options);
  EXPECT_FALSE(second.interrupted);
  EXPECT_EQ(second.first_step, 4321u);
  EXPECT_EQ(second.frames, 13u);

  const Checkpoint a = read_checkpoint(straight.checkpoint_path);
  const Checkpoint b = read_checkpoint(second.checkpoint_path);
  EXPECT_EQ(encode_checkpoint(a), encode_checkpoint(b));
  silence_hdf5_errors();
  const H5Id fa(H5Fopen(straight.results_path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open");
  const H5Id fb(H5Fopen(second.results_path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open");
  for (const char* frame : {"frames/000002", "frames/000008", "frames/000012"}) {
    const H5Id ga = open_group(fa.get(), frame), gb = open_group(fb.get(), frame);
    EXPECT_EQ(read_doubles(ga.get(), "position"), read_doubles(gb.get(), "position")) << frame;
    EXPECT_EQ(read_doubles(ga.get(), "angular_velocity"), read_doubles(gb.get(), "angular_velocity")) << frame;
  }
}

}  // namespace
}  // namespace spudsim
