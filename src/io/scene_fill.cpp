// `fill:` section: random insertions of clumps into a box, done by Simulation during the run.
#include <limits>
#include <sstream>

#include "io/scene_sections.h"

namespace spudsim {

namespace {

// A whole number in [1, max]: count and max_attempts.
int read_count(const Field& f, long long max) {
  const long long n = f.integer();
  if (n < 1 || n > max) f.fail("expected a whole number in [1, " + std::to_string(max) + "], got " + f.text());
  return int(n);
}

FillSpec read_fill(const Field& f, const Model& model) {
  f.allow_only({"template", "count", "region", "velocity", "every", "until", "overlap_by_spheres", "max_attempts"});
  FillSpec s;
  s.template_id = read_template_name(f.at("template"), model);
  const ClumpTemplate& t = model.templates[std::size_t(s.template_id)];
  s.count = read_count(f.at("count"), 100000000);

  const Field region = f.at("region");
  region.allow_only({"lo", "hi"});
  s.region_lo = region.at("lo").vec3();                                                    // m
  s.region_hi = region.at("hi").vec3();                                                    // m
  if (!(s.region_lo.array() < s.region_hi.array()).all()) region.fail("expected lo < hi in every coordinate");
  // random_packing keeps every bounding sphere inside the region: a thinner box places nothing.
  const Vec3 size = s.region_hi - s.region_lo;
  if (size.minCoeff() < 2.0 * t.bounding_radius) {
    std::ostringstream m;
    m << "a region of " << size.x() << " x " << size.y() << " x " << size.z() << " m cannot hold one '" << t.name
      << "' clump: its bounding sphere (radius " << t.bounding_radius << " m) needs " << 2.0 * t.bounding_radius
      << " m in every direction";
    region.fail(m.str());
  }

  if (const auto v = f.get("velocity")) s.velocity = v->vec3();                            // m/s
  if (const auto e = f.get("every")) s.every = e->positive();                              // s
  if (const auto u = f.get("until")) s.until = u->non_negative();                          // s
  if (const auto o = f.get("overlap_by_spheres")) s.overlap_by_spheres = o->boolean();
  if (const auto a = f.get("max_attempts")) s.max_attempts = read_count(*a, 1000000);
  return s;
}

}  // namespace

std::vector<FillSpec> read_fills(const Field& fill, const Model& model) {
  std::vector<FillSpec> out;
  for (const Field& entry : fill.items()) out.push_back(read_fill(entry, model));
  return out;
}

}  // namespace spudsim
