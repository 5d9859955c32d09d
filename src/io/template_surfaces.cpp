#include "io/template_surfaces.h"

#include <filesystem>
#include <map>

#include "device/potato_shapes.h"
#include "io/mesh_loader.h"
#include "io/scene_overrides.h"
#include "io/scene_sections.h"

namespace spudsim {

namespace {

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

// A template's given mesh, or why there is none; read once per NAME (its size variants share it).
struct GivenMesh {
  TriangleMesh mesh;
  std::string missing;
};

TemplateSurface surface_of(const Scene& scene, const Field& templates, const ClumpTemplate& clump,
                           std::map<std::string, GivenMesh>& given) {
  const std::string base = clump.name.substr(0, clump.name.find('#'));  // NAME#k: a variant of NAME
  const std::optional<Field> f = templates.get(base);
  if (!f) return {{}, "the scene's text has no template of that name"};
  if (f->has("spheres")) return {{}, "given as spheres, it has no surface"};
  auto at = given.find(base);
  if (at == given.end()) {
    GivenMesh g;
    try {
      g.mesh = given_mesh(*f, scene.file);
    } catch (const MeshError& e) {
      g.missing = e.what();
    }
    at = given.emplace(base, std::move(g)).first;
  }
  if (!at->second.missing.empty()) return {{}, at->second.missing};
  TemplateSurface out{at->second.mesh, ""};
  const Bounds b = bounding_box(out.mesh);
  const Vec3 centre = 0.5 * (b.lo + b.hi), s = variant_scale(scene, clump.name);
  for (Vec3& v : out.mesh.vertices) v = clump.input_from_body.to_local(centre + s.cwiseProduct(v - centre));
  return out;
}

}  // namespace

std::vector<TemplateSurface> template_surfaces(const Scene& scene) {
  const std::size_t n = scene.model.templates.size();
  try {
    // The templates section as it was read: the text with the run's overrides.
    YAML::Node root = YAML::Load(scene.text);
    SceneSource source{scene.file, {}};
    apply_overrides(root, scene.overrides, source);
    const Field top(root, "", source);
    const std::optional<Field> section = top.get("templates");
    if (!section) return std::vector<TemplateSurface>(n, TemplateSurface{{}, "the scene has no templates section"});
    std::map<std::string, GivenMesh> given;
    std::vector<TemplateSurface> out;
    for (const ClumpTemplate& t : scene.model.templates) out.push_back(surface_of(scene, *section, t, given));
    return out;
  } catch (const std::exception& e) {  // YAML's, SceneError (text that is not the scene's): no surfaces
    return std::vector<TemplateSurface>(n,
                                        TemplateSurface{{}, std::string("cannot read the scene's text: ") + e.what()});
  }
}

}  // namespace spudsim
