#include "run/fill_passes.h"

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
  std::snprintf(line, sizeof line, "fill[%zu] %s: +%d at t = %.3f s (%d/%d)", e.entry, e.template_name.c_str(), e.added,
                e.time, e.total, e.count);
  std::string s = line;
  if (e.top_up) {
    std::snprintf(line, sizeof line, "fill[%zu] %s: top-up +%d at t = %.3f s (%d -> %d wanted in the zone)", e.entry,
                  e.template_name.c_str(), e.added, e.time, e.in_zone, e.count);
    return line;
  }
  if (e.last && e.total < e.count) s += "; no further pass: " + std::to_string(e.count - e.total) + " not placed";
  return s;
}

FillPasses::FillPasses(const Scene& scene, FillLog log) : scene_(&scene), log_(std::move(log)) {
  // Ids: the scene's particles take 0 .. P-1 (Simulation::from_scene adds them first), then each fill
  // entry its block.
  std::uint64_t id = scene.particles.size();
  const auto steps = [&](double seconds) {
    return std::max<std::uint64_t>(1, std::uint64_t(std::llround(seconds / scene.model.dt)));
  };
  for (const FillSpec& f : scene.fills) {
    filled_.push_back(0);
    first_id_.push_back(id);
    id += std::uint64_t(f.count);
    period_.push_back(f.every ? steps(*f.every) : 0);
    top_up_period_.push_back(f.top_up ? steps(f.top_up->every) : 0);
    top_up_first_.push_back(f.top_up ? std::uint64_t(std::llround(f.top_up->from / scene.model.dt)) : 0);
    topped_up_.push_back(0);
  }
  ids_end_ = id;
}

void FillPasses::restore_filled(const std::vector<std::uint64_t>& counts) {
  for (std::size_t e = 0; e < filled_.size() && e < counts.size(); ++e) filled_[e] = int(counts[e]);
}

void FillPasses::count_filled_from_ids(const World& world) {
  for (const std::uint64_t id : world.particles().id)
    for (std::size_t e = 0; e < scene_->fills.size(); ++e)
      if (id >= first_id_[e] && id < first_id_[e] + std::uint64_t(scene_->fills[e].count)) ++filled_[e];
}

void FillPasses::insert_due(World& world, std::mt19937_64& rng) {
  const std::uint64_t step = world.step_count();
  for (std::size_t e = 0; e < scene_->fills.size(); ++e) {
    const FillSpec& f = scene_->fills[e];
    const bool pass_step = step == 0 || (period_[e] != 0 && step % period_[e] == 0);
    if (pass_step && filled_[e] < f.count && world.time() <= f.until) insert(e, world, rng);
    if (top_up_period_[e] != 0 && step >= top_up_first_[e] && step % top_up_period_[e] == 0) top_up(e, world, rng);
  }
}

const std::string& FillPasses::name_of(const FillSpec& f, const World& world) const {
  return f.label.empty() ? world.model().templates[std::size_t(f.template_id)].name : f.label;
}

std::vector<ClumpInit> FillPasses::pack(const FillSpec& f, int count, const World& world, std::mt19937_64& rng) const {
  PackingRequest request;
  request.template_id = f.template_id;
  request.count = count;
  request.region_lo = f.region_lo;
  request.region_hi = f.region_hi;
  request.velocity = f.velocity;
  request.random_orientation = true;
  request.overlap_by_spheres = f.overlap_by_spheres;
  request.clear_of_parts = f.clear_of_parts;
  request.over_parts = f.over_parts;
  request.mix_templates = f.mix_templates;  // empty for a single template: no template draws
  request.mix_weights = f.mix_weights;
  request.max_attempts = attempts_for(f, count);
  return random_packing(world, request, rng);
}

void FillPasses::top_up(std::size_t entry, World& world, std::mt19937_64& rng) {
  const FillSpec& f = scene_->fills[entry];
  const TopUpSpec& t = *f.top_up;
  int in_zone = 0;
  for (const Vec3& x : world.particles().position)
    if ((x.array() >= t.zone_lo.array()).all() && (x.array() <= t.zone_hi.array()).all()) ++in_zone;
  if (in_zone >= t.keep) return;
  // Ids after every reserved block: the World's own counter, which the checkpoint carries.
  const std::vector<ClumpInit> fresh = pack(f, t.keep - in_zone, world, rng);
  for (const ClumpInit& c : fresh) world.add_clump(c);
  topped_up_[entry] += int(fresh.size());
  if (!log_) return;
  FillEvent event;
  event.entry = entry;
  event.template_name = name_of(f, world);
  event.added = int(fresh.size());
  event.count = t.keep;
  event.total = in_zone + int(fresh.size());
  event.time = world.time();
  event.top_up = true;
  event.in_zone = in_zone;
  log_(event);
}

void FillPasses::insert(std::size_t entry, World& world, std::mt19937_64& rng) {
  const FillSpec& f = scene_->fills[entry];
  const int wanted = f.count - filled_[entry];
  const std::vector<ClumpInit> fresh = pack(f, wanted, world, rng);

  const std::string& name = name_of(f, world);
  char time[32];
  std::snprintf(time, sizeof time, "%.3f", world.time());
  if (fresh.empty() && filled_[entry] == 0)
    throw FillError("fill[" + std::to_string(entry) + "] " + name + ": 0 of " + std::to_string(f.count) +
                    " clumps placed at t = " + time + " s: the region " + vec_text(f.region_lo) + " .. " +
                    vec_text(f.region_hi) + " m cannot hold even one (" + std::to_string(attempts_for(f, wanted)) +
                    " candidates tried: it is full of other clumps, or max_attempts is too low)");

  // The entry's block of ids (see the header), then back to where the World's ids were.
  const std::uint64_t next_id = world.next_id();
  world.set_next_id(first_id_[entry] + std::uint64_t(filled_[entry]));
  for (const ClumpInit& c : fresh) world.add_clump(c);
  world.set_next_id(next_id);
  filled_[entry] += int(fresh.size());

  if (!log_) return;
  FillEvent event;
  event.entry = entry;
  event.template_name = name;
  event.added = int(fresh.size());
  event.total = filled_[entry];
  event.count = f.count;
  event.time = world.time();
  const std::uint64_t period = period_[entry];
  event.last = period == 0 || double(world.step_count() + period) * world.model().dt > f.until;
  log_(event);
}

}  // namespace spudsim
