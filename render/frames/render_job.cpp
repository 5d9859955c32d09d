#include "render/frames/render_job.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "render/frames/png_writer.h"
#include "render/render_error.h"

namespace spudsim {

namespace fs = std::filesystem;

void parse_size(const std::string& text, int& width, int& height) {
  std::istringstream in(text);
  int w = 0, h = 0;
  char x = 0;
  if (!(in >> w >> x >> h) || (x != 'x' && x != 'X') || !(in >> std::ws).eof() || w < 1 || h < 1 || w > 16384 ||
      h > 16384)
    throw RenderError("--size " + text + ": expected WIDTHxHEIGHT in pixels, e.g. 1280x720");
  width = w;
  height = h;
}

std::string frame_file_name(double time) {
  char name[64];
  std::snprintf(name, sizeof name, "frame_t%06.3fs.png", time);
  return name;
}

RenderStyle request_style(const RenderRequest& request) {
  if (!(request.speed_hi > request.speed_lo)) throw RenderError("--speed-range: expected lo,hi with hi > lo (m/s)");
  RenderStyle style;
  style.colour_by = parse_colour_by(request.colour);
  style.speed_lo = request.speed_lo;
  style.speed_hi = request.speed_hi;
  if (!(request.part_opacity >= 0.0 && request.part_opacity <= 1.0))
    throw RenderError("--part-opacity: expected a number from 0 (edges only) to 1 (opaque)");
  style.draw.part_opacity = request.part_opacity;
  style.draw.line_width = std::max(1, request.height / 360);  // 2 pixels at 720 rows: trajectories read
  return style;
}

Camera request_camera(const RenderRequest& request, const Eigen::AlignedBox3d& bounds) {
  const View view = parse_view(request.view);  // checked even with a free camera: a typo is still an error
  const double aspect = double(request.width) / request.height;
  return request.camera.empty() ? framed_camera(view, bounds, aspect, request.orthographic)
                                : parse_camera(request.camera);
}

void make_output_folder(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw RenderError("cannot create the output folder " + dir + ": " +
                      (ec ? ec.message() : std::string("a file of that name is in the way")));
}

ChosenFrames read_chosen_frames(const ResultsFrames& results, const ResultsGeometry& geometry,
                                const std::vector<FrameChoice>& choices) {
  ChosenFrames out;
  for (const FrameChoice& c : choices) {
    out.frames.push_back(results.frame(c.index));
    out.bounds.extend(frame_bounds(geometry, out.frames.back()));
  }
  if (out.bounds.isEmpty()) throw RenderError(results.path() + ": the chosen frames hold no parts and no potatoes");
  return out;
}

std::vector<RenderedFrame> render_frames(const RenderRequest& request,
                                         const std::function<void(const std::string&)>& on_message) {
  // Every input is checked before a file is written or a context made.
  const ResultsFrames results(request.results);
  const RenderStyle style = request_style(request);
  parse_view(request.view);
  const PotatoLook look = parse_potato_look(request.potatoes);
  const std::vector<FrameChoice> choices = choose_frames(results.times(), results.output_interval(), request.times);
  const SceneExtras extras = scene_extras(results, look, on_message);
  const ChosenFrames chosen = read_chosen_frames(results, extras.geometry, choices);
  const std::vector<FrameState>& frames = chosen.frames;
  const Eigen::AlignedBox3d& bounds = chosen.bounds;
  const Camera camera = request_camera(request, bounds);
  make_output_folder(request.out_dir);

  const FrameRenderer renderer(request.width, request.height, extras.geometry);
  std::vector<RenderedFrame> out;
  for (std::size_t k = 0; k < choices.size(); ++k) {
    const FrameChoice& c = choices[k];
    if (c.far) {
      std::ostringstream m;
      m << "t = " << c.requested << " s: the nearest saved frame is at " << c.time
        << " s, more than half an output interval (" << 0.5 * results.output_interval() << " s) away";
      on_message(m.str());
    }
    const auto start = std::chrono::steady_clock::now();
    // Named by the time asked for (frame times are whole steps, e.g. 6.0007 s for 6 s), so a script asking
    // for 6 s finds frame_t06.000s.png; the picture is labelled with its frame's own time.
    RenderedFrame r{c.requested, c.time, (fs::path(request.out_dir) / frame_file_name(c.requested)).string(), 0.0};
    write_png(r.path, renderer.render(frames[k], camera, bounds, style, extras.chain_at(frames[k], style.draw)));
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::ostringstream m;
    m << std::fixed << std::setprecision(3) << "t = " << c.requested << " s (frame at " << c.time << " s) -> " << r.path
      << " (" << r.seconds << " s)";
    on_message(m.str());
    out.push_back(r);
  }
  return out;
}

}  // namespace spudsim
