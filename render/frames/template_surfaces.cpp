#include "render/frames/template_surfaces.h"

#include <cmath>
#include <filesystem>

#include "device/potato_shapes.h"
#include "io/mesh_loader.h"
#include "io/scene_overrides.h"
#include "io/scene_sections.h"

namespace spudsim {

namespace {

// m: the stored spheres are the scene's, written as doubles, so they agree to rounding at most.
constexpr double kSphereTolerance = 1e-9;

bool same_spheres(const std::vector<Sphere>& a, const std::vector<Sphere>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if ((a[i].centre - b[i].centre).norm() > kSphereTolerance || std::abs(a[i].radius - b[i].radius) > kSphereTolerance)
      return false;
  return true;
}

// The template's mesh in the frame it was given in, before any size variant's scaling. The scene was
// checked when it loaded, so the fields are known good. Throws MeshError for a file it cannot read now.
TriangleMesh given_mesh(const Field& f, const std::string& scene_file) {
  if (f.has("shape")) {
    const PotatoShape shape = kPotatoShapes[f.at("shape").choice({"round", "oval", "irregular"})];
    PotatoDimensions d = paper_shape_dimensions(shape);
    if (const auto dims = f.get("dimensions")) {
      const Vec3 v = dims->vec3();
      d = PotatoDimensions{v.x(), v.y(), v.z()};
    }
    const int resolution = f.has("resolution") ? int(f.at("resolution").integer()) : 10;  // scene_templates.cpp's
    return make_potato_mesh(shape, d, resolution);
  }
  const Field mesh = f.at("mesh");
  std::filesystem::path path(mesh.at("file").text());
  if (path.is_relative()) path = std::filesystem::path(scene_file).parent_path() / path;
  const double unit = mesh.has("unit") ? read_length_unit(mesh.at("unit")) : 1.0;
  const double scale = mesh.has("scale") ? mesh.at("scale").positive() : 1.0;
  return load_mesh(path.string(), unit * scale).mesh;
}

// A size variant's per-axis factor about the mesh's bounding-box centre (1 for a template without
// variants), from the scene's fill report of that name.
Vec3 variant_scale(const Scene& scene, const std::string& name) {
  for (const TemplateFillReport& r : scene.template_fills)
    if (r.name == name) return r.scale;
  return Vec3::Ones();
}

TemplateSurface surface_of(const Scene& scene, const Field& templates, const TemplateShape& shape) {
  const ClumpTemplate* clump = nullptr;
  for (const ClumpTemplate& t : scene.model.templates)
    if (t.name == shape.name) clump = &t;
  if (clump == nullptr) return {{}, "the scene has no template of that name"};
  if (!same_spheres(clump->spheres, shape.spheres))
    return {{}, "the scene gives it other spheres than the results file"};
  const Field f = templates.at(shape.name.substr(0, shape.name.find('#')));  // NAME#k: a variant of NAME
  if (f.has("spheres")) return {{}, "given as spheres, it has no surface"};
  TemplateSurface out;
  try {
    out.mesh = given_mesh(f, scene.file);
  } catch (const MeshError& e) {
    return {{}, e.what()};
  }
  const Bounds b = bounding_box(out.mesh);
  const Vec3 centre = 0.5 * (b.lo + b.hi), s = variant_scale(scene, shape.name);
  for (Vec3& v : out.mesh.vertices) v = clump->input_from_body.to_local(centre + s.cwiseProduct(v - centre));
  return out;
}

}  // namespace

std::vector<TemplateSurface> template_surfaces(const Scene& scene, const std::vector<TemplateShape>& templates) {
  // The templates section as it was read: the text with the run's overrides.
  YAML::Node root = YAML::Load(scene.text);
  SceneSource source{scene.file, {}};
  apply_overrides(root, scene.overrides, source);
  const Field top(root, "", source);
  const std::optional<Field> section = top.get("templates");
  std::vector<TemplateSurface> out;
  for (const TemplateShape& t : templates)
    out.push_back(section ? surface_of(scene, *section, t) : TemplateSurface{{}, "the scene has no templates section"});
  return out;
}

}  // namespace spudsim
