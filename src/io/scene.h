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
//     - {pair: [a, b], restitution: (0, 1], static_friction: >= 0, rolling_friction: >= 0,
//        cohesion_energy_density: J/m^3 (optional, 0: off; simplified JKR, F = k 2 pi R* delta: soil adhesion)}
//   templates:                      map name -> clump template (index = order in the file; no '#' in NAME)
//     NAME: {material: NAME, density: kg/m3 (optional, default the material's), unit: m|mm|cm (optional, m),
//            spheres: [[x, y, z, r], ...]}       sphere centres and radii in `unit`, in any frame
//     NAME: {material, density (optional), mesh: {file: PATH, unit: m|mm|cm, scale: 1.0}, fill: FILL}
//                                   a closed mesh (PATH relative to the scene file) filled with spheres
//     NAME: {material, density (optional), shape: round|oval|irregular, dimensions: [L, W, T] (optional, m;
//            default paper_shape_dimensions), resolution: 10 (optional, 2..100), fill: FILL}
//                                   a built-in potato shape mesh (device/potato_shapes.h), filled the same way
//       exactly one of spheres, mesh or shape; `unit` is for spheres only (a mesh has mesh.unit)
//       FILL = {spheres: N (1..1000), cell: m (optional; default smallest extent / 40), radius_scale: 1.0
//               (optional, > 0), match_mass: true (optional)}
//                                   fill_with_spheres (device/sphere_fill.h): N inscribed spheres (radii x
//                                   radius_scale) in the mesh's frame. match_mass true: the density is rho x
//                                   density_scale, density_scale = mesh volume / clump volume (the sphere
//                                   union as the template integrates it), so the clump's mass is rho x mesh
//                                   volume (rho: `density` or the material's); false: rho, mass rho x union
//                                   volume. Each fill's errors are printed in the run report.
//       size_sd: [sL, sW, sT] (m), size_variants: K (1..1000)   optional, both or neither; mesh or shape only:
//                                   K templates NAME#0 .. NAME#K-1 replace NAME, each the mesh scaled per axis
//                                   about its bounding-box centre by 1 + z sd / D (D: the bounding-box
//                                   extent L, W or T; sd < D / 2) and filled anew (exact, unlike scaling
//                                   the spheres; ~0.1 s per fill at load). z: standard normal truncated at
//                                   +-2, drawn once at load from one std::mt19937_64 seeded with
//                                   simulation.seed XOR 0x5350554453495a45, in the order: templates in file
//                                   order, variants 0..K-1, axes L, W, T; each z by Marsaglia's polar method
//                                   (u, v = 2 uniform01 - 1 from the top 53 bits of a draw each, redrawn
//                                   while s = u^2 + v^2 is 0 or >= 1; z = u sqrt(-2 ln s / s), v unused),
//                                   redrawn while |z| > 2. A fill naming NAME draws uniformly among the
//                                   variants; particles name one, NAME#k.
//   parts:                          list of kinematic machine parts
//     - name: NAME
//       material: NAME
//       mesh: {file: PATH, unit: m|mm|cm, scale: 1.0}   PATH relative to the scene file; STL, OBJ or PLY
//          or {box: {lo: [x, y, z], hi: [x, y, z]}}     m, in the part frame
//          or {rectangle: {size: [sx, sy], cells: [nx, ny]}}   m, in the part frame's z = 0 plane
//          or {tube: {radius: m, height: m, segments: 64}}   open tube about the part frame's z axis, z = 0..height
//       pose: {position: [x, y, z], rotation_deg: {axis: [x, y, z], angle: deg}}     optional: identity
//       motion: {type: static}                           optional: static
//            or {type: linear, velocity: [vx, vy, vz], from: s, until: s}   m/s, moving only while
//               from <= t <= until (defaults 0 and forever)
//            or {type: rotating, pivot: [x, y, z], axis: [x, y, z], rate: rad/s}   about a fixed world axis
//   device:                         optional: the cross-bridge metering device (src/device/); its spoon
//                                   assemblies are appended to the parts as spoon_00, spoon_01, ...
//     chain: {pitch: 0.0254 m, links: 72, speed: 0.6 m/s (mean), speed_model: chordal|uniform,
//             path_model: link_polygon|smooth_arc, drive: I (sprocket name), drive_phase: 0 (teeth),
//             sprockets: [{name: III, centre: [x, z] m, teeth: 12}, ...] (in the order the chain meets
//             them, convex), tensioner: {sprocket: III, direction: [0, -1]} or none,
//             plane_origin: [0, 0, 0] m,
//             vibration: {amplitude: m (<= 0.01), frequency: Hz, wavelength: m (0: in phase)}}   off by default:
//                                   links displaced along their outward normal, A sin(2 pi f t + 2 pi c / wavelength)
//                                   every key optional (defaults: src/device/metering_device.h)
//     spoons: {count: 12, every_links: 6, first_link: 0, material: NAME (required),
//              mesh: {file, unit, scale} (optional; default: built from `dimensions`),
//              dimensions: {small_spoon_diameter, small_spoon_depth, small_spoon_hole, large_spoon_width,
//                           large_spoon_depth, large_spoon_length, mount_height, small_spoon_offset,
//                           end_plate_lip, rack_cheek_reach (<= 0.06), rack_cheek_gap (<= 0.02) (m),
//                           end_plate_flare_deg, large_spoon_tilt_deg, resolution}}
//     forward_speed_ratio: 2.17     machine forward speed / chain speed
//     layout: {box_width, box_rear, box_top, floor_slope_deg, hopper_side_slope_deg,
//              hopper_lane_width, spoon_clearance, guard_start_deg, guard_end_deg, separator_rear_drop,
//              separator_front_drop, separator_cross_slope_deg, rack_offset, top_rack_width,
//              guide_clearance, guide_reach_margin, guide_rear_drop, guide_top_run_length,
//              guide_entry_length, guide_entry_flare, carrying_width, carrying_clearance,
//              carrying_lead_in_deg, close_outlet_sides (bool), outlet_side_slope_deg, cells}: the dimensions
//              the default sensor zones assume (device_geometry.h); keep them those of the static meshes
//     sensors: {sample_interval: 0.2 s, outlet_z: m, ground_z: m, activity_zone: {lo, hi},
//               clearing_zone: {lo, hi}, bulk_density_zone: {lo, hi}, bounds: {lo, hi},
//               stages: {collect, bridge, carry, complete} (chain coordinates, m),
//               held_relative_speed: 0.3 m/s (a potato in a pocket counts only if it moves with the
//               spoon to within this; <= 0: every potato in the pocket counts)}
//              every key optional (defaults: default_sensor_spec in src/device/metering_sensors.h)
//   particles:                      list of clumps present at t = 0
//     - {template: NAME, position: [x, y, z], rotation_deg: {axis, angle}, velocity: m/s, angular_velocity: rad/s}
//       position and rotation place the frame the template's spheres were written in (not the principal
//       frame); only `template` and `position` are required.
//   fill:                           list of random insertions (src/core/packing.h), in the run loop between steps
//     - template: NAME
//       templates: {NAME: weight, ...}   instead of `template` (exactly one of the two): a mix; each clump's
//                                   template is drawn with these weights (> 0, any scale), e.g.
//                                   {potato_round: 238, potato_oval: 233, potato_irregular: 29}. A NAME with
//                                   size variants shares its weight equally among NAME#0..K-1 (and
//                                   `template: NAME` then draws uniformly among them).
//       count: N                    clumps wanted in total from this entry (whole number >= 1)
//       region: {lo: [x, y, z], hi: [x, y, z]}   m, box that must contain each clump's bounding sphere (so at
//                                   least the largest bounding diameter in every direction)
//       velocity: [vx, vy, vz]      optional, m/s (default 0); orientations are uniformly random
//       every: s                    optional: insert again at this interval until `count` are in (LIGGGHTS
//                                   insert/pack insert_every); without it, one pass at t = 0
//       until: s                    optional: no pass after this time (default: none)
//       top_up: {keep: N, zone: {lo: [x, y, z], hi: [x, y, z]}, every: s, from: s}   optional: from `from`
//                                   (default 0), every `every`, insert into `region` as many clumps as the
//                                   zone (m) lacks of `keep` (centres counted, any template): keeps a seed
//                                   box's fill level in a long run (TopUpSpec)
//       overlap_by_spheres: false   optional: test the clumps' own spheres, not their bounding spheres
//       max_attempts: 500           optional: candidates per clump still wanted, per pass (LIGGGHTS maxattempt)
//       clear_of_parts: true        optional: candidates overlapping a part's surface (at the pass's time)
//                                   are rejected too, as EDEM's factories do; false: clumps only (LIGGGHTS
//                                   insert/pack), and a clump made inside a wall is shot out of it
//       over_parts: false           optional: true places a clump only where the vertical line down from its
//                                   centre meets a part (a floor under it): a box-shaped region round a
//                                   seed box with a sloping floor then fills above the floor only
//     Passes run at t = 0 and every `every` (rounded to whole steps) while the entry has fewer than `count`
//     in and t <= until; entries in file order, after the `particles:`, drawing from the run's RNG.
//     Template draws (mixes and variants only; a single template draws none, as before): for each clump
//     still wanted in a pass, one draw u in [0, 1) before its first candidate picks the first template
//     whose cumulative weight (in the order written, variants in index order) exceeds u x the total; the
//     clump keeps it over its candidates until one is accepted (PackingRequest::mix_templates).
//   loads:                          optional list of forces on single clumps (core/external_load.h; LIGGGHTS
//                                   fix addforce): the sliding-friction device's pull
//     - {clump: ID, direction: [x, y, z], rate: N/s, from: s (0), initial: N (0), max: N (none),
//        at: [x, y, z] m (body frame: from the centre of mass along the principal axes; default 0)
//        or at_height: z m (world: on the vertical through the centre of mass at this height)}
//       ID: persistent id, 0.. for particles: in file order, then each fill: entry's block of `count`.
//       The force is 0 before `from`, then min(initial + rate (t - from), max) along `direction`.
//   simulation:
//     dt: s (required; <= max_rayleigh_fraction * Rayleigh time)     duration: s (required)
//     output_interval: s (required)   checkpoint_interval: s (optional; default only at the end)
//     gravity: [0, 0, -9.81] m/s^2    seed: 0 (the run's std::mt19937_64)
//     max_rayleigh_fraction: 0.4      broadphase_margin: 0.002 m
//     restart_jitter: 0 m/s           velocity kick at a restart, seeded by `seed` (replicates from one
//                                     checkpoint); `seed` and this are not part of the state hash
//     restart_from: FILE              continue from this checkpoint (relative to the scene's folder)
//                                     unless the command line says --restart
//     impact_speed_floor: 0.05 m/s    slower contact onsets are not counted as impacts (an output only)
//     friction_variability: {static_cv: 0, rolling_cv: 0}   per-potato friction factors 1 + cv z (z normal,
//                                     truncated at +-2, from the clump's id and `seed`; cv <= 0.5):
//                                     core/friction_variability.h; off by default; not in the state hash
//     contact: {coulomb_cap: tangential_spring|total_tangential, friction_load: compressive_only|absolute_normal,
//               clip_attractive_normal: false, rolling_model: edem|liggghts}   (each optional; defaults first)
//     guard: {mode: stop|warn|off, max_speed: 50 m/s, max_overlap: 0.2, max_step_travel: 0.5}   the blow-up
//               guard (run/blow_up_guard.h): overlap over the smaller radius, one step's travel over the
//               clump's smallest radius; stop writes the step as the last frame and checkpoint, exit 3;
//               not in the state hash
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
#include "device/metering_device.h"
#include "device/metering_sensors.h"
#include "device/sphere_fill.h"

