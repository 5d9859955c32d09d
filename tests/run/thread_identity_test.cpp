// The threaded step gives the same bits whatever the number of threads (core/thread_pool.h): the state,
// the contact histories and the device's sensor records after the same steps, with 1, 2 and 3 threads,
// on the paper's device continued from its filled box (moving spoons, walls and clump pairs), and on a
// pile of clumps in a box.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "core/thread_pool.h"
#include "io/checkpoint.h"
#include "io/scene.h"
#include "run/simulation.h"
#include "verify/test_worlds.h"

namespace spudsim {
namespace {

const std::string kScene = std::string(SPUDSIM_SOURCE_DIR) + "/scenes/paper/baseline.yaml";
const std::string kFilled = std::string(SPUDSIM_SOURCE_DIR) + "/tests/data/baseline_filled_1s.bin";

struct DeviceRun {
  std::string checkpoint;      // encode_checkpoint: state, histories, RNG, fill counters
  std::vector<int> stage_one;  // per passage: the seeds in the large spoon after collecting
  std::size_t contacts = 0;    // in the last step, sphere pairs and sphere-wall
};

DeviceRun run_device(int threads, double seconds) {
  const Scene scene = load_scene(kScene, {"simulation.duration=" + std::to_string(1.0 + seconds)});
  Simulation sim = Simulation::from_checkpoint(scene, kFilled);
  sim.world().set_threads(threads);
  EXPECT_EQ(sim.world().threads(), threads);
  const std::uint64_t end = std::uint64_t(std::llround((1.0 + seconds) / scene.model.dt));
  while (sim.world().step_count() < end) sim.step();
  DeviceRun r;
  r.checkpoint = encode_checkpoint(sim.checkpoint());
  for (const PassageRecord& p : sim.sensors()->passages()) r.stage_one.push_back(p.held[0]);
  r.contacts = sim.world().contacts().sphere_sphere.size() + sim.world().contacts().sphere_wall.size();
  return r;
}

TEST(ThreadIdentity, TheDeviceGivesTheSameBytesOnOneTwoAndThreeThreads) {
  const DeviceRun one = run_device(1, 0.25);
  ASSERT_GT(one.contacts, 500u);  // a full bed: the chunks all hold contacts
  for (const int threads : {2, 3}) {
    const DeviceRun many = run_device(threads, 0.25);
    EXPECT_TRUE(many.checkpoint == one.checkpoint) << threads << " threads: the checkpoint bytes differ";
    EXPECT_EQ(many.stage_one, one.stage_one) << threads << " threads";
    EXPECT_EQ(many.contacts, one.contacts) << threads << " threads";
  }
}

TEST(ThreadIdentity, APileInABoxGivesTheSameStateOnEveryThreadCount) {
  std::vector<ParticleState> states;
  for (const int threads : {1, 2, 4}) {
    const auto world = make_tripod_pile(40);
    world->set_threads(threads);
    for (int i = 0; i < 3000; ++i) world->step();
    states.push_back(world->particles());
  }
  for (std::size_t k = 1; k < states.size(); ++k)
    for (std::size_t c = 0; c < states[0].size(); ++c) {
      ASSERT_EQ(states[k].position[c], states[0].position[c]) << "clump " << c;
      ASSERT_EQ(states[k].orientation[c].coeffs(), states[0].orientation[c].coeffs()) << "clump " << c;
      ASSERT_EQ(states[k].angular_momentum[c], states[0].angular_momentum[c]) << "clump " << c;
    }
}

TEST(ThreadPool, ChunksCoverTheRangeInOrderAndAnErrorComesBack) {
  ThreadPool pool(3);
  EXPECT_EQ(pool.size(), 3);
  std::vector<int> owner(10, -1);
  pool.for_chunks(owner.size(), [&](std::size_t begin, std::size_t end, int chunk) {
    EXPECT_EQ(begin, ThreadPool::chunk_begin(10, chunk, 3));
    for (std::size_t i = begin; i < end; ++i) owner[i] = chunk;
  });
  EXPECT_EQ(owner, (std::vector<int>{0, 0, 0, 1, 1, 1, 2, 2, 2, 2}));
  std::atomic<int> calls{0};
  pool.for_chunks(0, [&](std::size_t begin, std::size_t end, int) {  // empty chunks are called too
    EXPECT_EQ(begin, end);
    ++calls;
  });
  EXPECT_EQ(calls.load(), 3);
  EXPECT_THROW(pool.for_chunks(9,
                               [](std::size_t, std::size_t, int chunk) {
                                 if (chunk == 2) throw std::runtime_error("chunk 2");
                               }),
               std::runtime_error);
  EXPECT_THROW(ThreadPool(0), std::invalid_argument);
}

}  // namespace
}  // namespace spudsim
