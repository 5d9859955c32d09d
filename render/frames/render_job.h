#pragma once
// `spudsim render`'s work, apart from its command line: choose the frames, frame one camera for all of
// them (so a sequence does not jump), render each and write DIR/frame_tSS.SSSs.png. In render/ so the
// tests can drive it whole. The checks and set-up here (style, camera, folder, the chosen frames read
// once) serve the stream display, the video and the preview too (stream_display.h, video_job.h,
// app/scene_preview.h), so every picture of a run takes the same options the same way.
#include <Eigen/Geometry>

#include <functional>
#include <string>
#include <vector>

#include "render/frames/camera.h"
#include "render/frames/frame_renderer.h"
#include "render/frames/frame_selection.h"
#include "render/frames/results_frames.h"
#include "render/frames/scene_extras.h"

namespace spudsim {

struct RenderRequest {
  std::string results;                    // results.h5, opened read-only
  std::string out_dir;                    // created if missing
  std::vector<double> times;              // s; empty: every saved frame
  std::string view = "main";              // main, side or left (camera.h); ignored when `camera` is set
  std::string camera;                     // free camera, "eye=x,y,z;target=x,y,z;fov=30" (camera.h)
  bool orthographic = false;              // the preset views without perspective
  std::string colour = "speed";           // speed, shape or id
  double speed_lo = 0.0, speed_hi = 2.0;  // m/s
  double part_opacity = 0.35;             // 0 (edges only) to 1 (opaque)
  int width = 1280, height = 720;         // pixels
  std::string potatoes = "spheres";       // spheres, or mesh: each potato as its surface (scene_extras.h)
};

struct RenderedFrame {
  double requested = 0.0;  // s
  double time = 0.0;       // s, of the frame drawn
  std::string path;        // the PNG written
  double seconds = 0.0;    // wall time to draw it and write the file
};

// "1280x720" -> width, height; RenderError naming the text otherwise.
void parse_size(const std::string& text, int& width, int& height);

// The request's colouring, speed range and part opacity as a style (line width by image height).
// Throws RenderError naming the bad option.
RenderStyle request_style(const RenderRequest& request);
// The request's free camera, or its preset view framed to `bounds` (non-empty). Throws RenderError for
// a bad --view or --camera.
Camera request_camera(const RenderRequest& request, const Eigen::AlignedBox3d& bounds);
// Creates `dir` (and its parents) if missing. Throws RenderError naming it when it cannot be made.
void make_output_folder(const std::string& dir);

// The chosen frames read once, with the box around everything in them (parts and potatoes, as drawn with
// `geometry`: the file's, or with surfaces), so one camera and clip range serve the whole sequence.
// Throws RenderError when that box is empty.
struct ChosenFrames {
  std::vector<FrameState> frames;  // one per choice, in order
  Eigen::AlignedBox3d bounds;
};
ChosenFrames read_chosen_frames(const ResultsFrames& results, const ResultsGeometry& geometry,
                                const std::vector<FrameChoice>& choices);

// The file name of the frame at `time` (s): "frame_t03.000s.png"; times from 100 s on take more digits.
std::string frame_file_name(double time);

// Renders the nearest saved frame of every requested time into DIR/frame_file_name(requested time) (every
// frame, named by its own time, when no times are given), with the chain of a metering run and, with
// potatoes = "mesh", the potatoes' surfaces (scene_extras.h). `on_message` gets one line per file
// written, one per requested time whose nearest frame is more than half an output interval away, and
// scene_extras' warnings. Throws RenderError
// for bad input (the message names the file, the time and the run's range, or the path) before anything
// is written; a write that fails later names its path.
std::vector<RenderedFrame> render_frames(const RenderRequest& request,
                                         const std::function<void(const std::string&)>& on_message);

}  // namespace spudsim
