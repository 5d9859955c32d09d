#include "render/frames/scene_extras.h"

#include "render/frames/chain_lines.h"
#include "render/render_error.h"

namespace spudsim {

namespace {

void warn(const MessageSink& on_message, const std::string& line) {
  if (on_message) on_message(line);
}

// The file's surfaces into `geometry`; the templates it holds none for keep their spheres, with one line
// naming them. A file holding some surfaces was written with them, so the rest were given as spheres; one
// holding none may be older than the surfaces too.
void attach_surfaces(ResultsGeometry& geometry, const std::vector<TriangleMesh>& surfaces,
                     const MessageSink& on_message) {
  bool any = false;
  for (const TriangleMesh& s : surfaces) any = any || !s.triangles.empty();
  std::string names;
  for (std::size_t k = 0; k < geometry.templates.size(); ++k) {
    if (k < surfaces.size() && !surfaces[k].triangles.empty()) {
      geometry.templates[k].surface = surfaces[k];
      continue;
    }
    names += (names.empty() ? "" : ", ") + geometry.templates[k].name;
  }
  if (names.empty()) return;
  warn(on_message, "--potatoes mesh: " + names + " drawn as spheres: " +
                       (any ? std::string("given as spheres, it has no surface")
                            : std::string("the results file holds no surfaces (templates given as spheres, or a "
                                          "file written before surfaces were kept)")));
}

}  // namespace

PotatoLook parse_potato_look(const std::string& word) {
  if (word == "spheres") return PotatoLook::kSpheres;
  if (word == "mesh") return PotatoLook::kMesh;
  throw RenderError("--potatoes " + word +
                    ": expected spheres (each potato as its template's spheres) or mesh (as "
                    "its surface mesh)");
}

std::vector<Polyline> SceneExtras::chain_at(const FrameState& frame, const DrawStyle& style) const {
  if (frame.chain_joints.empty()) return {};
  // 5-pixel dots on 2-pixel lines at 720 rows
  return {chain_polyline(frame.chain_joints, 2.0 * style.line_width + 1.0)};
}

SceneExtras scene_extras(const ResultsFrames& results, PotatoLook look, const MessageSink& on_message) {
  SceneExtras out;
  out.geometry = results.geometry();
  if (look == PotatoLook::kMesh) attach_surfaces(out.geometry, results.surfaces(), on_message);
  if (results.metering() && !results.has_chain_joints())
    warn(on_message, "chain not drawn: " + results.path() +
                         " holds no chain joints (/frames/NNNNNN/chain_joints: a file written before they were kept)");
  return out;
}

}  // namespace spudsim
