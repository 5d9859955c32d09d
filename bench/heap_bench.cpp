// `spudsim_bench heap`: spudsim on the inputs of bench/liggghts/heap_ms.in (LIGGGHTS 3.8):
// 310 clumps of 10 overlapping spheres poured into a 0.4 x 0.4 m steel box, inserted like
// `fix insert/pack ... insert_every 900 particles_in_region 310`, settled, then timed on one core.
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench.h"
#include "core/packing.h"
#include "core/world.h"
#include "verify/test_worlds.h"

namespace spudsim::bench {

namespace {

struct HeapOptions {
  double settle = 1.5;  // s simulated, insertion included (heap_ms.in: NSETTLE 13514 steps)
  double time = 1.0;    // s simulated, timed (heap_ms.in: NTIME 9009 steps)
  bool json = false;
  std::uint64_t seed = 32452867;  // heap_ms.in's insert/pack seed (the generators differ, so only a label)
  double margin = -1.0;           // broadphase margin (m); < 0: Model's default
  bool insert_by_spheres = true;  // overlap check on the clumps' spheres, as LIGGGHTS' multisphere insert/pack
  // The scaling bed (issue #18): `scale` times the floor area and the clumps, the same depth.
  double scale = 1.0;
  int threads = 1;

  int target_clumps() const { return int(std::lround(310.0 * scale)); }  // heap_ms.in: 310
  double half_width() const { return 0.2 * std::sqrt(scale); }           // m: heap_ms.in's box -0.2 .. 0.2
};

constexpr double kDt = 1.11e-4;            // s
constexpr int kInsertEvery = 900;          // steps (insert_every 900)
constexpr int kMaxAttemptsPerClump = 500;  // maxattempt 500
constexpr double kHeight = 1.0;            // m, box and insertion region z 0 .. 1

double parse_double(const std::vector<std::string>& args, std::size_t& i) {
  if (i + 1 >= args.size()) throw std::invalid_argument(args[i] + " needs a value");
  return std::stod(args[++i]);
}

HeapOptions parse(const std::vector<std::string>& args) {
  HeapOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--settle")
      o.settle = parse_double(args, i);
    else if (args[i] == "--time")
      o.time = parse_double(args, i);
    else if (args[i] == "--json")
      o.json = true;
    else if (args[i] == "--seed")
      o.seed = std::uint64_t(parse_double(args, i));
    else if (args[i] == "--margin")
      o.margin = parse_double(args, i);
    else if (args[i] == "--scale")
      o.scale = parse_double(args, i);
    else if (args[i] == "--threads")
      o.threads = int(parse_double(args, i));
    else if (args[i] == "--insert-bounding")
      o.insert_by_spheres = false;
    else
      throw std::invalid_argument("unknown option '" + args[i] + "'");
  }
  if (!(o.settle >= 0.0) || !(o.time > 0.0)) throw std::invalid_argument("--settle must be >= 0 and --time > 0");
  if (!(o.scale >= 1.0 && o.scale <= 100.0)) throw std::invalid_argument("--scale must be in [1, 100]");
  if (o.threads < 1) throw std::invalid_argument("--threads must be >= 1");
  return o;
}

// A flat rectangle (local z = 0 plane) placed as a static steel wall.
KinematicPart wall(const std::string& name, double size_x, double size_y, const Pose& pose, int material) {
  KinematicPart p;
  p.name = name;
  p.mesh = make_rectangle_mesh(size_x, size_y, 1, 1);
  p.material = material;
  p.motion = std::make_shared<StaticMotion>(pose);
  return p;
}

Model heap_model(const HeapOptions& o) {
  Model m;
  const int potato = int(m.materials.add(Material::from_youngs("potato", 1048.0, 4.42e6, 0.49)));
  const int steel = int(m.materials.add(Material::from_youngs("steel", 7800.0, 2.1e11, 0.3)));
  m.materials.set_interaction(potato, potato, Interaction{0.79, 0.5, 0.022});
  m.materials.set_interaction(potato, steel, Interaction{0.71, 0.445, 0.269});
  m.materials.set_interaction(steel, steel, Interaction{0.71, 0.445, 0.269});

  // heap_ms.in's particletemplate/multisphere: two rows of 5 spheres along x at y = -+5.5 mm.
  m.templates.push_back(make_clump_template("heap_ms", reference_potato_spheres(), 1048.0, potato));

  // Steel box: floor z = 0 and four side walls, as flat two-triangle rectangles (LIGGGHTS: primitive planes).
  const Quat about_y(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY()));   // local z -> world x, local x -> world -z
  const Quat about_x(Eigen::AngleAxisd(-M_PI / 2, Vec3::UnitX()));  // local z -> world y, local y -> world -z
  const double half = o.half_width();
  const double w = 2.0 * half;
  m.parts.push_back(wall("floor", w, w, Pose{Vec3(0, 0, 0), Quat::Identity()}, steel));
  m.parts.push_back(wall("x-", kHeight, w, Pose{Vec3(-half, 0, kHeight / 2), about_y}, steel));
  m.parts.push_back(wall("x+", kHeight, w, Pose{Vec3(half, 0, kHeight / 2), about_y}, steel));
  m.parts.push_back(wall("y-", w, kHeight, Pose{Vec3(0, -half, kHeight / 2), about_x}, steel));
  m.parts.push_back(wall("y+", w, kHeight, Pose{Vec3(0, half, kHeight / 2), about_x}, steel));

