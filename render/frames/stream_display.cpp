#include "render/frames/stream_display.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "render/frames/png_writer.h"
#include "render/render_error.h"

namespace spudsim {

namespace {

std::string box_text(const Eigen::AlignedBox3d& b) {
  std::ostringstream m;
  m << "(" << b.min().x() << ", " << b.min().y() << ", " << b.min().z() << ") .. (" << b.max().x() << ", "
    << b.max().y() << ", " << b.max().z() << ") m";
  return m.str();
}

}  // namespace

std::vector<std::size_t> window_frames(const std::vector<double>& times, double interval, const StreamWindow& window) {
  std::ostringstream w;
  w << "--stream " << window.t0 << "," << window.t1;
  if (!(window.t1 > window.t0)) throw RenderError(w.str() + ": expected T0,T1 with T1 > T0 (s)");
  const double slack = 0.01 * interval;
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < times.size(); ++i)
    if (times[i] >= window.t0 - slack && times[i] <= window.t1 + slack) out.push_back(i);
  if (out.empty()) {
    std::ostringstream m;
    m << w.str() << ": no saved frame in this window; the run's frames span " << times.front() << " to " << times.back()
      << " s, every " << interval << " s";
    throw RenderError(m.str());
  }
  return out;
}

std::vector<Trajectory> collect_trajectories(const ResultsFrames& results, const std::vector<std::size_t>& frames,
                                             const std::optional<Eigen::AlignedBox3d>& zone) {
  std::vector<Trajectory> out;
  std::map<std::uint64_t, std::size_t> slot;  // seed id -> index in out
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const FrameState f = results.frame(frames[k]);
    for (std::size_t i = 0; i < f.id.size(); ++i) {
      auto it = slot.find(f.id[i]);
      if (it == slot.end()) {
        // With a zone the set is fixed at the first frame; without, a potato may join later (a fill).
        if (zone && (k > 0 || !zone->contains(f.position[i]))) continue;
        it = slot.emplace(f.id[i], out.size()).first;
        out.push_back({f.id[i], {}, {}});
      }
      out[it->second].points.push_back(f.position[i]);
      out[it->second].speeds.push_back(f.velocity[i].norm());
    }
  }
  return out;
}

std::vector<Polyline> speed_polylines(const std::vector<Trajectory>& paths, double lo, double hi) {
  std::vector<Polyline> out;
  out.reserve(paths.size());
  for (const Trajectory& t : paths) {
    Polyline l;
    l.points = t.points;
    for (const double v : t.speeds) l.colours.push_back(speed_map(v, lo, hi));
    out.push_back(std::move(l));
  }
  return out;
}

std::string stream_file_name(double t0, double t1) {
  char name[80];
  std::snprintf(name, sizeof name, "stream_t%06.3f-%06.3fs.png", t0, t1);
  return name;
}

StreamResult render_stream(const RenderRequest& request, const StreamWindow& window,
                           const std::function<void(const std::string&)>& on_message) {
  const auto start = std::chrono::steady_clock::now();
  const ResultsFrames results(request.results);
  RenderRequest speed = request;  // the lines are coloured by speed, whatever --color says
  speed.colour = "speed";
  RenderStyle style = request_style(speed);
  parse_view(request.view);
  parse_potato_look(request.potatoes);  // checked, though the potatoes are not drawn: a typo is still an error
  const std::vector<std::size_t> frames = window_frames(results.times(), results.output_interval(), window);
  const std::vector<Trajectory> paths = collect_trajectories(results, frames, window.zone);
  if (window.zone && paths.empty()) {
    std::ostringstream m;
    m << "--stream-zone " << box_text(*window.zone)
      << ": no potato's centre is inside it at the window's first frame (t = " << results.times()[frames.front()]
      << " s)";
    throw RenderError(m.str());
  }

  // The device at the window's last frame, without its potatoes: the lines stand for them.
  FrameState device = results.frame(frames.back());
  Eigen::AlignedBox3d bounds = frame_bounds(results.geometry(), device);  // parts and the potatoes there
  for (const Trajectory& t : paths)
    for (const Vec3& p : t.points) bounds.extend(p);
  if (bounds.isEmpty()) throw RenderError(request.results + ": the window holds no parts and no potatoes");
  device.id.clear();
  device.template_id.clear();
  device.position.clear();
  device.orientation.clear();
  device.velocity.clear();
  const Camera camera = request_camera(request, bounds);
  make_output_folder(request.out_dir);

  char label[96];
  std::snprintf(label, sizeof label, "t = %.2f - %.2f s", results.times()[frames.front()],
                results.times()[frames.back()]);
  style.label = label;
  // The potatoes are not drawn, so their look does not matter: spheres (no surfaces attached).
  const SceneExtras extras = scene_extras(results, PotatoLook::kSpheres, on_message);
  std::vector<Polyline> lines = extras.chain_at(device, style.draw);  // first: the paths are drawn over it
  const std::vector<Polyline> trajectories = speed_polylines(paths, style.speed_lo, style.speed_hi);
  lines.insert(lines.end(), trajectories.begin(), trajectories.end());
  const FrameRenderer renderer(request.width, request.height, extras.geometry);
  StreamResult r;
  r.path = (std::filesystem::path(request.out_dir) / stream_file_name(window.t0, window.t1)).string();
  write_png(r.path, renderer.render(device, camera, bounds, style, lines));
  r.frames = frames.size();
  r.trajectories = paths.size();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ostringstream m;
  m << "stream " << label << ": " << r.trajectories << " potatoes over " << r.frames << " frames -> " << r.path;
  on_message(m.str());
  return r;
}

}  // namespace spudsim
