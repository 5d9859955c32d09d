#pragma once
// The roller chain of a metering run (only the spoons riding on it are parts): the polygon of its link
// joints at a frame, as the results file keeps them (/frames/NNNNNN/chain_joints, computed by
// device/chain_joints.h when the frame was written), drawn as a dark closed polyline with a dot at every
// joint. Each link is then the chord between two joints, on the sprockets as well.
#include <vector>

#include "core/math_types.h"
#include "render/frames/scene_drawer.h"

namespace spudsim {

// Darker than the parts' edges (edge_colour), so the chain reads over the chain racks that run beside it.
constexpr Rgb kChainColour{0.08, 0.08, 0.10};

// The chain through `joints` (m, in link order) as one closed polyline in kChainColour, its joints dotted
// (dot_size pixels); no points for no joints.
Polyline chain_polyline(const std::vector<Vec3>& joints, double dot_size);

}  // namespace spudsim
