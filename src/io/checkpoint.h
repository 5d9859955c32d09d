#pragma once
// Checkpoints: the complete dynamic state of a run, so a restart continues bit for bit as if it had never
// stopped (tests/run/checkpoint_restart_test.cpp proves it).
//
// File format (all little endian; doubles as IEEE-754 bit patterns):
//   magic "SPUDCKPT" (8 bytes) | format version u32 (= 2; 1 is still read) | scene hash u64 | payload size u64 |
//   payload | FNV-1a u64 of every byte before it
// payload:
//   time f64 (s) | step u64 | next particle id u64 | dt f64 (s) |
//   clumps u64, each: template id i32, id u64, position 3 f64 (m), orientation 4 f64 (w, x, y, z),
//                     velocity 3 f64 (m/s), angular momentum 3 f64 (kg m^2/s), angular velocity 3 f64 (rad/s) |
//   pair histories u64, each: key u64, displacement 3 f64 (m) |
//   wall histories u64, each: key u64, normal 3 f64, displacement 3 f64 (m) |
//   RNG state (std::mt19937_64 operator<< text): length u64, bytes |
//   (version 2) fill counters u64, each: clumps inserted so far by that `fill:` entry u64
// Force and torque accumulators are not stored: every step recomputes them from the state above.
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/world.h"

namespace spudsim {

// A checkpoint file that is missing, truncated, corrupt, of another format version or of another scene.
// The message names the file and what is wrong.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Checkpoint {
  std::uint64_t scene_hash = 0;  // Scene::state_hash of the scene that wrote it
  double time = 0.0;             // s
  std::uint64_t step = 0;
  std::uint64_t next_id = 0;  // persistent id the next added clump gets
  double dt = 0.0;            // s, a cross-check of the scene
  // The saved fields of every clump (ClumpField::saved, core/particle_state.h); the accumulators are empty.
  ParticleState clumps;
  ContactHistory history;
  std::string rng_state;  // std::mt19937_64 written with operator<<
  // Clumps inserted so far by each `fill:` entry. Version 1 files lack them (has_fill_counts false):
  // they are then derived from the clump ids, which holds only if no clump was ever removed.
  std::vector<std::uint64_t> fill_counts;
  bool has_fill_counts = false;
};

Checkpoint capture_checkpoint(const World& world, const std::mt19937_64& rng, std::uint64_t scene_hash);

std::string encode_checkpoint(const Checkpoint& c);
// `source` names the file in error messages.
Checkpoint decode_checkpoint(const std::string& bytes, const std::string& source);

// Written to `path`.tmp and renamed over `path`, so an interruption while writing never destroys the
// previous checkpoint.
void write_checkpoint(const std::string& path, const Checkpoint& c);
Checkpoint read_checkpoint(const std::string& path);

// Restores `c` into a World built from the same scene with no clumps yet: clumps are added with
// World::add_clump in saved order, then every state field is overwritten (angular momentum included, so
// no rounding through the inertia tensor); the contact history, clock and RNG are replaced. Throws
// CheckpointError naming `source` if the scene hash, dt or template ids do not match.
void restore_checkpoint(const Checkpoint& c, std::uint64_t scene_hash, World& world, std::mt19937_64& rng,
                        const std::string& source);

}  // namespace spudsim
