// `spudsim render RESULTS.h5 --out DIR [--times 1,3,6 | --preset fig9] [--view main|side|left]
// [--camera "eye=..;target=..;fov=.."] [--ortho] [--color speed|shape|id] [--speed-range 0,2]
// [--part-opacity 0.35] [--size 1280x720]`:
// PNG frames of a finished (or running) run, drawn off-screen from results.h5 alone (render/).
#include <CLI/CLI.hpp>

#include <iostream>

#include "app/commands.h"
#include "render/frame_selection.h"
#include "render/render_error.h"
#include "render/render_job.h"

namespace spudsim {

CLI::App* add_render_subcommand(CLI::App& app, RenderArguments& args) {
  CLI::App* render = app.add_subcommand("render", "draw PNG frames of a results file off-screen (no display needed)");
  render->add_option("results", args.results, "results.h5 of any run (read only)")->required();
  render->add_option("--out", args.out, "folder for frame_tSS.SSSs.png (created)")->required();
  CLI::Option* times = render->add_option("--times", args.times, "times to draw (s), e.g. 1,3,6; default every frame")
                           ->delimiter(',');
  render->add_option("--preset", args.preset, "fig9: the paper's Fig 9 times, 1, 3, 6, 9, 12 and 15 s")->excludes(times);
  CLI::Option* view =
      render->add_option("--view", args.view, "main (the chain's x-z plane face on), side (along x) or left (oblique)")
          ->capture_default_str();
  render->add_option("--camera", args.camera, "free camera \"eye=x,y,z;target=x,y,z[;up=x,y,z][;fov=deg|;ortho=height]\" (m)")
      ->excludes(view);
  render->add_flag("--ortho", args.orthographic, "orthographic projection for the --view presets");
  render->add_option("--color", args.colour, "colour the potatoes by speed, shape (template) or id")->capture_default_str();
  render->add_option("--speed-range", args.speed_range, "speed map ends lo,hi (m/s): blue at lo, red at hi")
      ->delimiter(',')
      ->expected(2)
      ->capture_default_str();
  render->add_option("--part-opacity", args.part_opacity, "parts from 0 (edges only) to 1 (opaque)")->capture_default_str();
  render->add_option("--size", args.size, "image size WIDTHxHEIGHT (pixels)")->capture_default_str();
  return render;
}

int render_command(const RenderArguments& args) {
  try {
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
    parse_size(args.size, r.width, r.height);
    const auto frames = render_frames(r, [](const std::string& line) { std::cout << line << "\n" << std::flush; });
    std::cout << frames.size() << " frames -> " << args.out << "\n";
    return 0;
  } catch (const RenderError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace spudsim
