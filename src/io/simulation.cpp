#include "io/simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/packing.h"

namespace spudsim {

namespace {

// Candidates a pass may try: max_attempts per clump still wanted (LIGGGHTS maxattempt), capped.
int attempts_for(const FillSpec& f, int count) {
  return int(std::min<long long>(std::numeric_limits<int>::max(), (long long)f.max_attempts * count));
}

std::string vec_text(const Vec3& v) {
  char s[96];
  std::snprintf(s, sizeof s, "[%.4g, %.4g, %.4g]", v.x(), v.y(), v.z());
  return s;
}

}  // namespace

std::string fill_line(const FillEvent& e) {
  char line[256];
  std::snprintf(line, sizeof line, "fill[%zu] %s: +%d at t = %.3f s (%d/%d)", e.entry, e.template_name.c_str(),
                e.added, e.time, e.total, e.count);
  std::string s = line;
  if (e.top_up) {
    std::snprintf(line, sizeof line, "fill[%zu] %s: top-up +%d at t = %.3f s (%d -> %d wanted in the zone)",
                  e.entry, e.template_name.c_str(), e.added, e.time, e.in_zone, e.count);
    return line;
  }
  if (e.last && e.total < e.count) s += "; no further pass: " + std::to_string(e.count - e.total) + " not placed";
  return s;
}

Simulation::Simulation(const Scene& scene, FillLog log)
    : scene_(&scene), world_(std::make_unique<World>(scene.model)), rng_(scene.run.seed), log_(std::move(log)),
      impacts_(scene.run.impact_speed_floor) {
  // Ids: the scene's particles take 0 .. P-1 (from_scene adds them first), then each fill entry its block.
  std::uint64_t id = scene.particles.size();
  for (const FillSpec& f : scene.fills) {
    filled_.push_back(0);
    fill_first_id_.push_back(id);
    id += std::uint64_t(f.count);
    const auto steps = [&](double seconds) {
      return std::max<std::uint64_t>(1, std::uint64_t(std::llround(seconds / scene.model.dt)));
    };
    fill_period_.push_back(f.every ? steps(*f.every) : 0);
    top_up_period_.push_back(f.top_up ? steps(f.top_up->every) : 0);
    top_up_first_.push_back(f.top_up ? std::uint64_t(std::llround(f.top_up->from / scene.model.dt)) : 0);
    topped_up_.push_back(0);
  }
  fill_ids_end_ = id;
}

Simulation Simulation::from_scene(const Scene& scene, FillLog log) {
  Simulation s(scene, std::move(log));
  for (const ClumpInit& c : scene.particles) s.world_->add_clump(c);
  if (!scene.fills.empty()) s.world_->set_next_id(std::max(s.world_->next_id(), s.fill_ids_end_));
  s.insert_due_fills();   // the passes at t = 0
  s.start_sensors();
  return s;
}

Simulation Simulation::from_checkpoint(const Scene& scene, const std::string& checkpoint_path, FillLog log) {
  Simulation s(scene, std::move(log));
  const Checkpoint c = read_checkpoint(checkpoint_path);
  restore_checkpoint(c, scene.state_hash, *s.world_, s.rng_, checkpoint_path);
  if (!scene.fills.empty() && s.world_->next_id() < s.fill_ids_end_)
    throw CheckpointError(checkpoint_path + ": its next clump id " + std::to_string(s.world_->next_id()) +
                          " is below the ids reserved for the scene's fill: entries (up to " +
                          std::to_string(s.fill_ids_end_) + "); it is not from a run of this scene");
  if (c.has_fill_counts) {
    if (c.fill_counts.size() != scene.fills.size())
      throw CheckpointError(checkpoint_path + ": it counts " + std::to_string(c.fill_counts.size()) +
                            " fill: entries; the scene has " + std::to_string(scene.fills.size()));
    for (std::size_t e = 0; e < scene.fills.size(); ++e) s.filled_[e] = int(c.fill_counts[e]);
    s.apply_restart_jitter();
    s.start_sensors();
    return s;
  }
  // Version 1: each entry's count from the ids of its block (valid while no clump was removed).
  for (const std::uint64_t id : s.world_->particles().id)
    for (std::size_t e = 0; e < scene.fills.size(); ++e)
      if (id >= s.fill_first_id_[e] && id < s.fill_first_id_[e] + std::uint64_t(scene.fills[e].count)) ++s.filled_[e];
  s.apply_restart_jitter();
  s.start_sensors();
  return s;
}

Checkpoint Simulation::checkpoint() const {
  Checkpoint c = capture_checkpoint(*world_, rng_, scene_->state_hash);
  c.fill_counts.assign(filled_.begin(), filled_.end());
  c.has_fill_counts = true;
  return c;
}

void Simulation::apply_restart_jitter() {
  const double sd = scene_->run.restart_jitter;
  if (!(sd > 0.0)) return;
  // Its own stream, seeded by the scene's seed: the checkpoint's RNG (which continues the fill) is untouched.
  std::mt19937_64 kick(scene_->run.seed ^ 0x6a09e667f3bcc909ull);
  std::normal_distribution<double> normal(0.0, sd);
  for (Vec3& v : world_->mutable_particles().velocity) {
    const double x = normal(kick), y = normal(kick), z = normal(kick);
    v += Vec3(x, y, z);
  }
}

void Simulation::start_sensors() {
  if (scene_->device) sensors_ = std::make_unique<MeteringSensors>(*scene_->device, scene_->sensors, *world_);
}

void Simulation::step() {
  impacts_.before_step(*world_);
  world_->step();
  impacts_.observe(*world_);   // before the sink: the step's contacts index the clumps as they were
  if (sensors_) world_->remove_clumps(sensors_->observe(*world_));   // the outlet is a sink
  insert_due_fills();
}

void Simulation::insert_due_fills() {
  const std::uint64_t step = world_->step_count();
  for (std::size_t e = 0; e < scene_->fills.size(); ++e) {
    const FillSpec& f = scene_->fills[e];
    const bool pass_step = step == 0 || (fill_period_[e] != 0 && step % fill_period_[e] == 0);
    if (pass_step && filled_[e] < f.count && world_->time() <= f.until) insert(e);
    if (top_up_period_[e] != 0 && step >= top_up_first_[e] && step % top_up_period_[e] == 0) top_up(e);
  }
}

std::vector<ClumpInit> Simulation::pack(const FillSpec& f, int count) {
  PackingRequest request;
  request.template_id = f.template_id;
  request.count = count;
  request.region_lo = f.region_lo;
  request.region_hi = f.region_hi;
  request.velocity = f.velocity;
  request.random_orientation = true;
  request.overlap_by_spheres = f.overlap_by_spheres;
  request.clear_of_parts = f.clear_of_parts;
  request.mix_templates = f.mix_templates;   // empty for a single template: no template draws
  request.mix_weights = f.mix_weights;
  request.max_attempts = attempts_for(f, count);
  return random_packing(*world_, request, rng_);
}

void Simulation::top_up(std::size_t entry) {
  const FillSpec& f = scene_->fills[entry];
  const TopUpSpec& t = *f.top_up;
  int in_zone = 0;
  for (const Vec3& x : world_->particles().position)
    if ((x.array() >= t.zone_lo.array()).all() && (x.array() <= t.zone_hi.array()).all()) ++in_zone;
  if (in_zone >= t.keep) return;
  // Ids after every reserved block: the World's own counter, which the checkpoint carries.
  const std::vector<ClumpInit> fresh = pack(f, t.keep - in_zone);
  for (const ClumpInit& c : fresh) world_->add_clump(c);
  topped_up_[entry] += int(fresh.size());
  if (!log_) return;
  FillEvent event;
  event.entry = entry;
  event.template_name = f.label.empty() ? world_->model().templates[std::size_t(f.template_id)].name : f.label;
  event.added = int(fresh.size());
  event.count = t.keep;
  event.total = in_zone + int(fresh.size());
  event.time = world_->time();
  event.top_up = true;
  event.in_zone = in_zone;
  log_(event);
}

void Simulation::insert(std::size_t entry) {
  const FillSpec& f = scene_->fills[entry];
  const int wanted = f.count - filled_[entry];
  const std::vector<ClumpInit> fresh = pack(f, wanted);

  const std::string& name = f.label.empty() ? world_->model().templates[std::size_t(f.template_id)].name : f.label;
  char time[32];
  std::snprintf(time, sizeof time, "%.3f", world_->time());
  if (fresh.empty() && filled_[entry] == 0)
    throw FillError("fill[" + std::to_string(entry) + "] " + name + ": 0 of " + std::to_string(f.count) +
                    " clumps placed at t = " + time + " s: the region " + vec_text(f.region_lo) + " .. " +
                    vec_text(f.region_hi) + " m cannot hold even one (" +
                    std::to_string(attempts_for(f, wanted)) +
                    " candidates tried: it is full of other clumps, or max_attempts is too low)");

  // The entry's block of ids (see the class comment), then back to where the World's ids were.
  const std::uint64_t next_id = world_->next_id();
  world_->set_next_id(fill_first_id_[entry] + std::uint64_t(filled_[entry]));
  for (const ClumpInit& c : fresh) world_->add_clump(c);
  world_->set_next_id(next_id);
  filled_[entry] += int(fresh.size());

  if (!log_) return;
  FillEvent event;
  event.entry = entry;
  event.template_name = name;
  event.added = int(fresh.size());
  event.total = filled_[entry];
  event.count = f.count;
  event.time = world_->time();
  const std::uint64_t period = fill_period_[entry];
  event.last = period == 0 || double(world_->step_count() + period) * world_->model().dt > f.until;
  log_(event);
}

}  // namespace spudsim
