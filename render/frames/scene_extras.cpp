#include "render/frames/scene_extras.h"

#include <map>
#include <sstream>

#include "render/frames/chain_lines.h"
#include "render/frames/results_scene.h"
#include "render/frames/template_surfaces.h"
#include "render/render_error.h"

namespace spudsim {

namespace {

// m: the rebuilt spoon against the file's, both from the same motion at the same time.
constexpr double kSpoonTolerance = 1e-6;

void warn(const MessageSink& on_message, const std::string& line) {
  if (on_message) on_message(line);
}

// Surfaces into `geometry` where they were rebuilt; for the rest, one line per reason naming the
// templates it applies to (a run's size variants usually share one).
void attach_surfaces(ResultsGeometry& geometry, const std::vector<TemplateSurface>& surfaces,
                     const MessageSink& on_message) {
  std::map<std::string, std::string> names_by_reason;  // std::map: the lines in a fixed order
  for (std::size_t k = 0; k < surfaces.size(); ++k) {
    if (surfaces[k].missing.empty()) {
      geometry.templates[k].surface = surfaces[k].mesh;
      continue;
    }
    std::string& names = names_by_reason[surfaces[k].missing];
    names += (names.empty() ? "" : ", ") + geometry.templates[k].name;
  }
  for (const auto& [reason, names] : names_by_reason)
    warn(on_message, "--potatoes mesh: " + names + " drawn as spheres: " + reason);
}

std::vector<TemplateSurface> all_missing(std::size_t count, const std::string& reason) {
  return std::vector<TemplateSurface>(count, TemplateSurface{{}, reason});
}

// Why the rebuilt device's first spoon is not where the file has it in `frame` ("" when it is).
std::string spoon_mismatch(const MeteringDevice& device, const Model& model, const ResultsGeometry& geometry,
                           const FrameState& frame) {
  if (device.spoon_parts.empty()) return "";
  const std::size_t k = std::size_t(device.spoon_parts[0]);
  if (k >= geometry.parts.size() || geometry.parts[k].name != model.parts[k].name)
    return "the rebuilt scene's parts are not the results file's";
  const Vec3 rebuilt = device.spoon_motions[0]->pose_at(frame.time).position;
  if ((rebuilt - frame.parts[k].position).norm() <= kSpoonTolerance) return "";
  std::ostringstream m;
  m << "the rebuilt chain puts " << geometry.parts[k].name << " " << (rebuilt - frame.parts[k].position).norm()
    << " m from where the results file has it at t = " << frame.time << " s";
  return m.str();
}

}  // namespace

PotatoLook parse_potato_look(const std::string& word) {
  if (word == "spheres") return PotatoLook::kSpheres;
  if (word == "mesh") return PotatoLook::kMesh;
  throw RenderError("--potatoes " + word +
                    ": expected spheres (each potato as its template's spheres) or mesh (as "
                    "its surface mesh)");
}

std::vector<Polyline> SceneExtras::chain_at(double t, const DrawStyle& style) const {
  if (!device) return {};
  return {chain_polyline(*device, t, 2.0 * style.line_width + 1.0)};  // 5-pixel dots on 2-pixel lines at 720 rows
}

SceneExtras scene_extras(const ResultsFrames& results, PotatoLook look, const MessageSink& on_message) {
  SceneExtras out;
  out.geometry = results.geometry();
  const bool chain = has_device_section(results.scene());
  if (look == PotatoLook::kSpheres && !chain) return out;  // nothing needs the scene
  std::optional<Scene> scene;
  std::string failure;
  try {
    scene = rebuild_scene(results.scene());
  } catch (const RenderError& e) {
    failure = e.what();
  }
  if (look == PotatoLook::kMesh)
    attach_surfaces(out.geometry,
                    scene ? template_surfaces(*scene, out.geometry.templates)
                          : all_missing(out.geometry.templates.size(), "cannot rebuild the run's scene: " + failure),
                    on_message);
  if (!chain) return out;
  if (!scene) {
    warn(on_message, "chain not drawn: cannot rebuild the run's scene: " + failure);
  } else if (!scene->device) {
    warn(on_message, "chain not drawn: the rebuilt scene has no device");
  } else if (const std::string why = spoon_mismatch(*scene->device, scene->model, out.geometry, results.frame(0));
             !why.empty()) {
    warn(on_message, "chain not drawn: " + why);
  } else {
    out.device = scene->device;
  }
  return out;
}

SceneExtras scene_extras(const Scene& scene, ResultsGeometry geometry, PotatoLook look, const MessageSink& on_message) {
  SceneExtras out;
  out.geometry = std::move(geometry);
  if (look == PotatoLook::kMesh)
    attach_surfaces(out.geometry, template_surfaces(scene, out.geometry.templates), on_message);
  out.device = scene.device;
  return out;
}

}  // namespace spudsim
