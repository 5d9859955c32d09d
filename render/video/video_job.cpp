#include "render/video/video_job.h"

#include <chrono>
#include <cmath>

#include "render/render_error.h"
#include "render/video/video_encoder.h"

namespace spudsim {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

}  // namespace

VideoResult render_video(const RenderRequest& request, const VideoOptions& video, const VideoProgress& on_progress,
                         const MessageSink& on_message) {
  const auto start = Clock::now();
  const ResultsFrames results(request.results);
  const RenderStyle style = request_style(request);
  parse_view(request.view);
  const PotatoLook look = parse_potato_look(request.potatoes);
  if (video.step < 1) throw RenderError("--step " + std::to_string(video.step) + ": expected a whole number >= 1");
  std::vector<FrameChoice> choices = choose_frames(results.times(), results.output_interval(), request.times);
  if (request.times.empty()) {
    std::vector<FrameChoice> every;
    for (std::size_t i = 0; i < choices.size(); i += std::size_t(video.step)) every.push_back(choices[i]);
    choices.swap(every);
  }
  const SceneExtras extras = scene_extras(results, look, on_message);
  const ChosenFrames chosen = read_chosen_frames(results, extras.geometry, choices);
  const Camera camera = request_camera(request, chosen.bounds);

  // The frames' mean spacing in simulated time sets the real-time rate.
  const double spacing = chosen.frames.size() > 1 ? (chosen.frames.back().time - chosen.frames.front().time) /
                                                        double(chosen.frames.size() - 1)
                                                  : results.output_interval();
  if (video.fps == 0.0 && !(video.speed > 0.0 && std::isfinite(video.speed)))
    throw RenderError("--speed: expected simulated seconds per second > 0");
  const double fps = video.fps > 0.0 || !(spacing > 0.0) ? video.fps : video.speed / spacing;
  VideoEncoder encoder(video.path, request.width, request.height, fps, video.ffmpeg);
  const FrameRenderer renderer(request.width, request.height, extras.geometry);
  VideoResult r;
  r.path = video.path;
  for (std::size_t k = 0; k < chosen.frames.size(); ++k) {
    const auto drawing = Clock::now();
    const FrameState& frame = chosen.frames[k];
    const Image image = renderer.render(frame, camera, chosen.bounds, style, extras.chain_at(frame, style.draw));
    r.render_seconds += since(drawing);
    encoder.add_frame(image);
    if (on_progress) on_progress(k + 1, chosen.frames.size(), chosen.frames[k].time, chosen.frames.back().time);
  }
  encoder.finish();
  r.frames = encoder.frames();
  r.fps = fps;
  r.speed = fps * spacing;
  r.seconds = since(start);
  return r;
}

}  // namespace spudsim