  m.gravity = Vec3(0, 0, -9.81);
  m.dt = kDt;
  // LIGGGHTS 3.8 conventions (the rest are defaults: Coulomb cap on the tangential spring, no clipping).
  m.contact.friction_load = FrictionLoad::kAbsoluteNormal;
  m.contact.rolling_model = RollingModel::kLiggghtsRelative;
  m.contact.coulomb_cap = CoulombCap::kTangentialSpring;
  if (o.margin >= 0.0) m.broadphase_margin = o.margin;
  return m;
}

// The timed loop, kept out of line so profilers can select it (callgrind --toggle-collect, perf --parent).
__attribute__((noinline)) void run_timed_steps(World& world, long steps) {
  for (long step = 0; step < steps; ++step) world.step();
}

// FNV-1a over the bits of every clump's pose and momenta: equal hashes mean bit-identical states (to
// check that an optimisation does not change results).
std::uint64_t state_hash(const ParticleState& p) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const double* v, int n) {
    for (int k = 0; k < n; ++k) {
      std::uint64_t bits;
      std::memcpy(&bits, &v[k], sizeof bits);
      for (int byte = 0; byte < 8; ++byte) {
        h ^= (bits >> (8 * byte)) & 0xffu;
        h *= 1099511628211ull;
      }
    }
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    mix(p.position[i].data(), 3);
    mix(p.orientation[i].coeffs().data(), 4);
    mix(p.velocity[i].data(), 3);
    mix(p.angular_momentum[i].data(), 3);
  }
  return h;
}

