// `fill:` section: random insertions of clumps into a box, done by Simulation during the run.
#include <algorithm>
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

// The templates a name stands for: itself, or its size variants NAME#0..NAME#K-1 (in index order).
std::vector<int> templates_named(const Field& where, const std::string& name, const Model& model) {
  std::vector<int> out;
  std::vector<std::string> known;  // names as a scene may write them: variants by their base name
  for (std::size_t i = 0; i < model.templates.size(); ++i) {
    const std::string& t = model.templates[i].name;
    if (t == name) return {int(i)};
    const std::size_t hash = t.find('#');
    const std::string base = t.substr(0, hash);
    if (hash != std::string::npos && base == name) out.push_back(int(i));
    if (known.empty() || known.back() != base) known.push_back(base);
  }
  if (out.empty())
    where.fail("unknown template '" + name + "'; expected " +
               (known.empty() ? "a template defined in templates:" : list_choices(known)));
  return out;
}

// `template: NAME` or `templates: {NAME: weight, ...}` into s (template_id, mix, label).
void read_fill_templates(const Field& f, const Model& model, FillSpec& s) {
  const auto mix = f.get("templates");
  if (!mix) f.at("template");  // "missing required key 'template'" when neither is given
  const auto single = f.get("template");
  if (single && mix)
    mix->fail(
        "both template and templates given: expected exactly one of template (a name) or templates (a mix "
        "{NAME: weight, ...})");
  if (single) {
    const std::vector<int> ids = templates_named(*single, single->text(), model);
    s.template_id = ids[0];
    s.label = single->text();
    if (ids.size() > 1) {  // size variants: uniform among them
      s.mix_templates = ids;
      s.mix_weights.assign(ids.size(), 1.0);
      s.label += " (" + std::to_string(ids.size()) + " size variants)";
    }
    return;
  }
  if (!mix->is_map())
    mix->fail("expected a map of template names to weights, e.g. {potato_round: 238, potato_oval: 233}");
  std::ostringstream label;
  label << "{";
  for (const auto& [name, weight_field] : mix->entries()) {
    const double w = weight_field.number();
    if (!(w > 0.0)) weight_field.fail("expected a weight > 0, got " + weight_field.text());
    const std::vector<int> ids = templates_named(weight_field, name, model);
    for (const int id : ids) {
      if (std::find(s.mix_templates.begin(), s.mix_templates.end(), id) != s.mix_templates.end())
        weight_field.fail("template '" + model.templates[std::size_t(id)].name + "' is already in the mix");
      s.mix_templates.push_back(id);
      s.mix_weights.push_back(w / double(ids.size()));
    }
    label << (label.tellp() > 1 ? ", " : "") << name << ": " << weight_field.text();
  }
  if (s.mix_templates.empty()) mix->fail("expected at least one template in the mix");
  label << "}";
  s.template_id = s.mix_templates[0];
  s.label = label.str();
}

TopUpSpec read_top_up(const Field& f) {
  f.allow_only({"keep", "zone", "every", "from"});
  TopUpSpec t;
  t.keep = read_count(f.at("keep"), 100000000);
  const Field zone = f.at("zone");
  zone.allow_only({"lo", "hi"});
  t.zone_lo = zone.at("lo").vec3();  // m
  t.zone_hi = zone.at("hi").vec3();  // m
  if (!(t.zone_lo.array() < t.zone_hi.array()).all()) zone.fail("expected lo < hi in every coordinate");
  t.every = f.at("every").positive();                                  // s
  if (const auto from = f.get("from")) t.from = from->non_negative();  // s
  return t;
}

FillSpec read_fill(const Field& f, const Model& model) {
  // A mix entry lists `templates` among its keys; a single-template entry's message stays as it was.
  if (f.has("templates"))
    f.allow_only({"templates", "template", "count", "region", "velocity", "every", "until", "overlap_by_spheres",
                  "max_attempts", "top_up", "clear_of_parts", "over_parts"});
  else
    f.allow_only({"template", "count", "region", "velocity", "every", "until", "overlap_by_spheres", "max_attempts",
                  "top_up", "clear_of_parts", "over_parts"});
  FillSpec s;
  read_fill_templates(f, model, s);
  // The largest bounding sphere the entry can insert sets the smallest region.
  int largest = s.template_id;
  for (const int id : s.mix_templates)
    if (model.templates[std::size_t(id)].bounding_radius > model.templates[std::size_t(largest)].bounding_radius)
      largest = id;
  const ClumpTemplate& t = model.templates[std::size_t(largest)];
  s.count = read_count(f.at("count"), 100000000);

  const Field region = f.at("region");
  region.allow_only({"lo", "hi"});
  s.region_lo = region.at("lo").vec3();  // m
  s.region_hi = region.at("hi").vec3();  // m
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

  if (const auto v = f.get("velocity")) s.velocity = v->vec3();    // m/s
  if (const auto e = f.get("every")) s.every = e->positive();      // s
  if (const auto u = f.get("until")) s.until = u->non_negative();  // s
  if (const auto o = f.get("overlap_by_spheres")) s.overlap_by_spheres = o->boolean();
  if (const auto a = f.get("max_attempts")) s.max_attempts = read_count(*a, 1000000);
  if (const auto t = f.get("top_up")) s.top_up = read_top_up(*t);
  if (const auto c = f.get("clear_of_parts")) s.clear_of_parts = c->boolean();
  if (const auto o = f.get("over_parts")) s.over_parts = o->boolean();
  return s;
}

}  // namespace

std::vector<FillSpec> read_fills(const Field& fill, const Model& model) {
  std::vector<FillSpec> out;
  for (const Field& entry : fill.items()) out.push_back(read_fill(entry, model));
  return out;
}

}  // namespace spudsim