namespace spudsim {

// `simulation.guard`: what counts as a blown-up step, and what then happens (run/blow_up_guard.h). The
// limits sit above what the paper's baseline device does (measured over its 20 s, 2026-12-19: largest
// speed 9.3 m/s, largest overlap 0.53 of the smaller radius, largest step travel 0.048 of the smallest
// radius; summary.json "guard" reports them for every run) and far below what a blown-up step gives
// (hundreds of m/s, spheres inside spheres). A calibration that must reject designs which pinch sets
// max_overlap lower. Clumps placed into each other by the scene are caught before the first step, at a
// far tighter limit (max_initial_overlap): no placement needs them to overlap.
enum class GuardMode { kStop, kWarn, kOff };
struct GuardSettings {
  GuardMode mode = GuardMode::kStop;  // stop: checkpoint, last frame, exit non-zero; warn: one line a clump
  double max_speed = 50.0;            // m/s, of a clump's centre of mass
  double max_overlap = 0.8;           // -, a contact's overlap over the smaller sphere radius
  double max_initial_overlap = 0.05;  // -, the same between the scene's own clumps, before the first step
  double max_step_travel = 0.5;       // -, a step's travel over the clump's smallest sphere radius (tunnelling)
};

// The largest values the guard saw over a run (or a restart), for summary.json: how far a run stayed from
// the limits.
struct GuardExtremes {
  double speed = 0.0;                 // m/s
  double overlap_fraction = 0.0;      // -, overlap over the smaller sphere radius
  double step_travel_fraction = 0.0;  // -, one step's travel over the clump's smallest sphere radius
};

struct RunSettings {
  double duration = 0.0;                      // s, simulated time of the whole run
  double output_interval = 0.0;               // s, between results frames (rounded to whole steps)
  std::optional<double> checkpoint_interval;  // s; unset: a checkpoint only at the end
  std::uint64_t seed = 0;                     // seeds the run's std::mt19937_64
  // m/s: at a restart, every clump's velocity gets a random kick, normal with this SD per component,
  // drawn from a generator seeded by `seed` (not the checkpoint's stream): replicate runs from one
  // filled checkpoint (--restart ... --set simulation.seed=K). 0: the restart continues bit for bit.
  double restart_jitter = 0.0;
  // The checkpoint a run continues from when the command line gives no --restart (LIGGGHTS'
  // read_restart in the input): a path relative to the scene file's folder, resolved at load; "" none.
  // Not part of either hash: where to start is not what the dynamics are.
  std::string restart_from;
  // m/s: contacts that begin at a slower normal approach are settling, not impacts (impact_recorder.h).
  // 0.05 m/s is the approach of a fall of 0.13 mm: far below any bruising drop, well above the rattle of
  // a settled bed (its mean speeds are ~1e-3 m/s).
  double impact_speed_floor = 0.05;
  GuardSettings guard;
};

// What was read for one part's mesh, for the run report.
struct MeshReport {
  std::string part;
  std::string source;  // "box", "rectangle" or the mesh file's path
  std::size_t vertices = 0, triangles = 0;
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();  // m, bounding box in the part's own frame
};

// What the multi-sphere fill of one `mesh:` or `shape:` template gave (one per size variant), for the run
// report.
struct TemplateFillReport {
  std::string name;                // the template's (NAME#k for a size variant)
  std::string source;              // "shape round" or the mesh file's path
  Vec3 dimensions = Vec3::Zero();  // m, bounding-box extents of the mesh filled (after any variant scaling)
  Vec3 scale = Vec3::Ones();       // per-axis factor of a size variant about the bounding-box centre; 1 else
  double density = 0.0;            // kg/m^3 the clump was given (rho x density_scale with match_mass)
  double density_scale = 1.0;      // applied: mesh volume / clump volume with match_mass, else 1
  SphereFillReport fill;           // as fill_with_spheres returned it
};

// One `fill:` entry: clumps of one template (or a mix) placed at random in a box by random_packing, at
// t = 0 and then every `every` seconds while fewer than `count` are in and t <= until (Simulation does
// the passes).
// A factory's top-up (EDEM's "dynamic factory" with a target population): every `every`, from `from`, the
// clumps whose centres lie in `zone` (any template) are counted, and if fewer than `keep`, the missing
// ones are inserted into the entry's region, drawn as the entry draws. Top-up clumps take ids after every
// reserved block (World::next_id) and do not count towards the entry's `count`. The decision is a
// function of the state at a whole step, so a restart continues it bit for bit.
struct TopUpSpec {
  int keep = 0;                                         // clumps wanted in the zone, >= 1
  Vec3 zone_lo = Vec3::Zero(), zone_hi = Vec3::Zero();  // m, world box
  double every = 0.0;                                   // s, > 0 (rounded to whole steps)
  double from = 0.0;                                    // s, first time a top-up may run
};

struct FillSpec {
  int template_id = 0;  // index into Model::templates (a mix: its first template)
  // A template mix (`templates:`, or a `template:` with size variants): each clump's template is drawn
  // from these Model::templates indices with these weights (PackingRequest::mix_templates). Empty for a
  // plain `template: NAME`, which uses template_id and draws no template.
  std::vector<int> mix_templates;
  std::vector<double> mix_weights;                         // > 0, one per mix_templates entry
  std::string label;                                       // for the run log: the template's name or the mix as written
  int count = 0;                                           // clumps wanted in total from this entry, >= 1
  Vec3 region_lo = Vec3::Zero();                           // m
  Vec3 region_hi = Vec3::Zero();                           // m, > region_lo by at least the bounding diameter
  Vec3 velocity = Vec3::Zero();                            // m/s, of every inserted clump
  std::optional<double> every;                             // s, > 0; unset: one pass at t = 0
  double until = std::numeric_limits<double>::infinity();  // s, last time a pass may run
  bool overlap_by_spheres = false;                         // PackingRequest::overlap_by_spheres
  bool clear_of_parts = true;                              // PackingRequest::clear_of_parts
  bool over_parts = false;                                 // PackingRequest::over_parts
  int max_attempts = 500;                                  // candidates per clump still wanted, in each pass
  std::optional<TopUpSpec> top_up;                         // keep a zone's population during long runs
};

struct Scene {
  std::string file;                    // the scene file's path as given
  std::string name;                    // file name without extension: default output folder out/<name>/
  std::string text;                    // the file's text, unmodified
  std::vector<std::string> overrides;  // the --set overrides applied, as typed
  Model model;
  std::vector<ClumpInit> particles;  // clumps at t = 0, in the order they are added to the World
  std::vector<FillSpec> fills;       // random insertions, in file order (after `particles`)
  RunSettings run;
  std::vector<MeshReport> meshes;                  // one per part, in Model::parts order
  std::vector<TemplateFillReport> template_fills;  // one per template filled from a mesh or shape, in order
  // FNV-1a of everything that determines the dynamics: the scene after overrides (without duration,
  // output_interval and checkpoint_interval, so a restart may extend a run) and the parts' meshes.
  // A checkpoint is only restored into a scene with the same hash.
  std::uint64_t hash = 0;
  // The same without `materials`, `interactions`, `simulation.contact`, `simulation.seed`,
  // `simulation.restart_jitter` and `simulation.friction_variability`: what a checkpoint's state depends on (clump shapes, parts and their
  // motion, fills, dt, gravity; the RNG's state is in the checkpoint itself). A checkpoint is restored
  // into any scene with the same state hash, so one filled seed box serves every run of a friction or
  // restitution sweep; results are appended only to a file of the identical scene (`hash`).
  std::uint64_t state_hash = 0;
  // The `device:` section, when present: the chain and where its spoons are among model.parts, and the
  // sensors the run records.
  std::optional<MeteringDevice> device;
  SensorSpec sensors;
  // What the load found questionable but not wrong, each naming the file, line and key ("warning: " is
  // the printer's). `spudsim run` prints them with the scene report.
  std::vector<std::string> warnings;
};

// Reads and checks a scene file; `overrides` are "key.path[i].leaf=value" strings applied before parsing.
// Throws SceneError.
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace spudsim
