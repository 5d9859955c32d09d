#pragma once
// The stream display of the paper's Figs 12 and 14: the path of every potato over a time window, as a
// line through its centre at each saved frame in the window, coloured by its speed there (the frames'
// EDEM-like map and colour bar, blended along each segment), drawn over the device parts as they stand
// at the window's last frame (no potatoes; the chain of a metering run as it stands then), from the
// request's view.
//
// The lines join the saved positions straight: with frames every 0.1 s a seed falling at 2 m/s moves
// 0.2 m between them, so fast paths are polygons, honest about what was saved (a curve through them
// would invent the motion between frames, bounces included).
#include <Eigen/Geometry>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "render/frames/render_job.h"

namespace spudsim {

struct StreamWindow {
  double t0 = 0.0, t1 = 0.0;  // s, t1 > t0
  // Only the potatoes whose centre is inside this box (m, world) at the window's first frame; none:
  // every potato.
  std::optional<Eigen::AlignedBox3d> zone;
};

struct Trajectory {
  std::uint64_t id = 0;        // seed id
  std::vector<Vec3> points;    // m, centre of mass at each frame it is in, in time order
  std::vector<double> speeds;  // m/s, one per point
};

// Indices of the frames whose times lie in [t0, t1], each end widened by 1 % of `interval` (frame times
// fall on whole steps: the frame "at 8 s" may be at 8.00005 s). Throws RenderError for t1 <= t0 and for
// a window holding no frame (naming the window and the run's range).
std::vector<std::size_t> window_frames(const std::vector<double>& times, double interval, const StreamWindow& window);

// The paths of the potatoes through `frames` (indices, in time order), in the order the potatoes first
// appear; a potato removed (the outlet) or added (a fill) part way has the points of the frames it is in.
// With a zone, only those inside it at frames.front().
std::vector<Trajectory> collect_trajectories(const ResultsFrames& results, const std::vector<std::size_t>& frames,
                                             const std::optional<Eigen::AlignedBox3d>& zone);

// Each trajectory as a polyline coloured by speed in [lo, hi] (m/s).
std::vector<Polyline> speed_polylines(const std::vector<Trajectory>& paths, double lo, double hi);

// "stream_t06.000-08.000s.png": the window's ends as frame_file_name writes a time.
std::string stream_file_name(double t0, double t1);

struct StreamResult {
  std::string path;              // the PNG written
  std::size_t frames = 0;        // saved frames in the window
  std::size_t trajectories = 0;  // potatoes drawn
  double seconds = 0.0;          // wall time, reading the frames included
};

// Writes request.out_dir/stream_file_name(t0, t1) from request.results (request.times and colour are
// not used: the lines are coloured by speed). Throws RenderError for bad input before anything is
// written, and naming the path when the write fails.
StreamResult render_stream(const RenderRequest& request, const StreamWindow& window,
                           const std::function<void(const std::string&)>& on_message);

}  // namespace spudsim
