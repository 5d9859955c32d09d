#pragma once
// One frame of a results file to a picture: colours for the potatoes (by speed, shape or seed id), the
// 3-D pass (SceneDrawer) in an off-screen context, then the time label and colour bar or legend
// (text_overlay.h). The context and display lists are made once and serve every frame.
#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "render/frames/camera.h"
#include "render/frames/colour_map.h"
#include "render/frames/image.h"
#include "render/frames/osmesa_context.h"
#include "render/frames/results_frames.h"
#include "render/frames/scene_drawer.h"
#include "render/text/text_overlay.h"

namespace spudsim {

struct RenderStyle {
  ColourBy colour_by = ColourBy::kSpeed;
  double speed_lo = 0.0, speed_hi = 2.0;  // m/s, the ends of the speed map (hi > lo)
  DrawStyle draw;
  bool overlay = true;              // time label and colour bar / legend
  std::string label;                // replaces the time label when not empty
  std::vector<LegendEntry> legend;  // further legend rows, after the templates' (--color shape)
};

// Colour of each clump of `frame` under `style` (one per clump, in frame order).
std::vector<Rgb> clump_colours(const FrameState& frame, const RenderStyle& style);

class FrameRenderer {
 public:
  // Throws RenderError when the off-screen context cannot be made. `geometry` must outlive the renderer.
  FrameRenderer(int width, int height, const ResultsGeometry& geometry);

  // `frame` and `lines` seen by `camera`; depth is clipped to `bounds` (all that is drawn, e.g.
  // frame_bounds of the frames of a sequence, so the clip range is the same in each).
  Image render(const FrameState& frame, const Camera& camera, const Eigen::AlignedBox3d& bounds,
               const RenderStyle& style, const std::vector<Polyline>& lines = {}) const;

 private:
  OsmesaContext context_;  // first: the drawer's display lists live in it
  const ResultsGeometry& geometry_;
  SceneDrawer drawer_;
};

}  // namespace spudsim
