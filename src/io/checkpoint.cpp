#include "io/checkpoint.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "io/binary_io.h"
#include "io/hash.h"

namespace spudsim {

namespace {

constexpr char kMagic[8] = {'S', 'P', 'U', 'D', 'C', 'K', 'P', 'T'};
constexpr std::uint32_t kFormatVersion = 2;   // 2 added the fill counters (sinks made ids insufficient)
constexpr std::size_t kHeaderBytes = 8 + 4 + 8 + 8;
constexpr std::size_t kClumpBytes = 4 + 8 + 8 * (3 + 4 + 3 + 3 + 3);
constexpr std::size_t kPairBytes = 8 + 8 * 3;
constexpr std::size_t kWallBytes = 8 + 8 * 6;

std::uint64_t checksum(const std::string& bytes, std::size_t size) {
  Fnv1a h;
  h.bytes(bytes.data(), size);
  return h.value();
}

std::string hex(std::uint64_t v) {
  char s[24];
  std::snprintf(s, sizeof s, "%016llx", static_cast<unsigned long long>(v));
  return s;
}

}  // namespace

Checkpoint capture_checkpoint(const World& world, const std::mt19937_64& rng, std::uint64_t scene_hash) {
  Checkpoint c;
  c.scene_hash = scene_hash;
  c.time = world.time();
  c.step = world.step_count();
  c.dt = world.model().dt;
  const ParticleState& p = world.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    c.clumps.push_back(ClumpRecord{p.template_id[i], p.id[i], p.position[i], p.orientation[i], p.velocity[i],
                                   p.angular_momentum[i], p.angular_velocity[i]});
  }
  c.next_id = world.next_id();
  c.history = world.history();
  std::ostringstream s;
  s << rng;
  c.rng_state = s.str();
  return c;
}

std::string encode_checkpoint(const Checkpoint& c) {
  ByteWriter payload;
  payload.f64(c.time);
  payload.u64(c.step);
  payload.u64(c.next_id);
  payload.f64(c.dt);
  payload.u64(c.clumps.size());
  for (const ClumpRecord& r : c.clumps) {
    payload.i32(r.template_id);
    payload.u64(r.id);
    payload.vec3(r.position);
    payload.quat(r.orientation);
    payload.vec3(r.velocity);
    payload.vec3(r.angular_momentum);
    payload.vec3(r.angular_velocity);
  }
  payload.u64(c.history.pairs.size());
  for (const PairHistory& h : c.history.pairs) {
    payload.u64(h.key);
    payload.vec3(h.displacement);
  }
  payload.u64(c.history.walls.size());
  for (const WallHistory& h : c.history.walls) {
    payload.u64(h.key);
    payload.vec3(h.normal);
    payload.vec3(h.displacement);
  }
  payload.text(c.rng_state);
  payload.u64(c.fill_counts.size());
  for (const std::uint64_t n : c.fill_counts) payload.u64(n);

  ByteWriter file;
  file.raw(std::string(kMagic, sizeof kMagic));
  file.u32(kFormatVersion);
  file.u64(c.scene_hash);
  file.u64(payload.bytes().size());
  file.raw(payload.bytes());
  file.u64(checksum(file.bytes(), file.bytes().size()));
  return file.bytes();
}

