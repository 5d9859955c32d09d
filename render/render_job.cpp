#include "render/render_job.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "render/camera.h"
#include "render/frame_renderer.h"
#include "render/frame_selection.h"
#include "render/png_writer.h"
#include "render/render_error.h"
#include "render/results_frames.h"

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

std::vector<RenderedFrame> render_frames(const RenderRequest& request,
                                         const std::function<void(const std::string&)>& on_message) {
  // Every input is checked before a file is written or a context made.
  const ResultsFrames results(request.results);
  if (!(request.speed_hi > request.speed_lo))
    throw RenderError("--speed-range: expected lo,hi with hi > lo (m/s)");
  RenderStyle style;
  style.colour_by = parse_colour_by(request.colour);
  style.speed_lo = request.speed_lo;
  style.speed_hi = request.speed_hi;
  if (!(request.part_opacity >= 0.0 && request.part_opacity <= 1.0))
    throw RenderError("--part-opacity: expected a number from 0 (edges only) to 1 (opaque)");
  style.draw.part_opacity = request.part_opacity;
  const View view = parse_view(request.view);
  const std::vector<FrameChoice> choices =
      choose_frames(results.times(), results.output_interval(), request.times);

  std::vector<FrameState> frames;
  Eigen::AlignedBox3d bounds;   // of every frame drawn: one camera and clip range for the whole sequence
  for (const FrameChoice& c : choices) {
    frames.push_back(results.frame(c.index));
    bounds.extend(frame_bounds(results.geometry(), frames.back()));
  }
  if (bounds.isEmpty()) throw RenderError(request.results + ": the chosen frames hold no parts and no potatoes");
  const double aspect = double(request.width) / request.height;
  const Camera camera =
      request.camera.empty() ? framed_camera(view, bounds, aspect, request.orthographic) : parse_camera(request.camera);

  std::error_code ec;
  fs::create_directories(request.out_dir, ec);
  if (ec || !fs::is_directory(request.out_dir))
    throw RenderError("cannot create the output folder " + request.out_dir + ": " +
                      (ec ? ec.message() : std::string("a file of that name is in the way")));

  const FrameRenderer renderer(request.width, request.height, results.geometry());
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
    write_png(r.path, renderer.render(frames[k], camera, bounds, style));
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::ostringstream m;
    m << std::fixed << std::setprecision(3) << "t = " << c.requested << " s (frame at " << c.time << " s) -> " << r.path
      << std::setprecision(2) << " (" << r.seconds << " s)";
    on_message(m.str());
    out.push_back(r);
  }
  return out;
}

}  // namespace spudsim
