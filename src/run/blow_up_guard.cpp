#include "run/blow_up_guard.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <set>
#include <vector>

namespace spudsim {

namespace {

std::string number(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.4g", v);
  return s;
}

// The smallest sphere radius of each template (m): a few templates, looked up per clump.
std::vector<double> smallest_radii(const std::vector<ClumpTemplate>& templates) {
  std::vector<double> out;
  for (const ClumpTemplate& t : templates) {
    double r = INFINITY;
    for (const Sphere& s : t.spheres) r = std::min(r, s.radius);
    out.push_back(r);
  }
  return out;
}

// What clump c touches in the World's contacts: "clump 12, part spoon_4".
std::string partners_of(const World& world, int c) {
  const SphereArrays& s = world.spheres();
  const ParticleState& p = world.particles();
  std::set<std::uint64_t> clumps;
  std::set<int> parts;
  for (const SphereSphereContact& k : world.contacts().sphere_sphere) {
    const int a = s.body[std::size_t(k.sphere_a)], b = s.body[std::size_t(k.sphere_b)];
    if (a == c) clumps.insert(p.id[std::size_t(b)]);
    if (b == c) clumps.insert(p.id[std::size_t(a)]);
  }
  for (const SphereWallContact& k : world.contacts().sphere_wall)
    if (s.body[std::size_t(k.sphere)] == c) parts.insert(k.part);
  std::string out;
  for (const std::uint64_t id : clumps) out += (out.empty() ? "" : ", ") + std::string("clump ") + std::to_string(id);
  for (const int part : parts) {
    const std::string& name = world.model().parts[std::size_t(part)].name;
    out += (out.empty() ? "" : ", ") + std::string("part ") + (name.empty() ? std::to_string(part) : name);
  }
  return out;
}

bool finite(const Vec3& v) { return v.allFinite(); }

}  // namespace

std::string describe(const BlowUp& b) {
  char head[96];
  if (b.step == 0)  // a placement, before the first step
    std::snprintf(head, sizeof head, "overlapping placement at t = %.6g s, before the first step: clump ", b.time);
  else
    std::snprintf(head, sizeof head, "blow-up at t = %.6g s (step %llu): clump ", b.time, (unsigned long long)b.step);
  std::string s = head + std::to_string(b.id) + " (template " + b.template_name + ") " + b.what;
  s += b.partners.empty() ? "; touching nothing" : "; touching " + b.partners;
  return s;
}

std::optional<BlowUp> BlowUpGuard::check_placement(const World& world) const {
  if (settings_.mode == GuardMode::kOff) return std::nullopt;
  const ParticleState& p = world.particles();
  const Model& model = world.model();
  double worst = 0.0, worst_depth = 0.0;
  int worst_a = -1, worst_b = -1;
  const SphereArrays& s = world.spheres();  // add_clump placed each clump's spheres
  for (std::size_t a = 0; a < p.size(); ++a)
    for (std::size_t b = a + 1; b < p.size(); ++b) {
      const double reach = model.templates[std::size_t(p.template_id[a])].bounding_radius +
                           model.templates[std::size_t(p.template_id[b])].bounding_radius;
      if ((p.position[a] - p.position[b]).squaredNorm() >= reach * reach) continue;
      for (int i = s.first_sphere[a]; i < s.first_sphere[a + 1]; ++i)
        for (int j = s.first_sphere[b]; j < s.first_sphere[b + 1]; ++j) {
          const double depth = s.radius[i] + s.radius[j] - (s.centre[i] - s.centre[j]).norm();
          const double fraction = depth / std::min(s.radius[i], s.radius[j]);
          if (fraction > worst) {
            worst = fraction;
            worst_depth = depth;
            worst_a = int(a);
            worst_b = int(b);
          }
        }
    }
  if (worst <= settings_.max_initial_overlap) return std::nullopt;
  BlowUp b;
  b.id = p.id[std::size_t(worst_a)];
  b.template_name = model.templates[std::size_t(p.template_id[std::size_t(worst_a)])].name;
  b.time = world.time();
  b.step = world.step_count();
  b.what = "is placed into clump " + std::to_string(p.id[std::size_t(worst_b)]) + ": they overlap by " +
           number(1e3 * worst_depth) + " mm, " + number(100.0 * worst) +
           " % of the smaller radius, above simulation.guard.max_initial_overlap = " +
           number(settings_.max_initial_overlap) + " (move them apart)";
  return b;
}

std::optional<BlowUp> BlowUpGuard::check(const World& world) {
  if (settings_.mode == GuardMode::kOff) return std::nullopt;
  const ParticleState& p = world.particles();
  const Model& model = world.model();
  // Every clump and contact is looked at, so that the extremes are the run's; the first breach is named.
  const std::vector<double> smallest = smallest_radii(model.templates);
  std::optional<BlowUp> first;
  const auto breach = [&](int c, const std::function<std::string()>& what) {
    if (first) return;
    first.emplace();
    first->id = p.id[std::size_t(c)];
    first->template_name = model.templates[std::size_t(p.template_id[std::size_t(c)])].name;
    first->time = world.time();
    first->step = world.step_count();
    first->what = what();
    first->partners = partners_of(world, c);
  };
  for (std::size_t c = 0; c < p.size(); ++c) {
    if (!finite(p.position[c]) || !finite(p.velocity[c]) || !finite(p.angular_velocity[c]) ||
        !p.orientation[c].coeffs().allFinite()) {
      breach(int(c), [] { return std::string("has a non-finite position, orientation or velocity"); });
      continue;
    }
    const double speed = p.velocity[c].norm();
    const double r = smallest[std::size_t(p.template_id[c])];
    const double travel = speed * model.dt;
    extremes_.speed = std::max(extremes_.speed, speed);
    extremes_.step_travel_fraction = std::max(extremes_.step_travel_fraction, travel / r);
    if (speed > settings_.max_speed)
      breach(int(c), [&] {
        return "moves at " + number(speed) + " m/s, above simulation.guard.max_speed = " + number(settings_.max_speed) +
               " m/s";
      });
    else if (travel > settings_.max_step_travel * r)
      breach(int(c), [&] {
        return "travels " + number(1e3 * travel) +
               " mm in one step, more than simulation.guard.max_step_travel = " + number(settings_.max_step_travel) +
               " of its smallest sphere's radius (" + number(1e3 * r) + " mm): it could tunnel";
      });
  }
  const SphereArrays& s = world.spheres();
  for (const SphereSphereContact& k : world.contacts().sphere_sphere) {
    const double r = std::min(s.radius[std::size_t(k.sphere_a)], s.radius[std::size_t(k.sphere_b)]);
    extremes_.overlap_fraction = std::max(extremes_.overlap_fraction, k.overlap / r);
    if (k.overlap > settings_.max_overlap * r)
      breach(s.body[std::size_t(k.sphere_a)], [&] {
        return "overlaps clump " + std::to_string(p.id[std::size_t(s.body[std::size_t(k.sphere_b)])]) + " by " +
               number(1e3 * k.overlap) + " mm, " + number(100.0 * k.overlap / r) +
               " % of the smaller radius, above simulation.guard.max_overlap = " + number(settings_.max_overlap);
      });
  }
  for (const SphereWallContact& k : world.contacts().sphere_wall) {
    const double r = s.radius[std::size_t(k.sphere)];
    extremes_.overlap_fraction = std::max(extremes_.overlap_fraction, k.overlap / r);
    if (k.overlap > settings_.max_overlap * r)
      breach(s.body[std::size_t(k.sphere)], [&] {
        const std::string& name = model.parts[std::size_t(k.part)].name;
        return "overlaps part " + (name.empty() ? std::to_string(k.part) : name) + " by " + number(1e3 * k.overlap) +
               " mm, " + number(100.0 * k.overlap / r) +
               " % of its sphere's radius, above simulation.guard.max_overlap = " + number(settings_.max_overlap);
      });
  }
  return first;
}

}  // namespace spudsim
