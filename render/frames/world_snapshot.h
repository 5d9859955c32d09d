#pragma once
// A live World as the renderer sees a results file (results_frames.h): the templates and parts once,
// and the current state as one frame. For the preview, which draws a scene before anything runs.
#include "core/world.h"
#include "render/frames/results_frames.h"

namespace spudsim {

// The model's templates (spheres) and part meshes; a part `moves` unless its motion is static.
ResultsGeometry world_geometry(const Model& model);

// The world's clumps and part poses now.
FrameState world_frame(const World& world);

}  // namespace spudsim
