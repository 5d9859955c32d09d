// `templates:` section: clump shapes, built with make_clump_template (mass and inertia from the spheres):
// spheres as written, or a closed mesh (a file or a built-in potato shape) filled with spheres by
// fill_with_spheres, optionally in K randomly scaled size variants.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <random>
#include <sstream>
#include <stdexcept>

#include "core/clump_template.h"
#include "core/packing.h"
#include "device/potato_shapes.h"
#include "device/sphere_fill.h"
#include "io/hash.h"
#include "io/mesh_loader.h"
#include "io/scene_sections.h"

namespace spudsim {

double read_length_unit(const Field& unit) {
  static constexpr double kMetresPerUnit[] = {1.0, 1e-3, 1e-2};
  return kMetresPerUnit[unit.choice({"m", "mm", "cm"})];
}

namespace {

// XORed into simulation.seed for the size variants' stream, so it is not the run's own stream ("SPUDSIZE").
constexpr std::uint64_t kSizeSeedXor = 0x5350554453495a45ull;

std::string number_text(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// simulation.seed (0 if absent), read ahead of `simulation:` because the size variants need it.
std::uint64_t peek_seed(const Field& top) {
  const auto simulation = top.get("simulation");
  if (!simulation || !simulation->is_map()) return 0;
  const auto seed = simulation->get("seed");
  return seed ? seed->unsigned_integer() : 0;
}

// Standard normal truncated at +-2: Marsaglia's polar method on the top 53 bits of the raw draws (no
// implementation-defined std::normal_distribution), the second variate discarded; redrawn while |z| > 2.
double truncated_normal(std::mt19937_64& rng) {
  for (;;) {
    double u, v, s;
    do {
      u = 2.0 * uniform01(rng) - 1.0;
      v = 2.0 * uniform01(rng) - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double z = u * std::sqrt(-2.0 * std::log(s) / s);
    if (std::abs(z) <= 2.0) return z;
  }
}

struct FillChoice {
  int spheres = 0;
  SphereFillOptions options;
  bool match_mass = true;
};

FillChoice read_fill_choice(const Field& fill) {
  fill.allow_only({"spheres", "cell", "radius_scale", "match_mass"});
  FillChoice c;
  const Field n = fill.at("spheres");
  const long long k = n.integer();
  if (k < 1 || k > 1000) n.fail("expected a whole number of spheres in [1, 1000], got " + n.text());
  c.spheres = int(k);
  if (const auto cell = fill.get("cell")) c.options.cell = cell->positive();  // m
  if (const auto scale = fill.get("radius_scale")) c.options.radius_scale = scale->positive();
  if (const auto match = fill.get("match_mass")) c.match_mass = match->boolean();
  return c;
}

// `mesh: {file, unit, scale}` of a template: loaded, and checked closed (fill_with_spheres needs an inside).
TriangleMesh read_template_mesh(const Field& mesh, std::string& source) {
  mesh.allow_only({"file", "unit", "scale"});
  const Field file = mesh.at("file");
  std::filesystem::path path(file.text());
  if (path.is_relative()) path = std::filesystem::path(mesh.source().file).parent_path() / path;
  const double unit = mesh.has("unit") ? read_length_unit(mesh.at("unit")) : 1.0;
  const double scale = mesh.has("scale") ? mesh.at("scale").positive() : 1.0;
  source = path.string();
  TriangleMesh m;
  try {
    m = load_mesh(source, unit * scale).mesh;
  } catch (const MeshError& e) {
    file.fail(e.what());
  }
  const std::string defect = manifold_defect(m);
  if (!defect.empty())
    file.fail("mesh file " + source + " is not a closed, consistently wound surface (" + defect +
              "); a template's mesh must be closed to be filled with spheres");
  return m;
}

// `shape:`, `dimensions:` and `resolution:` of a template: the built-in potato mesh.
TriangleMesh read_template_shape(const Field& f, std::string& source) {
  const Field shape_field = f.at("shape");
  const PotatoShape shape = kPotatoShapes[shape_field.choice({"round", "oval", "irregular"})];
  PotatoDimensions d = paper_shape_dimensions(shape);
  if (const auto dims = f.get("dimensions")) {
    const std::vector<Field> items = dims->items();
    if (items.size() != 3) dims->fail("expected [L, W, T] in m, 3 numbers > 0");
    double v[3];
    for (int a = 0; a < 3; ++a) {
      v[a] = items[std::size_t(a)].number();
      if (!(v[a] > 0.0))
        items[std::size_t(a)].fail("expected a dimension [L, W, T] > 0 in m, got " + items[std::size_t(a)].text());
    }
    d = PotatoDimensions{v[0], v[1], v[2]};
  }
  int resolution = 10;
  if (const auto r = f.get("resolution")) {
    const long long n = r->integer();
    if (n < 2 || n > 100) r->fail("expected a whole number in [2, 100], got " + r->text());
    resolution = int(n);
  }
  source = std::string("shape ") + potato_shape_name(shape);
  return make_potato_mesh(shape, d, resolution);
}

// The mesh scaled per axis by `s` about its bounding-box centre.
TriangleMesh scaled_mesh(const TriangleMesh& mesh, const Vec3& s) {
  const Bounds b = bounding_box(mesh);
  const Vec3 centre = 0.5 * (b.lo + b.hi);
  TriangleMesh out = mesh;
  for (Vec3& v : out.vertices) v = centre + s.cwiseProduct(v - centre);
  return out;
}

// fill_with_spheres is deterministic and costs a good part of a second a template, and a process that loads
// many scenes (a sweep's planning, calibration, the fuzzer) loads the same potatoes again and again: the
// fills already made in this process are kept, keyed by every bit of their inputs.
SphereFill cached_fill(const TriangleMesh& mesh, int spheres, const SphereFillOptions& options) {
  Fnv1a h;
  h.u64(mesh.vertices.size());
  h.bytes(mesh.vertices.data(), mesh.vertices.size() * sizeof(Vec3));
  h.u64(mesh.triangles.size());
  h.bytes(mesh.triangles.data(), mesh.triangles.size() * sizeof(mesh.triangles[0]));
  h.u64(std::uint64_t(spheres));
  h.bytes(&options.cell, sizeof options.cell);
  h.bytes(&options.radius_scale, sizeof options.radius_scale);
  h.bytes(&options.mass_options.cells_per_min_radius, sizeof options.mass_options.cells_per_min_radius);
  h.bytes(&options.mass_options.max_point_tests, sizeof options.mass_options.max_point_tests);
  h.bytes(&options.max_mass_grid, sizeof options.max_mass_grid);
  static std::mutex mutex;
  static std::map<std::uint64_t, SphereFill> fills;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (const auto it = fills.find(h.value()); it != fills.end()) return it->second;
  }
  SphereFill fill = fill_with_spheres(mesh, spheres, options);
  const std::lock_guard<std::mutex> lock(mutex);
  if (fills.size() >= 64) fills.clear();  // a bound on memory; 64 fills is some 100 kB
  fills.emplace(h.value(), fill);
  return fill;
}

// Fills `mesh` and builds the template; with match_mass its mass is density x the mesh volume.
ClumpTemplate filled_template(const std::string& name, const TriangleMesh& mesh, const FillChoice& choice,
                              double density, int material, const Field& fill_field, TemplateFillReport& report) {
  SphereFill fill;
  try {
    fill = cached_fill(mesh, choice.spheres, choice.options);
  } catch (const std::invalid_argument& e) {
    fill_field.fail(std::string("cannot fill the mesh: ") + e.what());
  }
  ClumpTemplate t = make_clump_template(name, fill.spheres, density, material);
  report.name = name;
  const Bounds b = bounding_box(mesh);
  report.dimensions = b.hi - b.lo;
  report.fill = fill.report;
  report.density = density;
  report.density_scale = 1.0;
  if (choice.match_mass) {
    // The template's own integration of the union (t.volume), not the report's coarser one: exact mass.
    const double k = fill.report.mesh_volume / t.volume;
    t.mass = density * fill.report.mesh_volume;
    t.principal_inertia *= k;
    report.density = density * k;
    report.density_scale = k;
  }
  return t;
}

}  // namespace

void read_templates(const Field& templates, const Field& top, Model& model,
                    std::vector<TemplateFillReport>& fill_reports) {
  std::vector<int> materials_so_far;  // of earlier templates: every pair of clump materials must interact
  std::mt19937_64 size_rng(peek_seed(top) ^ kSizeSeedXor);  // the size variants' factors, in file order
  for (const auto& [name, f] : templates.entries()) {
    f.allow_only({"material", "density", "unit", "spheres", "mesh", "shape", "dimensions", "resolution", "fill",
                  "size_sd", "size_variants"});
    if (name.find('#') != std::string::npos)
      f.fail("a template name may not contain '#' (NAME#k names the size variants of NAME)");
    const Field material_field = f.at("material");
    const int material = read_material_name(material_field, model.materials);
    const double density =
        f.has("density") ? f.at("density").positive() : model.materials.material(std::size_t(material)).density;
    materials_so_far.push_back(material);
    require_interactions(material_field, material, materials_so_far, model.materials);

    const int kinds = int(f.has("spheres")) + int(f.has("mesh")) + int(f.has("shape"));
    if (kinds != 1)
      f.fail(std::string(kinds == 0 ? "missing the clump's shape" : "more than one shape given") +
             ": expected exactly one of spheres (a list [[x, y, z, r], ...]), mesh (a closed mesh file to fill) or "
             "shape (round, oval or irregular, to fill)");

    if (f.has("spheres")) {
      for (const char* key : {"dimensions", "resolution", "fill", "size_sd", "size_variants"})
        if (const auto k = f.get(key))
          k->fail(std::string(key) + " applies to a mesh or shape template (one that is filled), not to spheres");
      const double unit = f.has("unit") ? read_length_unit(f.at("unit")) : 1.0;
      const Field list = f.at("spheres");
      std::vector<Sphere> spheres;
      for (const Field& item : list.items()) {
        const std::vector<double> v = item.numbers(4);
        if (!(v[3] > 0.0))
          item.fail("expected a sphere [x, y, z, r] with radius r > 0, got r = " + item.items()[3].text());
        spheres.push_back(Sphere{unit * Vec3(v[0], v[1], v[2]), unit * v[3]});
      }
      if (spheres.empty()) list.fail("expected at least one sphere [x, y, z, r]");
      try {
        model.templates.push_back(make_clump_template(name, spheres, density, material));
      } catch (const std::invalid_argument& e) {
        f.fail(e.what());  // the checks above should make this unreachable
      }
      continue;
    }

    // A mesh to fill: a file or a built-in shape.
    if (const auto u = f.get("unit"))
      u->fail("unit applies to spheres only (a mesh file has mesh.unit; shape dimensions are in m)");
    std::string source;
    TriangleMesh mesh;
    if (f.has("mesh")) {
      for (const char* key : {"dimensions", "resolution"})
        if (const auto k = f.get(key)) k->fail(std::string(key) + " applies to a built-in shape, not to a mesh file");
      mesh = read_template_mesh(f.at("mesh"), source);
    } else {
      mesh = read_template_shape(f, source);
    }
    const Field fill_field = f.at("fill");
    const FillChoice choice = read_fill_choice(fill_field);

    const auto sd_field = f.get("size_sd"), variants_field = f.get("size_variants");
    if (bool(sd_field) != bool(variants_field))
      (sd_field ? *sd_field : *variants_field)
          .fail(
              "size_sd and size_variants go together: expected both (size_sd: [sL, sW, sT] in m, size_variants: K) "
              "or neither");
    if (!sd_field) {
      TemplateFillReport report;
      report.source = source;
      model.templates.push_back(filled_template(name, mesh, choice, density, material, fill_field, report));
      fill_reports.push_back(report);
      continue;
    }

    const Bounds b = bounding_box(mesh);
    const Vec3 dims = b.hi - b.lo;
    const std::vector<Field> sd_items = sd_field->items();
    if (sd_items.size() != 3) sd_field->fail("expected [sL, sW, sT] in m, 3 numbers >= 0");
    Vec3 sd;
    for (int a = 0; a < 3; ++a) {
      sd[a] = sd_items[std::size_t(a)].non_negative();
      if (!(sd[a] < 0.5 * dims[a]))  // a factor 1 - 2 sd / D must stay > 0
        sd_items[std::size_t(a)].fail("expected a standard deviation below half the dimension (" +
                                      number_text(0.5 * dims[a]) + " m), got " + sd_items[std::size_t(a)].text());
    }
    const long long k = variants_field->integer();
    if (k < 1 || k > 1000) variants_field->fail("expected a whole number in [1, 1000], got " + variants_field->text());
    for (int v = 0; v < int(k); ++v) {
      Vec3 s;
      for (int a = 0; a < 3; ++a) s[a] = 1.0 + truncated_normal(size_rng) * sd[a] / dims[a];
      TemplateFillReport report;
      report.source = source;
      model.templates.push_back(filled_template(name + "#" + std::to_string(v), scaled_mesh(mesh, s), choice, density,
                                                material, fill_field, report));
      report.scale = s;
      fill_reports.push_back(report);
    }
  }
}

}  // namespace spudsim
