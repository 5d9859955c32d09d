#include "run/impact_recorder.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/contact_key.h"

namespace spudsim {

namespace {

// Sorts the (key, contact) entries, sphere-sphere ones in [0, pairs) and sphere-wall ones after, as one
// std::sort would, but in linear time in the usual case: the contact lists come sorted by sphere index,
// a clump's spheres are contiguous and clumps are in index order, so when ids increase with the index
// (as they do unless fill entries interleave their id blocks) each list is already sorted by its key's
// high half, and only the short runs of one clump need sorting, and then the two lists merging. The
// result is the same sequence either way (the entries' contact positions are distinct).
void sort_keys(std::vector<std::pair<std::uint64_t, std::uint32_t>>& seen, std::size_t pairs,
               const std::vector<std::uint64_t>& ids) {
  if (!std::is_sorted(ids.begin(), ids.end())) {
    std::sort(seen.begin(), seen.end());
    return;
  }
  const auto sort_runs = [](auto first, auto last) {
    while (first != last) {
      auto run_end = first + 1;
      while (run_end != last && key_high(run_end->first) == key_high(first->first)) ++run_end;
      if (run_end - first > 1) std::sort(first, run_end);
      first = run_end;
    }
  };
  const auto middle = seen.begin() + std::ptrdiff_t(pairs);
  sort_runs(seen.begin(), middle);
  sort_runs(middle, seen.end());
  std::inplace_merge(seen.begin(), middle, seen.end());
}

}  // namespace

void ImpactRecorder::before_step(const World& world) {
  velocity_ = world.particles().velocity;
  angular_velocity_ = world.particles().angular_velocity;
  part_twist_.clear();
  for (const PartState& s : world.parts()) part_twist_.push_back(s.twist);
  have_before_ = true;
}

ImpactRecorder::ImpactRecorder(double speed_floor) : speed_floor_(speed_floor) {
  if (!(speed_floor >= 0.0) || !std::isfinite(speed_floor))
    throw std::invalid_argument("impact speed floor must be a finite speed >= 0 m/s, not " +
                                std::to_string(speed_floor));
}

ImpactTotals& ImpactRecorder::totals_of(std::uint64_t id) {
  auto it = std::lower_bound(by_id_.begin(), by_id_.end(), id,
                             [](const ImpactTotals& t, std::uint64_t v) { return t.id < v; });
  if (it == by_id_.end() || it->id != id) {
    ImpactTotals fresh;
    fresh.id = id;
    it = by_id_.insert(it, fresh);
  }
  return *it;
}

void ImpactRecorder::credit(std::uint64_t id, double energy, double speed, bool against_part) {
  ImpactTotals& t = totals_of(id);
  ++t.impacts;
  t.total_energy += energy;
  t.max_energy = std::max(t.max_energy, energy);
  t.max_speed = std::max(t.max_speed, speed);
  if (against_part) {
    ++t.part_impacts;
    t.part_energy += energy;
  }
}

void ImpactRecorder::observe(const World& world) {
  const ParticleState& p = world.particles();
  const SphereArrays& s = world.spheres();
  const ContactList& contacts = world.contacts();
  const std::vector<ClumpTemplate>& templates = world.model().templates;
  const auto mass = [&](int clump) { return templates[std::size_t(p.template_id[std::size_t(clump)])].mass; };
  // The state the contacts were found in: the step's start (positions move by ~v dt; ignored).
  const bool before = have_before_ && velocity_.size() == p.size() && part_twist_.size() == world.parts().size();
  have_before_ = false;
  const std::vector<Vec3>& v = before ? velocity_ : p.velocity;
  const std::vector<Vec3>& w = before ? angular_velocity_ : p.angular_velocity;
  const auto clump_velocity_at = [&](int clump, const Vec3& point) -> Vec3 {  // Vec3: no dangling expression
    const std::size_t c = std::size_t(clump);
    return v[c] + w[c].cross(point - p.position[c]);
  };
  const auto part_velocity_at = [&](int part, const Vec3& point) -> Vec3 {
    return (before ? part_twist_[std::size_t(part)] : world.parts()[std::size_t(part)].twist).velocity_at(point);
  };

  // Each touching pair's key with its first contact (sphere-sphere contacts first, each list in its key
  // order, so the choice is reproducible): the contact's position in that order, walls after spheres.
  const std::size_t pairs = contacts.sphere_sphere.size();
  std::vector<std::pair<std::uint64_t, std::uint32_t>>& seen = seen_;  // a member: no allocation per step
  seen.clear();
  const auto id_of_sphere = [&](int sphere) { return p.id[std::size_t(s.body[std::size_t(sphere)])]; };
  for (std::size_t k = 0; k < pairs; ++k) {
    const SphereSphereContact& c = contacts.sphere_sphere[k];
    const std::uint64_t ia = id_of_sphere(c.sphere_a), ib = id_of_sphere(c.sphere_b);
    seen.emplace_back(pair_key(std::min(ia, ib), std::max(ia, ib)), std::uint32_t(k));
  }
  for (std::size_t k = 0; k < contacts.sphere_wall.size(); ++k) {
    const SphereWallContact& c = contacts.sphere_wall[k];
    seen.emplace_back(pair_key(id_of_sphere(c.sphere), 0xffffffffull - std::uint64_t(c.part)),
                      std::uint32_t(pairs + k));
  }
  sort_keys(seen, pairs, p.id);

  std::vector<std::uint64_t>& now = now_;
  now.clear();
  std::size_t before_at = 0;  // merge walk through the previous step's (sorted) keys
  for (const auto& [key, index] : seen) {
    if (!now.empty() && now.back() == key) continue;  // a later sphere pair of the same bodies
    now.push_back(key);
    while (before_at < touching_.size() && touching_[before_at] < key) ++before_at;
    if (before_at < touching_.size() && touching_[before_at] == key) continue;  // not new

    if (index >= pairs) {
      const SphereWallContact& c = contacts.sphere_wall[index - pairs];
      const int clump = s.body[std::size_t(c.sphere)];
      const Vec3 relative = clump_velocity_at(clump, c.point) - part_velocity_at(c.part, c.point);
      const double approach = -relative.dot(c.normal);  // the normal points from the surface to the sphere
      if (approach < speed_floor_) continue;
      credit(key_high(key), 0.5 * mass(clump) * approach * approach, approach, true);
    } else {
      const SphereSphereContact& c = contacts.sphere_sphere[index];
      const int ca = s.body[std::size_t(c.sphere_a)], cb = s.body[std::size_t(c.sphere_b)];
      const Vec3 relative = clump_velocity_at(ca, c.point) - clump_velocity_at(cb, c.point);
      const double approach = -relative.dot(c.normal);  // the normal points from b towards a
      if (approach < speed_floor_) continue;
      const double reduced = mass(ca) * mass(cb) / (mass(ca) + mass(cb));
      const double energy = 0.5 * reduced * approach * approach;
      credit(key_high(key), energy, approach, false);
      credit(key_low(key), energy, approach, false);
    }
  }
  touching_.swap(now);
}

std::vector<ImpactTotals> ImpactRecorder::totals() const { return by_id_; }

}  // namespace spudsim
