// `spudsim render RESULTS.h5 --out DIR [--times 1,3,6 | --preset fig9] [--view main|side|left]
// [--camera "eye=..;target=..;fov=.."] [--ortho] [--color speed|shape|id] [--speed-range 0,2]
// [--part-opacity 0.35] [--size 1280x720] [--potatoes spheres|mesh]`: PNG frames of a finished (or
// running) run, drawn off-screen from results.h5 (render/), with the chain and the potatoes' surfaces it
// keeps. The same look options serve three other pictures:
//   --stream T0,T1 [--stream-zone lo,hi]   DIR/stream_tT0-T1s.png, the stream display (Figs 12, 14)
//   --video FILE.mp4 [--fps 25] [--step N] an MP4 through ffmpeg, with a progress bar
//   --preview SCENE.yaml                   DIR/preview.png, the scene at t = 0 (no results file)
#include <CLI/CLI.hpp>

#include <iostream>

#include "app/commands.h"
#include "app/progress.h"
#include "app/scene_preview.h"
#include "render/frames/frame_selection.h"
#include "render/frames/render_job.h"
#include "render/frames/stream_display.h"
#include "render/render_error.h"
#include "render/video/video_job.h"

namespace spudsim {

CLI::App* add_render_subcommand(CLI::App& app, RenderArguments& args) {
  CLI::App* render =
      app.add_subcommand("render", "draw PNG frames, a stream display, an MP4 or a scene preview off-screen");
  CLI::Option* results = render->add_option("results", args.results, "results.h5 of any run (read only)");
  render->add_option("-o,--out", args.out, "folder for frame_tSS.SSSs.png, stream_t...s.png or preview.png (created)");
  CLI::Option* times =
      render->add_option("--times", args.times, "times to draw (s), e.g. 1,3,6; default every frame")->delimiter(',');
  CLI::Option* preset =
      render->add_option("--preset", args.preset, "fig9: the paper's Fig 9 times, 1, 3, 6, 9, 12 and 15 s")
          ->excludes(times);
  CLI::Option* view =
      render->add_option("--view", args.view, "main (the chain's x-z plane face on), side (along x) or left (oblique)")
          ->capture_default_str();
  render
      ->add_option("--camera", args.camera,
                   "free camera \"eye=x,y,z;target=x,y,z[;up=x,y,z][;fov=deg|;ortho=height]\" (m)")
      ->excludes(view);
  render->add_flag("--ortho", args.orthographic, "orthographic projection for the --view presets");
  render->add_option("--color", args.colour, "colour the potatoes by speed, shape (template) or id")
      ->capture_default_str();
  render->add_option("--speed-range", args.speed_range, "speed map ends lo,hi (m/s): blue at lo, red at hi")
      ->delimiter(',')
      ->expected(2)
      ->capture_default_str();
  render->add_option("--part-opacity", args.part_opacity, "parts from 0 (edges only) to 1 (opaque)")
      ->capture_default_str();
  render->add_option("--size", args.size, "image size WIDTHxHEIGHT (pixels)")->capture_default_str();
  render
      ->add_option("--potatoes", args.potatoes,
                   "spheres (each potato as its template's spheres) or mesh (as its surface, from the results file)")
      ->capture_default_str();

  CLI::Option* stream =
      render
          ->add_option("--stream", args.stream,
                       "stream display of the window T0,T1 (s): every potato's path, coloured by speed")
          ->delimiter(',')
          ->expected(2)
          ->excludes(times)
          ->excludes(preset);
  render->add_option("--stream-zone", args.stream_zone, "with --stream: only potatoes in the box x,y,z,x,y,z (m) at T0")
      ->delimiter(',')
      ->expected(6)
      ->needs(stream);
  CLI::Option* video =
      render->add_option("--video", args.video, "write an MP4 (H.264) of the frames through ffmpeg")->excludes(stream);
  render
      ->add_option("--fps", args.fps,
                   "with --video: frames per second (default: real time, 1 / the frames' spacing, times --speed)")
      ->needs(video);
  render
      ->add_option("--speed", args.speed,
                   "with --video, without --fps: simulated seconds per second of video (0.25: slow motion)")
      ->capture_default_str()
      ->needs(video);
  render->add_option("--step", args.step, "with --video: every N-th saved frame (without --times)")
      ->capture_default_str()
      ->needs(video);
  render->add_option("--preview", args.preview, "draw SCENE.yaml at t = 0 (parts, initial potatoes, sensor zones)")
      ->excludes(results)
      ->excludes(times)
      ->excludes(preset)
      ->excludes(stream)
      ->excludes(video);
  return render;
}

namespace {

RenderRequest request_of(const RenderArguments& args) {
  RenderRequest r;
  r.results = args.results;
  r.out_dir = args.out;
  r.times = args.times;
  if (args.preset == "fig9") {
    r.times = fig9_times();
  } else if (!args.preset.empty()) {
    throw RenderError("--preset " + args.preset + ": expected fig9 (1, 3, 6, 9, 12 and 15 s, the paper's Fig 9)");
  }
  r.view = args.view;
  r.camera = args.camera;
  r.orthographic = args.orthographic;
  r.colour = args.colour;
  if (args.speed_range.size() != 2) throw RenderError("--speed-range: expected two numbers lo,hi (m/s)");
  r.speed_lo = args.speed_range[0];
  r.speed_hi = args.speed_range[1];
  r.part_opacity = args.part_opacity;
  r.potatoes = args.potatoes;
  parse_size(args.size, r.width, r.height);
  if (args.preview.empty() && r.results.empty())
    throw RenderError("spudsim render: give a results file (or --preview SCENE.yaml)");
  if (args.video.empty() && r.out_dir.empty())
    throw RenderError("spudsim render: --out DIR is required (except with --video)");
  return r;
}

void print_line(const std::string& line) { std::cout << line << "\n" << std::flush; }

int stream_command(const RenderArguments& args, const RenderRequest& r) {
  StreamWindow window;
  window.t0 = args.stream.at(0);
  window.t1 = args.stream.at(1);
  if (!args.stream_zone.empty()) {
    const auto& z = args.stream_zone;
    window.zone = Eigen::AlignedBox3d(Vec3(z[0], z[1], z[2]), Vec3(z[3], z[4], z[5]));
    if (window.zone->isEmpty()) throw RenderError("--stream-zone: expected lo,hi as x,y,z,x,y,z with lo <= hi (m)");
  }
  render_stream(r, window, print_line);
  return 0;
}

int video_command(const RenderArguments& args, const RenderRequest& r) {
  VideoOptions v;
  v.path = args.video;
  v.fps = args.fps;
  v.speed = args.speed;
  v.step = args.step;
  // A bar on a terminal, a line per 10 % in a log; its "steps" are the video's frames.
  ProgressReporter progress(std::cerr, progress_mode(false), terminal_columns());
  const VideoResult out = render_video(
      r, v,
      [&](std::size_t done, std::size_t total, double time, double end) { progress.update(time, end, done, total); },
      [](const std::string& line) { std::cerr << line << "\n"; });  // before the bar starts: scene_extras' warnings
  progress.finish();
  std::cout << out.frames << " frames at " << out.fps << " frames/s (" << out.speed << " x real time) -> " << out.path
            << " (" << out.seconds << " s, " << out.render_seconds << " s drawing)\n";
  return 0;
}

}  // namespace

int render_command(const RenderArguments& args) {
  try {
    const RenderRequest r = request_of(args);
    if (!args.preview.empty()) {
      render_preview(args.preview, r, print_line);
      return 0;
    }
    if (!args.stream.empty()) return stream_command(args, r);
    if (!args.video.empty()) return video_command(args, r);
    const auto frames = render_frames(r, print_line);
    std::cout << frames.size() << " frames -> " << args.out << "\n";
    return 0;
  } catch (const RenderError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace spudsim
