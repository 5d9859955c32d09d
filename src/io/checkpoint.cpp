#include "io/checkpoint.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "io/binary_io.h"
#include "io/bounded_read.h"
#include "io/hash.h"

namespace spudsim {

namespace {

constexpr char kMagic[8] = {'S', 'P', 'U', 'D', 'C', 'K', 'P', 'T'};
constexpr std::uint32_t kFormatVersion = 2;  // 2 added the fill counters (sinks made ids insufficient)
constexpr std::size_t kHeaderBytes = 8 + 4 + 8 + 8;
constexpr std::size_t kClumpBytes = 4 + 8 + 8 * (3 + 4 + 3 + 3 + 3);
constexpr std::size_t kPairBytes = 8 + 8 * 3;
constexpr std::size_t kWallBytes = 8 + 8 * 6;

std::uint64_t checksum(const std::string& bytes, std::size_t size) {
  Fnv1a h;
  h.bytes(bytes.data(), size);
  return h.value();
}

// One value of a saved clump field, in the file's encoding of its type.
void put(ByteWriter& out, int v) { out.i32(v); }
void put(ByteWriter& out, std::uint64_t v) { out.u64(v); }
void put(ByteWriter& out, double v) { out.f64(v); }
void put(ByteWriter& out, const Vec3& v) { out.vec3(v); }
void put(ByteWriter& out, const Quat& q) { out.quat(q); }
void get(ByteReader& in, const char* what, int& v) { v = in.i32(what); }
void get(ByteReader& in, const char* what, std::uint64_t& v) { v = in.u64(what); }
void get(ByteReader& in, const char* what, double& v) { v = in.f64(what); }
void get(ByteReader& in, const char* what, Vec3& v) { v = in.vec3(what); }
void get(ByteReader& in, const char* what, Quat& q) { q = in.quat(what); }

// "clump angular momentum": what a truncated file's message says it was reading.
std::string field_what(const ClumpField& f) {
  std::string s = std::string("clump ") + f.name;
  std::replace(s.begin(), s.end(), '_', ' ');
  return s;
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
  for_each_clump_field([&](const ClumpField& f, auto member) {
    if (f.saved) c.clumps.*member = p.*member;
  });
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
  for (std::size_t i = 0; i < c.clumps.size(); ++i)  // clump by clump, the saved fields in list order
    for_each_clump_field([&](const ClumpField& f, auto member) {
      if (f.saved) put(payload, (c.clumps.*member)[i]);
    });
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
    const std::size_t clumps = std::size_t(in.count("clump count", kClumpBytes));
    for_each_clump_field([&](const ClumpField& f, auto member) {
      if (f.saved) (c.clumps.*member).resize(clumps);
    });
    for (std::size_t i = 0; i < clumps; ++i)
      for_each_clump_field([&](const ClumpField& f, auto member) {
        if (f.saved) get(in, field_what(f).c_str(), (c.clumps.*member)[i]);
      });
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
      throw CheckpointError(source + ": corrupt: " + std::to_string(in.remaining()) +
                            " unexpected bytes after the state");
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
  // 8 GiB: some 10^7 potatoes with their contact history, far past what one machine simulates.
  std::string why;
  const std::optional<std::string> bytes = read_file_bounded(path, std::uintmax_t(8) << 30, why);
  if (!bytes) throw CheckpointError(path + ": cannot open checkpoint: " + why);
  return decode_checkpoint(*bytes, path);
}

void restore_checkpoint(const Checkpoint& c, std::uint64_t scene_hash, World& world, std::mt19937_64& rng,
                        const std::string& source) {
  if (c.scene_hash != scene_hash)
    throw CheckpointError(source + ": written by a different scene (scene hash " + hex(c.scene_hash) + ", this scene " +
                          hex(scene_hash) +
                          "); only materials, interactions, contact options, "
                          "duration, output settings and the broadphase margin may change");
  if (c.dt != world.model().dt)
    throw CheckpointError(source + ": written with dt = " + std::to_string(c.dt) + " s, the scene has " +
                          std::to_string(world.model().dt) + " s");
  if (world.particles().size() != 0) throw CheckpointError(source + ": restore needs a World without clumps");
  const ParticleState& saved = c.clumps;
  for (std::size_t i = 0; i < saved.size(); ++i) {
    const int template_id = saved.template_id[i];
    if (template_id < 0 || std::size_t(template_id) >= world.model().templates.size())
      throw CheckpointError(source + ": clump " + std::to_string(i) + " has template id " +
                            std::to_string(template_id) + ", the scene has " +
                            std::to_string(world.model().templates.size()) + " templates");
    ClumpInit init;
    init.template_id = template_id;
    init.pose = Pose{saved.position[i], saved.orientation[i]};
    world.add_clump(init);
  }
  // Every saved field exactly as saved (add_clump normalised the orientation once more, gave new ids).
  ParticleState& p = world.mutable_particles();
  for_each_clump_field([&](const ClumpField& f, auto member) {
    if (f.saved) p.*member = saved.*member;
  });
  for (std::size_t i = 0; i < saved.size(); ++i) {
    const bool finite = saved.position[i].allFinite() && saved.orientation[i].coeffs().allFinite() &&
                        saved.velocity[i].allFinite() && saved.angular_momentum[i].allFinite() &&
                        saved.angular_velocity[i].allFinite();
    if (!finite)
      throw CheckpointError(source + ": corrupt: clump " + std::to_string(i) + " (id " + std::to_string(saved.id[i]) +
                            ") has a non-finite position, orientation or velocity");
  }
  for (std::size_t i = 0; i < saved.size(); ++i)
    if (saved.id[i] >= c.next_id)
      throw CheckpointError(source + ": corrupt: clump " + std::to_string(i) + " has id " +
                            std::to_string(saved.id[i]) + ", not below the next id " + std::to_string(c.next_id));
  world.set_next_id(c.next_id);
  world.mutable_history() = c.history;
  world.set_clock(c.time, c.step);
  std::istringstream s(c.rng_state);
  s >> rng;
  if (!s) throw CheckpointError(source + ": corrupt: the RNG state cannot be read");
}

}  // namespace spudsim
