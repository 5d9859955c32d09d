#pragma once
// Draws one frame's 3-D scene with legacy fixed-function OpenGL into the current context.
// - Each potato as its template's spheres: a display list of a unit sphere, scaled and moved per sphere,
//   Gouraud shaded from per-vertex normals; of 80, 320 or 1280 triangles by the sphere's size on screen,
//   so an outline is never off by more than 0.8 pixel and the device's 3100 spheres cost no more than
//   that needs. Or, where its template has a surface (--potatoes mesh), as that mesh, one display list per
//   template, Gouraud shaded from area-weighted vertex normals (a potato is smooth: flat facets would
//   show its tessellation), at the clump's pose.
// - Each part mesh at its pose: flat shaded grey, see-through by default so the potatoes inside the seed
//   box show, with its feature edges drawn as dark lines so sheet-metal parts read at any opacity;
//   moving parts (the spoons) darker and nearly opaque.
// - Two directional lights fixed to the camera (a key light from the upper left, a weaker fill from the
//   lower right), so every view is lit alike.
// - Polylines in world space (stream-display trajectories, sensor-zone boxes), unlit, after the parts:
//   depth-tested against the potatoes and the moving parts, which hide them, but not against the
//   see-through static walls, which they show through in full colour; square dots at their points where
//   asked (the chain's joints).
#include <vector>

#include "render/frames/camera.h"
#include "render/frames/colour_map.h"
#include "render/frames/results_frames.h"

namespace spudsim {

struct DrawStyle {
  Rgb background{1.0, 1.0, 1.0};
  Rgb part_colour{0.70, 0.72, 0.76};
  Rgb edge_colour{0.25, 0.27, 0.30};
  double part_opacity = 0.35;  // 1: opaque parts; below 1 blended over the potatoes; 0: edges only
  // Moving parts (the spoons) are small and carry the seeds: drawn darker and nearly opaque so they read
  // against the see-through boxes behind them.
  Rgb moving_part_colour{0.45, 0.50, 0.62};
  double moving_part_opacity = 0.85;
  double edge_width = 1.0;  // pixels
  double line_width = 2.0;  // pixels, of the polylines
};

// A line through `points` (m, world), coloured colours[i] at points[i] and blended linearly between
// (colours.size() == points.size()); a single point draws nothing.
struct Polyline {
  std::vector<Vec3> points;
  std::vector<Rgb> colours;
  double dot_size = 0.0;  // pixels: > 0 draws a square dot of this side at every point, in its colour
};

class SceneDrawer {
 public:
  // Builds the display lists (the unit sphere, each template's surface, each part's faces and feature
  // edges) in the current context, which must outlive this drawer.
  explicit SceneDrawer(const ResultsGeometry& geometry);
  ~SceneDrawer();
  SceneDrawer(const SceneDrawer&) = delete;
  SceneDrawer& operator=(const SceneDrawer&) = delete;

  // Clears the buffers and draws `frame`, clump i in colours[i], and then `lines`, seen by `camera` with
  // `clip`, into the whole width x height buffer.
  void draw(const FrameState& frame, const std::vector<Rgb>& colours, const Camera& camera, const ClipRange& clip,
            int width, int height, const DrawStyle& style, const std::vector<Polyline>& lines = {}) const;

 private:
  // The stages of draw(), in its order.
  void set_up_view(const Camera& camera, const ClipRange& clip, int width, int height, const DrawStyle& style) const;
  void draw_potatoes(const FrameState& frame, const std::vector<Rgb>& colours, const Camera& camera, int height) const;
  void draw_parts(const FrameState& frame, const DrawStyle& style) const;
  void draw_lines(const std::vector<Polyline>& lines, const DrawStyle& style) const;
  const ResultsGeometry& geometry_;
  std::vector<unsigned> sphere_lists_;             // unit spheres of subdivision 1, 2, 3
  std::vector<unsigned> surface_lists_;            // one per template; 0 where it has no surface
  std::vector<unsigned> face_lists_, edge_lists_;  // one per part
};

}  // namespace spudsim
