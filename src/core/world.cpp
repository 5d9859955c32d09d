#include "core/world.h"

#include <chrono>
#include <stdexcept>
#include <type_traits>

#include "core/contact_key.h"
#include "core/integrator.h"
#include "core/timestep.h"

namespace spudsim {

World::World(Model model)
    : model_(std::move(model)),
      pair_table_(make_pair_table(model_.materials)),
      rayleigh_time_(spudsim::rayleigh_time(model_.materials, model_.templates)),
      collision_(model_.broadphase_margin) {
  check_timestep(model_.dt, rayleigh_time_, model_.max_rayleigh_fraction);
  for (const KinematicPart& part : model_.parts) {
    if (!part.motion) throw std::invalid_argument("part '" + part.name + "' has no motion");
    collision_.add_part(part.mesh);
    part_states_.emplace_back();
  }
  spheres_.first_sphere.push_back(0);
  move_parts();
}

namespace {

template <typename T>
void push_zero(std::vector<T>& v) {
  if constexpr (std::is_same_v<T, Quat>)
    v.push_back(Quat::Identity());
  else if constexpr (std::is_arithmetic_v<T>)
    v.push_back(T(0));
  else
    v.push_back(T::Zero());
}

}  // namespace

int World::add_clump(const ClumpInit& init) {
  if (init.template_id < 0 || std::size_t(init.template_id) >= model_.templates.size())
    throw std::out_of_range("add_clump: no template " + std::to_string(init.template_id));
  const ClumpTemplate& t = model_.templates[init.template_id];
  const Quat q = init.pose.orientation.normalized();
  // A zero entry in every field, then the state of this clump (the accumulators stay zero).
  for_each_clump_field([&](const ClumpField&, auto member) { push_zero(particles_.*member); });
  const std::size_t c = particles_.size() - 1;
  particles_.template_id[c] = init.template_id;
  particles_.id[c] = next_id_++;
  particles_.position[c] = init.pose.position;
  particles_.orientation[c] = q;
  particles_.velocity[c] = init.velocity;
  particles_.angular_momentum[c] = angular_momentum_from_velocity(t, q, init.angular_velocity);
  particles_.angular_velocity[c] = init.angular_velocity;
  const int clump = int(particles_.size()) - 1;
  for (const Sphere& s : t.spheres) {
    spheres_.body.push_back(clump);
    spheres_.radius.push_back(s.radius);
    spheres_.centre.push_back(init.pose.position + q * s.centre);
  }
  spheres_.first_sphere.push_back(int(spheres_.size()));
  collision_.add_clump(t, init.template_id);
  return clump;
}

namespace {

template <typename T>
void keep_only(std::vector<T>& v, const std::vector<bool>& keep) {
  std::size_t out = 0;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (keep[i]) v[out++] = v[i];
  v.resize(out);
}

// Renumbers the spheres of contact history keys (pair_key(sphere, other)); drops the removed. The renumbering
// is monotone, so the lists stay sorted.
template <typename History, typename Remap>
void remap_history(std::vector<History>& entries, Remap remap_key) {
  std::size_t out = 0;
  for (History& h : entries) {
    const std::int64_t key = remap_key(h.key);
    if (key < 0) continue;
    h.key = std::uint64_t(key);
    entries[out++] = h;
  }
  entries.resize(out);
}

}  // namespace

void World::remove_clumps(const std::vector<int>& indices) {
  if (indices.empty()) return;
  const std::size_t n = particles_.size();
  std::vector<bool> keep(n, true);
  for (int c : indices) {
    if (c < 0 || std::size_t(c) >= n) throw std::out_of_range("remove_clumps: no clump " + std::to_string(c));
    keep[c] = false;
  }
  // New sphere numbers (-1: removed), and the per-sphere mask.
  std::vector<std::int64_t> new_sphere(spheres_.size(), -1);
  std::vector<bool> keep_sphere(spheres_.size(), false);
  std::int64_t next = 0;
  for (std::size_t c = 0; c < n; ++c)
    for (int s = spheres_.first_sphere[c]; s < spheres_.first_sphere[c + 1]; ++s)
      if (keep[c]) {
        new_sphere[s] = next++;
        keep_sphere[s] = true;
      }
  remap_history(history_.pairs, [&](std::uint64_t key) -> std::int64_t {
    const std::int64_t a = new_sphere[key_high(key)], b = new_sphere[key_low(key)];
    return (a < 0 || b < 0) ? -1 : std::int64_t(pair_key(std::uint64_t(a), std::uint64_t(b)));
  });
  remap_history(history_.walls, [&](std::uint64_t key) -> std::int64_t {
    const std::int64_t a = new_sphere[key_high(key)];
    return a < 0 ? -1 : std::int64_t(pair_key(std::uint64_t(a), key_low(key)));
  });
  for_each_clump_field([&](const ClumpField&, auto member) { keep_only(particles_.*member, keep); });
  keep_only(spheres_.radius, keep_sphere);
  keep_only(spheres_.centre, keep_sphere);
  spheres_.body.clear();
  spheres_.first_sphere.assign(1, 0);
  for (std::size_t c = 0; c < particles_.size(); ++c) {
    const std::size_t count = model_.templates[particles_.template_id[c]].spheres.size();
    for (std::size_t k = 0; k < count; ++k) spheres_.body.push_back(int(c));
    spheres_.first_sphere.push_back(int(spheres_.body.size()));
  }
  collision_.remove_clumps(keep);
  contacts_.clear();
}

void World::set_clock(double time, std::uint64_t step_count) {
  time_ = time;
  step_count_ = step_count;
  move_parts();
}

void World::step() {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  update_sphere_centres();
  const auto t1 = Clock::now();
  collision_.detect(particles_, spheres_, model_.templates, part_states_, contacts_, *pool_);  // Bullet + spheres
  const auto t2 = Clock::now();
  compute_contact_forces({model_.templates, model_.parts, pair_table_, model_.contact, model_.gravity, model_.dt,
                          current_friction_factors()},
                         contacts_, spheres_, particles_, part_states_, history_, *pool_, force_scratch_);  // Eqs 1-15
  apply_external_loads(model_.loads, time_, particles_);  // pulls on clumps
  const auto t3 = Clock::now();
  integrate_clumps(model_.templates, model_.dt, particles_, *pool_);  // Eqs 8-9
  ++step_count_;
  time_ = double(step_count_) * model_.dt;  // no drift from summing dt
  move_parts();                             // poses at the new time
  const auto t4 = Clock::now();
  const auto seconds = [](auto d) { return std::chrono::duration<double>(d).count(); };
  stage_times_.kinematics += seconds(t1 - t0);
  stage_times_.collision += seconds(t2 - t1);
  stage_times_.contact_law += seconds(t3 - t2);
  stage_times_.integration += seconds(t4 - t3);
}

const FrictionFactors* World::current_friction_factors() {
  if (!model_.friction_variability.enabled()) return nullptr;
  if (factor_ids_ != particles_.id) {
    factor_ids_ = particles_.id;
    friction_factors_ = friction_factors(model_.friction_variability, factor_ids_);
  }
  return &friction_factors_;
}

void World::move_parts() {
  for (std::size_t i = 0; i < model_.parts.size(); ++i) {
    part_states_[i].pose = model_.parts[i].motion->pose_at(time_);
    part_states_[i].twist = model_.parts[i].motion->twist_at(time_);
  }
}

void World::update_sphere_centres() {
  pool_->for_chunks(particles_.size(), [&](std::size_t begin, std::size_t end, int) {
    for (std::size_t c = begin; c < end; ++c) {
      const ClumpTemplate& t = model_.templates[particles_.template_id[c]];
      const Eigen::Matrix3d R = particles_.orientation[c].toRotationMatrix();
      int s = spheres_.first_sphere[c];
      for (const Sphere& sphere : t.spheres) spheres_.centre[s++] = particles_.position[c] + R * sphere.centre;
    }
  });
}

void World::set_threads(int threads) {
  if (threads < 1) throw std::invalid_argument("threads must be >= 1, got " + std::to_string(threads));
  if (threads != pool_->size()) pool_ = std::make_unique<ThreadPool>(threads);
}

}  // namespace spudsim
