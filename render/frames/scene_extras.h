#pragma once
// What a picture of a run draws beyond the potatoes' spheres and the parts, all from its results file:
// the potatoes' surface meshes (--potatoes mesh: /templates/<k>/surface_*) and the chain of a metering run
// (each frame's chain_joints, chain_lines.h). Neither is needed to show the run, so neither stops a
// picture: a template the file holds no surface for keeps its spheres, and a metering run's file without
// chain joints (written before they were kept) is drawn without the chain, each with one warning line.
#include <functional>
#include <string>
#include <vector>

#include "render/frames/results_frames.h"
#include "render/frames/scene_drawer.h"

namespace spudsim {

enum class PotatoLook { kSpheres, kMesh };
// "spheres" or "mesh"; RenderError naming the word and the choices otherwise.
PotatoLook parse_potato_look(const std::string& word);

struct SceneExtras {
  ResultsGeometry geometry;  // the file's, with each template's surface (--potatoes mesh) where it has one
  // The chain of `frame` (its chain_joints) in `style`'s line width, its joints dotted; none where the
  // frame holds no joints.
  std::vector<Polyline> chain_at(const FrameState& frame, const DrawStyle& style) const;
};

using MessageSink = std::function<void(const std::string&)>;

// For a results file: its geometry, with the surfaces for mesh potatoes. Warnings go to `on_message`: one
// line per reason naming the templates drawn as spheres (mesh potatoes only), and one when a metering run's
// file holds no chain joints.
SceneExtras scene_extras(const ResultsFrames& results, PotatoLook look, const MessageSink& on_message);

}  // namespace spudsim
