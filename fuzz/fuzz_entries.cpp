#include "fuzz_entries.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "experiments/diagnosis/measurements_file.h"
#include "io/checkpoint.h"
#include "io/hash.h"
#include "io/hdf5_handle.h"
#include "io/mesh_loader.h"
#include "io/results_reader.h"
#include "io/scene.h"
#include "io/scene_error.h"
#include "core/world.h"

#ifndef SPUDSIM_SOURCE_DIR
#error "SPUDSIM_SOURCE_DIR must name the repository (for models/ and the corpus)"
#endif

namespace spudsim::fuzz {

namespace fs = std::filesystem;

namespace {

std::string write_scratch(const fs::path& path, const std::uint8_t* data, std::size_t size) {
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return path.string();
}

// A small scene whose World takes the fuzzed checkpoints: two templates, a floor.
const Scene& checkpoint_scene() {
  static const Scene scene = [] {
    const fs::path path = fs::path(scratch_dir()) / "checkpoint_scene.yaml";
    std::ofstream(path) << "materials: paper_table4\n"
                           "templates:\n"
                           "  pair: {material: potato, unit: mm, spheres: [[-10, 0, 0, 10], [10, 0, 0, 10]]}\n"
                           "  ball: {material: potato, unit: mm, spheres: [[0, 0, 0, 12]]}\n"
                           "parts:\n"
                           "  - {name: floor, material: steel, mesh: {rectangle: {size: [0.2, 0.2]}}}\n"
                           "particles:\n"
                           "  - {template: pair, position: [0, 0, 0.0095]}\n"
                           "  - {template: ball, position: [0.05, 0, 0.02]}\n"
                           "simulation: {dt: 1.0e-5, duration: 0.01, output_interval: 0.002, seed: 5}\n";
    return load_scene(path.string());
  }();
  return scene;
}

}  // namespace

const std::string& scratch_dir() {
  static const std::string dir = [] {
    const fs::path d = fs::temp_directory_path() / ("spudsim_fuzz_" + std::to_string(getpid()));
    fs::create_directories(d / "scenes" / "x");
    std::error_code ec;
    fs::create_directory_symlink(fs::path(SPUDSIM_SOURCE_DIR) / "models", d / "models", ec);
    fs::create_directory_symlink(fs::path(SPUDSIM_SOURCE_DIR) / "tests", d / "tests", ec);
    silence_hdf5_errors();
    std::atexit([] {
      std::error_code ignored;
      fs::remove_all(fs::temp_directory_path() / ("spudsim_fuzz_" + std::to_string(getpid())), ignored);
    });
    return d.string();
  }();
  return dir;
}

void scene_input(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  std::size_t body = 0;
  while (bytes.compare(body, 5, "#set ") == 0 && overrides.size() < 16) {
    const std::size_t end = bytes.find('\n', body);
    overrides.push_back(bytes.substr(body + 5, end == std::string::npos ? std::string::npos : end - body - 5));
    body = end == std::string::npos ? bytes.size() : end + 1;
  }
  const fs::path path = fs::path(scratch_dir()) / "scenes" / "x" / "scene.yaml";
  write_scratch(path, data + body, size - body);
  try {
    load_scene(path.string(), overrides);
  } catch (const SceneError&) {
  }
}

void measurements_input(const std::uint8_t* data, std::size_t size) {
  try {
    parse_measurements(std::string(reinterpret_cast<const char*>(data), size), "measured.yaml");
  } catch (const SceneError&) {
  }
}

void checkpoint_input(const std::uint8_t* data, std::size_t size) {
  const Scene& scene = checkpoint_scene();
  // The checksum in the last 8 bytes is recomputed, so mutations reach the payload's decoder and the
  // restore (a forged file, as a user editing one by hand would make) instead of stopping at the checksum.
  std::string bytes(reinterpret_cast<const char*>(data), size);
  if (bytes.size() >= 8) {
    Fnv1a h;
    h.bytes(bytes.data(), bytes.size() - 8);
    const std::uint64_t sum = h.value();
    for (int b = 0; b < 8; ++b) bytes[bytes.size() - 8 + std::size_t(b)] = char((sum >> (8 * b)) & 0xFF);
  }
  try {
    const Checkpoint c = decode_checkpoint(bytes, "fuzz.bin");
    World world(scene.model);
    std::mt19937_64 rng;
    restore_checkpoint(c, c.scene_hash, world, rng, "fuzz.bin");  // its own hash: reach the state checks
    for (int i = 0; i < 3; ++i) world.step();
  } catch (const CheckpointError&) {
  }
}

void mesh_input(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return;
  static const char* const kExtensions[] = {"obj", "stl", "ply"};
  const fs::path path = fs::path(scratch_dir()) / (std::string("mesh.") + kExtensions[data[0] % 3]);
  write_scratch(path, data + 1, size - 1);
  try {
    load_mesh(path.string(), 1e-3);
  } catch (const MeshError&) {
  }
}

void results_input(const std::uint8_t* data, std::size_t size) {
  const fs::path path = fs::path(scratch_dir()) / "results.h5";
  write_scratch(path, data, size);
  try {
    const ResultsReader r(path.string());
    r.header();
    r.templates();
    r.parts();
    r.sensor_zones();
    for (std::size_t k = 0; k < r.frame_count() && k < 8; ++k) {
      r.frame_time(k);
      r.frame(k);
      r.frame_parts(k);
      r.frame_chain_joints(k);
    }
    if (r.has_device()) {
      r.device_attributes();
      r.passages();
      r.deliveries();
      r.activity();
      r.clearing();
      r.loads();
    }
    if (r.has_impacts()) r.impacts();
  } catch (const Hdf5Error&) {
  }
}

}  // namespace spudsim::fuzz
