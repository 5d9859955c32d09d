#pragma once
// A look-at camera and the views of the paper's figures, framed to what is drawn.
//
// The device frame (src/device/chain_link_motion.h): the chain runs in the world's x-z plane (y = 0),
// z up (gravity -z), the seed box at the rear (-x) and the carrying box at the front (+x). Presets:
//   main  looks along +y (from the -y side) at the x-z plane: the chain loop face on, x to the right,
//         z up, as the paper's device drawings and Fig 9 show it;
//   side  looks along -x (from the front, +x) at the y-z plane: the chain edge on, the spoons' width;
//   left  an oblique view from above and to the left of the main view (the eye along (-0.5, -1, 0.6)
//         from the target, the seed-box end nearest): the parts in depth; no paper figure uses it.
// Each preset is framed so that the given box (parts and potatoes) just fills the image, with a margin.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>

#include "core/math_types.h"

namespace spudsim {

using Mat4 = Eigen::Matrix4d;

struct Camera {
  Vec3 eye = Vec3(0, -1, 0);   // m
  Vec3 target = Vec3::Zero();  // m, the point at the image centre
  Vec3 up = Vec3::UnitZ();     // projected to the image's up direction; must not be parallel to the view
  double fov = 30.0;           // deg, vertical field of view (perspective)
  bool orthographic = false;
  double ortho_height = 1.0;  // m, the visible height when orthographic
};

enum class View { kMain, kSide, kLeft };

// "main", "side" or "left"; RenderError naming the word and the choices otherwise.
View parse_view(const std::string& word);

// The preset `view` framed to `box` (non-empty) for an image of width/height `aspect`.
Camera framed_camera(View view, const Eigen::AlignedBox3d& box, double aspect, bool orthographic = false);

// A free camera from "eye=x,y,z;target=x,y,z[;up=x,y,z][;fov=deg | ;ortho=height_m]" (m, deg; fields in
// any order, spaces allowed). RenderError naming the text and the bad field otherwise.
Camera parse_camera(const std::string& text);

// Near and far clip distances (m) that keep `box` in view (and in depth-buffer precision).
struct ClipRange {
  double near = 0.01, far = 100.0;
};
ClipRange clip_range(const Camera& camera, const Eigen::AlignedBox3d& box);

// OpenGL's matrices (column vectors, camera looking down its -z): world -> eye, and eye -> clip.
Mat4 view_matrix(const Camera& camera);
Mat4 projection_matrix(const Camera& camera, double aspect, const ClipRange& clip);

// Pixels per metre of a length across the view at world point `p` in an image `height` pixels tall.
double pixels_per_metre(const Camera& camera, int height, const Vec3& p);

// Where a world point lands in a width x height image: pixel column and row from the top-left (the
// Image convention), by the same matrices the renderer uses. For tests and overlays.
Eigen::Vector2d project_to_pixel(const Camera& camera, const ClipRange& clip, int width, int height, const Vec3& p);

}  // namespace spudsim
