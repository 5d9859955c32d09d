#pragma once
// Scene files: YAML -> a Model, the clumps present at t = 0, the random fills done during the run, and
// the run settings.
//
// ---- Schema (every key; scenes/examples/every_key.yaml uses them all). SI units unless a `unit` says. ----
//   materials:                      map name -> material, or the word `paper_table4`
//     builtin: paper_table4         optional: start from paper_table4_materials() (potato, steel, plastic and
//                                   their six interactions); entries below add materials or replace one
//     NAME: {density: kg/m3, shear_modulus: Pa, poisson_ratio: -}   or   {density, youngs_modulus: Pa, poisson_ratio}
//   interactions:                   list; every pair of materials that can touch needs one (or the builtin's)
//     - {pair: [a, b], restitution: (0, 1], static_friction: >= 0, rolling_friction: >= 0}
//   templates:                      map name -> clump template (index = order in the file)
//     NAME: {material: NAME, density: kg/m3 (optional, default the material's), unit: m|mm|cm (optional, m),
//            spheres: [[x, y, z, r], ...]}       sphere centres and radii in `unit`, in any frame
//   parts:                          list of kinematic machine parts
//     - name: NAME
//       material: NAME
//       mesh: {file: PATH, unit: m|mm|cm, scale: 1.0}   PATH relative to the scene file; STL, OBJ or PLY
//          or {box: {lo: [x, y, z], hi: [x, y, z]}}     m, in the part frame
//          or {rectangle: {size: [sx, sy], cells: [nx, ny]}}   m, in the part frame's z = 0 plane
//       pose: {position: [x, y, z], rotation_deg: {axis: [x, y, z], angle: deg}}     optional: identity
//       motion: {type: static}                           optional: static
//            or {type: linear, velocity: [vx, vy, vz]}   m/s
//            or {type: rotating, pivot: [x, y, z], axis: [x, y, z], rate: rad/s}   about a fixed world axis
//   particles:                      list of clumps present at t = 0
//     - {template: NAME, position: [x, y, z], rotation_deg: {axis, angle}, velocity: m/s, angular_velocity: rad/s}
//       position and rotation place the frame the template's spheres were written in (not the principal
//       frame); only `template` and `position` are required.
//   fill:                           list of random insertions (src/core/packing.h), in the run loop between steps
//     - template: NAME
//       count: N                    clumps wanted in total from this entry (whole number >= 1)
//       region: {lo: [x, y, z], hi: [x, y, z]}   m, box that must contain each clump's bounding sphere (so at
//                                   least the bounding diameter in every direction); candidates are tested
//                                   against clumps only, not parts: keep the region clear of meshes
//       velocity: [vx, vy, vz]      optional, m/s (default 0); orientations are uniformly random
//       every: s                    optional: insert again at this interval until `count` are in (LIGGGHTS
//                                   insert/pack insert_every); without it, one pass at t = 0
//       until: s                    optional: no pass after this time (default: none)
//       overlap_by_spheres: false   optional: test the clumps' own spheres, not their bounding spheres
//       max_attempts: 500           optional: candidates per clump still wanted, per pass (LIGGGHTS maxattempt)
//     Passes run at t = 0 and every `every` (rounded to whole steps) while the entry has fewer than `count`
//     in and t <= until; entries in file order, after the `particles:`, drawing from the run's RNG.
//   simulation:
//     dt: s (required; <= max_rayleigh_fraction * Rayleigh time)     duration: s (required)
//     output_interval: s (required)   checkpoint_interval: s (optional; default only at the end)
//     gravity: [0, 0, -9.81] m/s^2    seed: 0 (the run's std::mt19937_64)
//     max_rayleigh_fraction: 0.4      broadphase_margin: 0.002 m
//     contact: {coulomb_cap: tangential_spring|total_tangential, friction_load: compressive_only|absolute_normal,
//               clip_attractive_normal: false, rolling_model: edem|liggghts}   (each optional; defaults first)
// Every error (unknown key, wrong type, missing key, missing mesh, value out of range, dt past the Rayleigh
// limit, a fill region too small for one clump) throws SceneError naming the file, line, key path and
// expectation. A fill whose first pass places nothing (region taken) throws FillError (simulation.h).
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/model.h"
#include "core/world.h"

namespace spudsim {

struct RunSettings {
  double duration = 0.0;                      // s, simulated time of the whole run
  double output_interval = 0.0;               // s, between results frames (rounded to whole steps)
  std::optional<double> checkpoint_interval;  // s; unset: a checkpoint only at the end
  std::uint64_t seed = 0;                     // seeds the run's std::mt19937_64
};

// What was read for one part's mesh, for the run report.
struct MeshReport {
  std::string part;
  std::string source;        // "box", "rectangle" or the mesh file's path
  std::size_t vertices = 0, triangles = 0;
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();   // m, bounding box in the part's own frame
};

// One `fill:` entry: clumps of one template placed at random in a box by random_packing, at t = 0 and
// then every `every` seconds while fewer than `count` are in and t <= until (Simulation does the passes).
struct FillSpec {
  int template_id = 0;                    // index into Model::templates
  int count = 0;                          // clumps wanted in total from this entry, >= 1
  Vec3 region_lo = Vec3::Zero();          // m
  Vec3 region_hi = Vec3::Zero();          // m, > region_lo by at least the bounding diameter
  Vec3 velocity = Vec3::Zero();           // m/s, of every inserted clump
  std::optional<double> every;            // s, > 0; unset: one pass at t = 0
  double until = std::numeric_limits<double>::infinity();   // s, last time a pass may run
  bool overlap_by_spheres = false;        // PackingRequest::overlap_by_spheres
  int max_attempts = 500;                 // candidates per clump still wanted, in each pass
};

struct Scene {
  std::string file;                      // the scene file's path as given
  std::string name;                      // file name without extension: default output folder out/<name>/
  std::string text;                      // the file's text, unmodified
  std::vector<std::string> overrides;    // the --set overrides applied, as typed
  Model model;
  std::vector<ClumpInit> particles;      // clumps at t = 0, in the order they are added to the World
  std::vector<FillSpec> fills;           // random insertions, in file order (after `particles`)
  RunSettings run;
  std::vector<MeshReport> meshes;        // one per part, in Model::parts order
  // FNV-1a of everything that determines the dynamics: the scene after overrides (without duration,
  // output_interval and checkpoint_interval, so a restart may extend a run) and the parts' meshes.
  // A checkpoint is only restored into a scene with the same hash.
  std::uint64_t hash = 0;
  // The same without `materials`, `interactions` and `simulation.contact`: what a checkpoint's state
  // depends on (clump shapes, parts and their motion, fills, dt, gravity, seed). A checkpoint is restored
  // into any scene with the same state hash, so one filled seed box serves every run of a friction or
  // restitution sweep; results are appended only to a file of the identical scene (`hash`).
  std::uint64_t state_hash = 0;
};

// Reads and checks a scene file; `overrides` are "key.path[i].leaf=value" strings applied before parsing.
// Throws SceneError.
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace spudsim
