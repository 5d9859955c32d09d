// Checkpoint files: exact round trip; truncated, corrupt, foreign and future files give clear errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "io/checkpoint.h"
#include "io/hash.h"
#include "io/scene.h"
#include "run/simulation.h"
#include "test_support.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;

const char* kScene = R"(materials: paper_table4
templates:
  pair: {material: potato, unit: mm, spheres: [[-10, 0, 0, 10], [10, 0, 0, 10]]}
parts:
  - {name: floor, material: steel, mesh: {rectangle: {size: [0.2, 0.2]}}}
particles:
  - {template: pair, position: [0, 0, 0.0095], angular_velocity: [0, 0, 3]}
  - {template: pair, position: [0.0, 0.0, 0.029], velocity: [0, 0, -0.3]}
simulation: {dt: 1.0e-5, duration: 0.01, output_interval: 0.002, seed: 5}
)";

// A checkpoint of a real World with a used RNG, plus one history of each kind (whatever contacts the
// world has at that step), so every record type is encoded.
Checkpoint sample(const std::filesystem::path& dir, Scene* scene_out = nullptr) {
  const std::string path = (dir / "pairs.yaml").string();
  std::ofstream(path) << kScene;
  const Scene scene = load_scene(path);
  if (scene_out) *scene_out = scene;
  Simulation sim = Simulation::from_scene(scene);
  for (int i = 0; i < 300; ++i) sim.world().step();
  sim.rng().discard(17);
  Checkpoint c = sim.checkpoint();
  c.history.pairs.push_back(PairHistory{(std::uint64_t(3) << 32) | 17u, Vec3(1e-5, -2e-6, 3.5e-7)});
  c.history.walls.push_back(WallHistory{(std::uint64_t(2) << 32) | 1u, Vec3(0, 0.6, 0.8), Vec3(-4e-6, 1e-9, 0)});
  return c;
}

