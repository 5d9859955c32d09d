// load_scene: reads the file, applies --set overrides, checks the top level and calls the section
// readers (scene_*.cpp) in dependency order, then hashes the result.
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/bounded_read.h"
#include "io/hash.h"
#include "io/scene.h"
#include "io/scene_error.h"
#include "io/scene_overrides.h"
#include "io/scene_plausibility.h"
#include "io/scene_sections.h"

namespace spudsim {

namespace {

// A scene is text of a few kB; 64 MiB leaves room for long particle lists.
constexpr std::uintmax_t kMaxSceneBytes = std::uintmax_t(64) << 20;

std::string read_text(const std::string& path) {
  std::string why;
  std::optional<std::string> text = read_file_bounded(path, kMaxSceneBytes, why);
  if (!text) throw SceneError(path, 0, "", "cannot open scene file: " + why);
  return std::move(*text);
}

// What determines the dynamics: the effective YAML minus the keys that only say how long to run, how
// often to write and how wide the Verlet skin is (contacts are exact whatever the skin), plus the mesh geometry (a mesh file can change without the scene text changing).
// With `contact_parameters` false, materials, interactions and contact conventions are left out too (the
// state hash: see Scene::state_hash).
std::uint64_t scene_hash(const YAML::Node& root, const Model& model, bool contact_parameters) {
  YAML::Node copy = YAML::Clone(root);
  if (copy["simulation"].IsMap())
    for (const char* key : {"duration", "output_interval", "checkpoint_interval", "impact_speed_floor",
                            "broadphase_margin", "guard", "restart_from"})
      copy["simulation"].remove(key);
  if (!contact_parameters) {
    copy.remove("materials");
    copy.remove("interactions");
    if (copy["simulation"].IsMap())
      for (const char* key : {"contact", "seed", "restart_jitter", "friction_variability"})
        copy["simulation"].remove(key);
  }
  Fnv1a h;
  h.text(YAML::Dump(copy));
  // The clump shapes themselves: a template filled from a mesh file changes when the file does.
  for (const ClumpTemplate& t : model.templates) {
    h.u64(t.spheres.size());
    for (const Sphere& s : t.spheres) {
      h.f64(s.centre.x());
      h.f64(s.centre.y());
      h.f64(s.centre.z());
      h.f64(s.radius);
    }
    h.f64(t.mass);
  }
  for (const KinematicPart& part : model.parts) {
    h.u64(part.mesh.vertices.size());
    for (const Vec3& v : part.mesh.vertices) {
      h.f64(v.x());
      h.f64(v.y());
      h.f64(v.z());
    }
    h.u64(part.mesh.triangles.size());
    for (const auto& t : part.mesh.triangles)
      for (int i : t) h.u64(std::uint64_t(std::int64_t(i)));
  }
  return h.value();
}

}  // namespace

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  Scene scene;
  scene.file = path;
  scene.name = std::filesystem::path(path).stem().string();
  scene.text = read_text(path);
  scene.overrides = overrides;

  SceneSource source{path, {}};
  YAML::Node root = load_yaml_map(
      scene.text, path, "expected a map of sections (materials, templates, parts, particles, fill, simulation)");
  apply_overrides(root, overrides, source);

  const Field top(root, "", source);
  top.allow_only(
      {"materials", "interactions", "templates", "parts", "device", "particles", "fill", "loads", "simulation"});
  const std::string scene_dir = std::filesystem::path(path).parent_path().string();
  scene.model.materials = read_materials(top);
  if (const auto t = top.get("templates")) read_templates(*t, top, scene.model, scene.template_fills);
  if (const auto p = top.get("parts")) read_parts(*p, scene_dir, scene.model, scene.meshes);
  if (const auto d = top.get("device")) read_device(*d, scene_dir, scene.model, scene.meshes, scene);
  if (const auto p = top.get("particles")) scene.particles = read_particles(*p, scene.model);
  if (const auto f = top.get("fill")) scene.fills = read_fills(*f, scene.model);
  if (const auto l = top.get("loads")) {
    std::uint64_t reserved = scene.particles.size();
    for (const FillSpec& fill : scene.fills) reserved += std::uint64_t(fill.count);
    scene.model.loads = read_loads(*l, reserved);
  }
  // Before the simulation section: a likely unit mistake explains the errors it causes there (a potato
  // in m read as mm has a Rayleigh time a thousandth of the intended, and dt fails its limit).
  warn_implausible_values(top, scene);
  try {
    read_simulation(top.at("simulation"), scene.model, scene.run);
  } catch (const SceneError& e) {
    if (scene.warnings.empty()) throw;
    std::string note = "\nwhich may follow from a likely unit mistake the load found:";
    for (const std::string& w : scene.warnings) note += "\n  " + w;
    throw e.with_note(note);
  }
  if (!scene.run.restart_from.empty()) {
    std::filesystem::path from(scene.run.restart_from);
    if (from.is_relative()) from = std::filesystem::path(scene_dir) / from;
    if (!std::filesystem::is_regular_file(from))
      top.at("simulation").at("restart_from").fail("no checkpoint file " + from.string());
    scene.run.restart_from = from.string();
  }
  scene.hash = scene_hash(root, scene.model, true);
  scene.state_hash = scene_hash(root, scene.model, false);
  return scene;
}

}  // namespace spudsim
