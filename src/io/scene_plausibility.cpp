#include "io/scene_plausibility.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <set>

#include "io/mesh_loader.h"
#include "io/scene_error.h"

namespace spudsim {

namespace {

struct LengthUnit {
  const char* name;
  double metres;
};
constexpr std::array<LengthUnit, 3> kUnits{{{"mm", 1e-3}, {"cm", 1e-2}, {"m", 1.0}}};

// Four significant digits, never in exponent form for the values these messages print (20000, not 2e+04).
std::string short_number(double x) {
  char s[64];
  if (!(std::fabs(x) < 1e7) || (x != 0.0 && std::fabs(x) < 1e-6)) {
    std::snprintf(s, sizeof s, "%.3g", x);
    return s;
  }
  const int digits = x == 0.0 ? 1 : int(std::floor(std::log10(std::fabs(x)))) + 1;
  std::snprintf(s, sizeof s, "%.*f", std::clamp(4 - digits, 0, 9), x);
  std::string text = s;
  if (text.find('.') != std::string::npos) {
    text.erase(text.find_last_not_of('0') + 1);
    if (text.back() == '.') text.pop_back();
  }
  return text;
}

// "0.021 m" or "21 mm": a length as a reader would say it.
std::string length_text(double metres) {
  return metres < 0.1 ? short_number(metres * 1e3) + " mm" : short_number(metres) + " m";
}

// The unit that, written instead of `given`, brings `size` into [lo, hi]: "in mm? (`unit: mm` makes it 21 mm)";
// "" when no unit does.
std::string unit_hint(double size, const std::string& given, const std::string& unit_key, double lo, double hi) {
  double given_metres = 1.0;
  for (const LengthUnit& u : kUnits)
    if (given == u.name) given_metres = u.metres;
  for (const LengthUnit& u : kUnits) {
    if (given == u.name) continue;
    const double corrected = size / given_metres * u.metres;
    if (corrected >= lo && corrected <= hi)
      return std::string("in ") + u.name + "? (`" + unit_key + ": " + u.name + "` makes it " + length_text(corrected) +
             ")";
  }
  return "";
}

double largest_extent(const ClumpTemplate& t) {
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const Sphere& s : t.spheres) {
    lo = lo.cwiseMin(s.centre - Vec3::Constant(s.radius));
    hi = hi.cwiseMax(s.centre + Vec3::Constant(s.radius));
  }
  return t.spheres.empty() ? 0.0 : (hi - lo).maxCoeff();
}

std::string unit_of(const Field& f, const std::string& key) {
  const auto u = f.get(key);
  return u ? u->text() : "m";
}

void check_templates(const Field& top, Scene& scene, const PlausibleRanges& r) {
  const auto templates = top.get("templates");
  if (!templates) return;
  std::set<std::string> seen;  // the size variants NAME#k of one template share its field
  for (const ClumpTemplate& t : scene.model.templates) {
    const std::string name = t.name.substr(0, t.name.find('#'));
    const auto f = templates->get(name);
    if (!f || !seen.insert(name).second) continue;
    const double size = largest_extent(t);
    if (size >= r.min_potato_size && size <= r.max_potato_size) continue;
    std::string hint = "shape dimensions are in m";
    if (f->has("spheres")) {
      const std::string unit = unit_hint(size, unit_of(*f, "unit"), "unit", r.min_potato_size, r.max_potato_size);
      hint = unit.empty() ? "check the spheres" : "spheres " + unit;
    } else if (const auto mesh = f->get("mesh")) {
      const std::string unit =
          unit_hint(size, unit_of(*mesh, "unit"), "mesh.unit", r.min_potato_size, r.max_potato_size);
      hint = unit.empty() ? "check the mesh" : "a mesh file " + unit;
    }
    scene.warnings.push_back(f->warning("this clump is " + length_text(size) + " across; a potato " +
                                        (size > r.max_potato_size ? "larger than " + length_text(r.max_potato_size)
                                                                  : "smaller than " + length_text(r.min_potato_size)) +
                                        " is likely a unit mistake: " + hint));
  }
}

// The scene's field for a part: its `parts:` item by name, or the `device:` section that built it.
std::optional<Field> part_field(const Field& top, const std::string& name) {
  if (const auto parts = top.get("parts"))
    if (parts->node().IsSequence())
      for (const Field& item : parts->items())
        if (const auto n = item.get("name"); n && n->node().IsScalar() && n->text() == name) return item;
  return top.get("device");
}

void check_parts(const Field& top, Scene& scene, const PlausibleRanges& r) {
  for (const KinematicPart& part : scene.model.parts) {
    if (part.mesh.vertices.empty()) continue;
    const Bounds b = bounding_box(part.mesh);
    const double size = (b.hi - b.lo).maxCoeff();
    if (size <= r.max_part_size) continue;
    const auto f = part_field(top, part.name);
    if (!f) continue;
    std::string hint = "box, rectangle and tube are in m";
    if (const auto mesh = f->get("mesh"); mesh && mesh->has("file")) {
      const std::string unit = unit_hint(size, unit_of(*mesh, "unit"), "mesh.unit", 1e-3, r.max_part_size);
      hint = unit.empty() ? "check the mesh file" : "a mesh file " + unit;
    }
    scene.warnings.push_back(f->warning("part '" + part.name + "' is " + length_text(size) +
                                        " across; a part larger than " + length_text(r.max_part_size) +
                                        " is likely a unit mistake: " + hint));
  }
}

void check_density(const Field& density, const PlausibleRanges& r, std::vector<std::string>& warnings) {
  if (!density.node().IsScalar()) return;
  const double rho = density.number();
  if (rho >= r.min_density && rho <= r.max_density) return;
  std::string hint = "check the number";
  if (rho * 1e3 >= r.min_density && rho * 1e3 <= r.max_density)
    hint = "g/cm^3 or t/m^3 (" + short_number(rho * 1e3) + " kg/m^3 if so)";
  else if (rho * 1e-3 >= r.min_density && rho * 1e-3 <= r.max_density)
    hint = "g/m^3 (" + short_number(rho * 1e-3) + " kg/m^3 if so)";
  warnings.push_back(density.warning(short_number(rho) + " kg/m^3 is outside " + short_number(r.min_density) + "-" +
                                     short_number(r.max_density) + " kg/m^3, likely a unit mistake: " + hint));
}

void check_densities(const Field& top, Scene& scene, const PlausibleRanges& r) {
  if (const auto materials = top.get("materials"); materials && materials->is_map())
    for (const auto& [name, m] : materials->entries())
      if (m.is_map())
        if (const auto d = m.get("density")) check_density(*d, r, scene.warnings);
  if (const auto templates = top.get("templates"); templates && templates->is_map())
    for (const auto& [name, t] : templates->entries())
      if (t.is_map())
        if (const auto d = t.get("density")) check_density(*d, r, scene.warnings);
}

}  // namespace

void warn_implausible_values(const Field& top, Scene& scene, const PlausibleRanges& ranges) {
  check_densities(top, scene, ranges);
  check_templates(top, scene, ranges);
  check_parts(top, scene, ranges);
}

void refuse_warnings(const Scene& scene) {
  if (scene.warnings.empty()) return;
  std::string what = "--strict: " + std::to_string(scene.warnings.size()) +
                     (scene.warnings.size() == 1 ? " warning is" : " warnings are") + " an error:";
  for (const std::string& w : scene.warnings) what += "\n  " + w;
  throw SceneError(scene.file, 0, "", what);
}

}  // namespace spudsim