std::string message_of(const std::string& bytes) {
  try {
    decode_checkpoint(bytes, "/some/checkpoint.bin");
  } catch (const CheckpointError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no CheckpointError";
  return "";
}

TEST(CheckpointFormat, RoundTripIsExact) {
  const Checkpoint c = sample(temp_dir());
  ASSERT_FALSE(c.history.pairs.empty());
  ASSERT_FALSE(c.history.walls.empty());
  const std::string bytes = encode_checkpoint(c);
  const Checkpoint d = decode_checkpoint(bytes, "x");
  EXPECT_EQ(encode_checkpoint(d), bytes);
  EXPECT_EQ(d.step, 300u);
  EXPECT_EQ(d.time, c.time);
  ASSERT_EQ(d.clumps.size(), 2u);
  EXPECT_EQ(d.clumps.angular_momentum[1], c.clumps.angular_momentum[1]);
  EXPECT_EQ(d.clumps.orientation[1].coeffs(), c.clumps.orientation[1].coeffs());
  EXPECT_EQ(d.history.walls.back().normal, c.history.walls.back().normal);
  EXPECT_EQ(d.rng_state, c.rng_state);
}

TEST(CheckpointFormat, FillCountersRoundTrip) {
  Checkpoint c = sample(temp_dir());
  c.fill_counts = {310, 7};
  c.has_fill_counts = true;
  const Checkpoint d = decode_checkpoint(encode_checkpoint(c), "x");
  EXPECT_TRUE(d.has_fill_counts);
  EXPECT_EQ(d.fill_counts, c.fill_counts);
}

// Version 1 files (no fill counters) are still read: rebuild one from a version 2 file by dropping the
// empty counter list, setting the version and recomputing the checksum.
TEST(CheckpointFormat, ReadsVersionOneFiles) {
  Checkpoint c = sample(temp_dir());
  std::string bytes = encode_checkpoint(c);
  const std::size_t header = 8 + 4 + 8 + 8;
  std::string v1 = bytes.substr(0, bytes.size() - 8 - 8);  // drop checksum and the counter count (0)
  v1[8] = 1;
  const std::uint64_t payload = v1.size() - header;
  for (int i = 0; i < 8; ++i) v1[20 + i] = char((payload >> (8 * i)) & 0xff);
  Fnv1a sum;
  sum.bytes(v1.data(), v1.size());
  for (int i = 0; i < 8; ++i) v1.push_back(char((sum.value() >> (8 * i)) & 0xff));
  const Checkpoint d = decode_checkpoint(v1, "old.bin");
  EXPECT_FALSE(d.has_fill_counts);
  EXPECT_EQ(d.clumps.size(), c.clumps.size());
  EXPECT_EQ(d.rng_state, c.rng_state);
}

TEST(CheckpointFormat, LittleEndianHeader) {
  const std::string bytes = encode_checkpoint(sample(temp_dir()));
  EXPECT_EQ(bytes.substr(0, 8), "SPUDCKPT");
  EXPECT_EQ(bytes[8], 2);  // version 2, least significant byte first
  EXPECT_EQ(bytes[9], 0);
}

TEST(CheckpointFormat, TruncatedFile) {
  const std::string bytes = encode_checkpoint(sample(temp_dir()));
  EXPECT_THAT(message_of(bytes.substr(0, bytes.size() - 1)), HasSubstr("/some/checkpoint.bin: truncated or corrupt"));
  EXPECT_THAT(message_of(bytes.substr(0, 20)), HasSubstr("/some/checkpoint.bin: truncated: the header is incomplete"));
  EXPECT_THAT(message_of(bytes.substr(0, 100)), HasSubstr("truncated"));
}

TEST(CheckpointFormat, FlippedByteFailsTheChecksum) {
  std::string bytes = encode_checkpoint(sample(temp_dir()));
  bytes[100] = char(bytes[100] ^ 0x10);
  EXPECT_THAT(message_of(bytes), HasSubstr("/some/checkpoint.bin: corrupt: checksum mismatch"));
}

TEST(CheckpointFormat, NotACheckpoint) {
  EXPECT_THAT(message_of("hello, world, this is text"), HasSubstr("not a spudsim checkpoint"));
  EXPECT_THAT(message_of(""), HasSubstr("not a spudsim checkpoint"));
}

TEST(CheckpointFormat, FutureVersion) {
  std::string bytes = encode_checkpoint(sample(temp_dir()));
  bytes[8] = 3;
  EXPECT_THAT(message_of(bytes), HasSubstr("checkpoint format version 3; this spudsim reads versions 1 to 2"));
}

TEST(CheckpointFormat, MissingFile) {
  try {
    read_checkpoint("/nonexistent/checkpoint.bin");
    FAIL() << "no CheckpointError";
  } catch (const CheckpointError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/checkpoint.bin: cannot open checkpoint"));
  }
}

TEST(CheckpointFormat, WriteReplacesAtomically) {
  const auto dir = temp_dir();
  const Checkpoint c = sample(dir);
  const std::string path = (dir / "checkpoint.bin").string();
  write_checkpoint(path, c);
  write_checkpoint(path, c);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  EXPECT_EQ(encode_checkpoint(read_checkpoint(path)), encode_checkpoint(c));
}

TEST(CheckpointFormat, RestoreChecksTemplatesAndDt) {
  const auto dir = temp_dir();
  Scene scene;
  Checkpoint c = sample(dir, &scene);
  std::mt19937_64 rng;
  {
    Checkpoint bad = c;
    bad.clumps.template_id[0] = 7;
    World world(scene.model);
    try {
      restore_checkpoint(bad, scene.state_hash, world, rng, "ck.bin");
      FAIL() << "no CheckpointError";
    } catch (const CheckpointError& e) {
      EXPECT_THAT(e.what(), HasSubstr("ck.bin: clump 0 has template id 7, the scene has 1 templates"));
    }
  }
  {
    Checkpoint bad = c;
    bad.dt = 2e-5;
    World world(scene.model);
    EXPECT_THROW(restore_checkpoint(bad, scene.state_hash, world, rng, "ck.bin"), CheckpointError);
  }
}

// A forged checkpoint (checksum recomputed by encode_checkpoint) with a NaN in the state ran on before.
TEST(CheckpointFormat, ANonFiniteStateIsRefusedOnRestore) {
  const auto dir = temp_dir();
  Scene scene;
  const Checkpoint c = sample(dir, &scene);
  std::mt19937_64 rng;
  for (int field = 0; field < 3; ++field) {
    Checkpoint bad = c;
    if (field == 0) bad.clumps.position[1].x() = std::nan("");
    if (field == 1) bad.clumps.velocity[1].z() = std::numeric_limits<double>::infinity();
    if (field == 2) bad.clumps.orientation[1].w() = std::nan("");
    const Checkpoint forged = decode_checkpoint(encode_checkpoint(bad), "forged.bin");
    World world(scene.model);
    try {
      restore_checkpoint(forged, scene.state_hash, world, rng, "forged.bin");
      FAIL() << "no CheckpointError for field " << field;
    } catch (const CheckpointError& e) {
      EXPECT_THAT(e.what(), HasSubstr("forged.bin: corrupt: clump 1 (id " + std::to_string(c.clumps.id[1]) +
                                      ") has a non-finite position, orientation or velocity"));
    }
  }
}

TEST(CheckpointFormat, ADeviceIsNotReadForEver) {
  try {
    read_checkpoint("/dev/zero");
    FAIL() << "no CheckpointError";
  } catch (const CheckpointError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/dev/zero: cannot open checkpoint: not a regular file"));
  }
}

}  // namespace
}  // namespace spudsim