Checkpoint decode_checkpoint(const std::string& bytes, const std::string& source) {
  if (bytes.size() < sizeof kMagic || bytes.compare(0, sizeof kMagic, kMagic, sizeof kMagic) != 0)
    throw CheckpointError(source + ": not a spudsim checkpoint (no SPUDCKPT header)");
  if (bytes.size() < kHeaderBytes) throw CheckpointError(source + ": truncated: the header is incomplete");
  try {
    ByteReader header(bytes, sizeof kMagic, kHeaderBytes, source);
    const std::uint32_t version = header.u32("format version");
    if (version != kFormatVersion && version != 1)
      throw CheckpointError(source + ": checkpoint format version " + std::to_string(version) +
                            "; this spudsim reads versions 1 to " + std::to_string(kFormatVersion));
    Checkpoint c;
    c.scene_hash = header.u64("scene hash");
    const std::uint64_t payload_size = header.u64("payload size");
    if (bytes.size() - kHeaderBytes < 8 || payload_size != bytes.size() - kHeaderBytes - 8)
      throw CheckpointError(source + ": truncated or corrupt: the header announces " + std::to_string(payload_size) +
                            " payload bytes, the file holds " + std::to_string(bytes.size()) + " bytes in all");
    const std::size_t end = kHeaderBytes + std::size_t(payload_size);
    ByteReader tail(bytes, end, bytes.size(), source);
    if (tail.u64("checksum") != checksum(bytes, end))
      throw CheckpointError(source + ": corrupt: checksum mismatch (the file was altered or damaged)");

    ByteReader in(bytes, kHeaderBytes, end, source);
    c.time = in.f64("time");
    c.step = in.u64("step");
    c.next_id = in.u64("next id");
    c.dt = in.f64("dt");
    c.clumps.resize(std::size_t(in.count("clump count", kClumpBytes)));
    for (ClumpRecord& r : c.clumps) {
      r.template_id = in.i32("clump template id");
      r.id = in.u64("clump id");
      r.position = in.vec3("clump position");
      r.orientation = in.quat("clump orientation");
      r.velocity = in.vec3("clump velocity");
      r.angular_momentum = in.vec3("clump angular momentum");
      r.angular_velocity = in.vec3("clump angular velocity");
    }
    c.history.pairs.resize(std::size_t(in.count("pair history count", kPairBytes)));
    for (PairHistory& h : c.history.pairs) {
      h.key = in.u64("pair history key");
      h.displacement = in.vec3("pair history displacement");
    }
    c.history.walls.resize(std::size_t(in.count("wall history count", kWallBytes)));
    for (WallHistory& h : c.history.walls) {
      h.key = in.u64("wall history key");
      h.normal = in.vec3("wall history normal");
      h.displacement = in.vec3("wall history displacement");
    }
    c.rng_state = in.text("RNG state");
    if (version >= 2) {
      c.fill_counts.resize(std::size_t(in.count("fill counter count", 8)));
      for (std::uint64_t& n : c.fill_counts) n = in.u64("fill counter");
      c.has_fill_counts = true;
    }
    if (in.remaining() != 0)
      throw CheckpointError(source + ": corrupt: " + std::to_string(in.remaining()) + " unexpected bytes after the state");
    return c;
  } catch (const ByteReaderError& e) {
    throw CheckpointError(e.what());
  }
}

void write_checkpoint(const std::string& path, const Checkpoint& c) {
  const std::string bytes = encode_checkpoint(c);
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    out.flush();
    if (!out) throw CheckpointError(tmp + ": cannot write checkpoint");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw CheckpointError(path + ": cannot rename " + tmp + " to it");
}

Checkpoint read_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError(path + ": cannot open checkpoint");
  std::ostringstream s;
  s << in.rdbuf();
  return decode_checkpoint(s.str(), path);
}

void restore_checkpoint(const Checkpoint& c, std::uint64_t scene_hash, World& world, std::mt19937_64& rng,
                        const std::string& source) {
  if (c.scene_hash != scene_hash)
    throw CheckpointError(source + ": written by a different scene (scene hash " + hex(c.scene_hash) +
                          ", this scene " + hex(scene_hash) + "); only materials, interactions, contact options, "
                          "duration, output settings and the broadphase margin may change");
  if (c.dt != world.model().dt)
    throw CheckpointError(source + ": written with dt = " + std::to_string(c.dt) + " s, the scene has " +
                          std::to_string(world.model().dt) + " s");
  if (world.particles().size() != 0) throw CheckpointError(source + ": restore needs a World without clumps");
  for (std::size_t i = 0; i < c.clumps.size(); ++i) {
    const ClumpRecord& r = c.clumps[i];
    if (r.template_id < 0 || std::size_t(r.template_id) >= world.model().templates.size())
      throw CheckpointError(source + ": clump " + std::to_string(i) + " has template id " +
                            std::to_string(r.template_id) + ", the scene has " +
                            std::to_string(world.model().templates.size()) + " templates");
    ClumpInit init;
    init.template_id = r.template_id;
    init.pose = Pose{r.position, r.orientation};
    world.add_clump(init);
  }
  ParticleState& p = world.mutable_particles();
  for (std::size_t i = 0; i < c.clumps.size(); ++i) {
    const ClumpRecord& r = c.clumps[i];
    p.id[i] = r.id;
    p.position[i] = r.position;
    p.orientation[i] = r.orientation;   // exactly as saved: add_clump normalised it once more
    p.velocity[i] = r.velocity;
    p.angular_momentum[i] = r.angular_momentum;
    p.angular_velocity[i] = r.angular_velocity;
  }
  for (std::size_t i = 0; i < c.clumps.size(); ++i)
    if (c.clumps[i].id >= c.next_id)
      throw CheckpointError(source + ": corrupt: clump " + std::to_string(i) + " has id " +
                            std::to_string(c.clumps[i].id) + ", not below the next id " + std::to_string(c.next_id));
  world.set_next_id(c.next_id);
  world.mutable_history() = c.history;
  world.set_clock(c.time, c.step);
  std::istringstream s(c.rng_state);
  s >> rng;
  if (!s) throw CheckpointError(source + ": corrupt: the RNG state cannot be read");
}

}  // namespace spudsim