// The process' peak resident memory (MB), from /proc/self/status (VmHWM); 0 where that is not readable.
double peak_rss_mb() {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (!f) return 0.0;
  char line[256];
  double kb = 0.0;
  while (std::fgets(line, sizeof line, f))
    if (std::strncmp(line, "VmHWM:", 6) == 0) kb = std::atof(line + 6);
  std::fclose(f);
  return kb / 1024.0;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int heap_main(const std::vector<std::string>& args) {
  const HeapOptions o = parse(args);
  World world(heap_model(o));
  world.set_threads(o.threads);
  const int target = o.target_clumps();
  const double half = o.half_width();
  std::mt19937_64 rng(o.seed);
  const long settle_steps = std::lround(o.settle / kDt);  // 1.5 s -> 13514, as NSETTLE
  const long timed_steps = std::lround(o.time / kDt);     // 1.0 s -> 9009, as NTIME

  // ---- settle: insert/pack every 900 steps up to 310 clumps in the region, then let it rest ----
  const auto settle_start = std::chrono::steady_clock::now();
  long last_insert_step = -1;
  int insertions = 0, first_insert = 0;
  for (long step = 0; step < settle_steps; ++step) {
    const int have = int(world.particles().size());
    if (step % kInsertEvery == 0 && have < target) {
      PackingRequest r;
      r.template_id = 0;
      r.count = target - have;
      r.region_lo = Vec3(-half, -half, 0.0);
      r.region_hi = Vec3(half, half, kHeight);
      r.velocity = Vec3(0, 0, -0.5);
      r.random_orientation = true;
      r.max_attempts = kMaxAttemptsPerClump * r.count;
      r.overlap_by_spheres = o.insert_by_spheres;
      const std::vector<ClumpInit> fresh = random_packing(world, r, rng);
      for (const ClumpInit& c : fresh) world.add_clump(c);
      if (insertions == 0) first_insert = int(fresh.size());
      last_insert_step = step;
      ++insertions;
    }
    world.step();
  }
  const double settle_wall = seconds_since(settle_start);
  if (world.particles().size() < std::size_t(target))
    std::cerr << "warning: only " << world.particles().size() << " of " << target
              << " clumps inserted during the settle phase\n";

  // ---- timed part ----
  const StageTimes before = world.stage_times();
  const auto timed_start = std::chrono::steady_clock::now();
  run_timed_steps(world, timed_steps);
  const double timed_wall = seconds_since(timed_start);
  const StageTimes after = world.stage_times();

  // ---- results ----
  const ParticleState& p = world.particles();
  const auto& templates = world.model().templates;
  double ke_trans = 0.0, ke_rot = 0.0, max_speed = 0.0, mean_z = 0.0, top_z = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double m = templates[p.template_id[i]].mass;
    ke_trans += 0.5 * m * p.velocity[i].squaredNorm();
    ke_rot += 0.5 * p.angular_velocity[i].dot(p.angular_momentum[i]);
    max_speed = std::max(max_speed, p.velocity[i].norm());
    mean_z += p.position[i].z() / double(p.size());
    top_z = std::max(top_z, p.position[i].z() + templates[p.template_id[i]].bounding_radius);
  }
  const std::uint64_t hash = state_hash(p);
  const std::size_t ss = world.contacts().sphere_sphere.size(), sw = world.contacts().sphere_wall.size();
  const double ms_per_step = 1e3 * timed_wall / double(timed_steps);
  const double ns_per_clump_step = 1e6 * ms_per_step / double(std::max<std::size_t>(p.size(), 1));
  const struct {
    const char* name;
    double seconds;
  } stages[4] = {{"kinematics", after.kinematics - before.kinematics},
                 {"collision", after.collision - before.collision},
                 {"contact_law", after.contact_law - before.contact_law},
                 {"integration", after.integration - before.integration}};
  double stage_sum = 0.0;
  for (const auto& s : stages) stage_sum += s.seconds;

  if (o.json) {
    std::printf(
        "{\"bench\": \"heap\", \"clumps\": %zu, \"spheres\": %zu, \"dt\": %.6g, \"settle_steps\": %ld, "
        "\"timed_steps\": %ld, \"insertions\": %d, \"first_insertion\": %d, \"last_insert_step\": %ld, "
        "\"settle_wall_s\": %.4f, "
        "\"timed_wall_s\": %.4f, \"ms_per_step\": %.5f, \"sphere_sphere_contacts\": %zu, "
        "\"sphere_wall_contacts\": %zu, \"ke_translational_J\": %.6e, \"ke_rotational_J\": %.6e, "
        "\"max_speed_m_s\": %.4e, \"mean_z_m\": %.5f, \"top_z_m\": %.5f, \"state_hash\": \"%016llx\", "
        "\"scale\": %.4g, \"threads\": %d, \"ns_per_clump_step\": %.2f, \"peak_rss_mb\": %.1f, "
        "\"stages_ms_per_step\": {",
        p.size(), world.spheres().size(), kDt, settle_steps, timed_steps, insertions, first_insert, last_insert_step,
        settle_wall, timed_wall, ms_per_step, ss, sw, ke_trans, ke_rot, max_speed, mean_z, top_z,
        (unsigned long long)hash, o.scale, o.threads, ns_per_clump_step, peak_rss_mb());
    for (int i = 0; i < 4; ++i)
      std::printf("%s\"%s\": %.5f", i ? ", " : "", stages[i].name, 1e3 * stages[i].seconds / double(timed_steps));
    std::printf("}}\n");
  } else {
    std::printf("spudsim heap bench (LIGGGHTS heap_ms.in inputs): %zu clumps, %zu spheres, dt %.3g s\n", p.size(),
                world.spheres().size(), kDt);
    std::printf("settle: %ld steps (%.3g s) in %.2f s wall; %d insertions (%d clumps in the first), last at step %ld\n",
                settle_steps, o.settle, settle_wall, insertions, first_insert, last_insert_step);
    std::printf("timed:  %ld steps (%.3g s) in %.3f s wall: %.4f ms/step, %.1f ns per clump-step (%d thread%s)\n",
                timed_steps, o.time, timed_wall, ms_per_step, ns_per_clump_step, o.threads, o.threads == 1 ? "" : "s");
    std::printf("peak resident memory: %.1f MB\n", peak_rss_mb());
    std::printf("contacts at end: %zu sphere-sphere, %zu sphere-wall\n", ss, sw);
    std::printf("kinetic energy: %.4e J translational, %.4e J rotational; max speed %.3e m/s\n", ke_trans, ke_rot,
                max_speed);
    std::printf("bed: mean clump z %.4f m, top of bounding spheres %.4f m; state hash %016llx\n", mean_z, top_z,
                (unsigned long long)hash);
    std::printf("%-12s %10s %7s\n", "stage", "ms/step", "share");
    for (const auto& s : stages)
      std::printf("%-12s %10.4f %6.1f%%\n", s.name, 1e3 * s.seconds / double(timed_steps),
                  stage_sum > 0 ? 100.0 * s.seconds / stage_sum : 0.0);
  }
  return 0;
}

}  // namespace spudsim::bench
