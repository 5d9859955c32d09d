#pragma once
// What a picture of a run draws beyond its results file, from the run's scene rebuilt once
// (results_scene.h): the potatoes' surface meshes (--potatoes mesh, template_surfaces.h) and the chain
// of a metering run (chain_lines.h). Neither is needed to show the run, so neither stops a picture: a
// template without a surface keeps its spheres and a chain that cannot be rebuilt is left out, each
// with one warning line naming it.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "device/metering_device.h"
#include "io/scene.h"
#include "render/frames/results_frames.h"
#include "render/frames/scene_drawer.h"

namespace spudsim {

enum class PotatoLook { kSpheres, kMesh };
// "spheres" or "mesh"; RenderError naming the word and the choices otherwise.
PotatoLook parse_potato_look(const std::string& word);

struct SceneExtras {
  ResultsGeometry geometry;              // the file's, with each template's surface where it was rebuilt
  std::optional<MeteringDevice> device;  // the chain, where the scene has one and it could be rebuilt
  // The chain at time t (s) in `style`'s line width, its joints dotted; none without a device.
  std::vector<Polyline> chain_at(double t, const DrawStyle& style) const;
};

using MessageSink = std::function<void(const std::string&)>;

// For a results file. The scene is rebuilt only when needed: for mesh potatoes, or for the chain when
// the stored text has a `device:` section. The rebuilt chain is checked against the file: its first
// spoon must stand where the file's first frame has it, else the chain would be drawn off the spoons.
// Warnings go to `on_message`.
SceneExtras scene_extras(const ResultsFrames& results, PotatoLook look, const MessageSink& on_message);
// For a preview: `geometry` (the scene's own, world_snapshot.h) and the loaded scene itself.
SceneExtras scene_extras(const Scene& scene, ResultsGeometry geometry, PotatoLook look, const MessageSink& on_message);

}  // namespace spudsim
