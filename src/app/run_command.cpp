// `spudsim run SCENE`: load, report, run with progress, and say where the results are.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <thread>

#include "app/commands.h"
#include "app/metering_report.h"
#include "app/progress.h"
#include "app/run_report.h"
#include "app/stop_signal.h"
#include "io/scene_error.h"
#include "io/scene_plausibility.h"
#include "render/frames/render_job.h"
#include "run/runner.h"

namespace spudsim {

namespace {

// The run's last frame as a picture (render/, as `spudsim render --times T` draws it), so the first run a
// user makes shows the machine; a drawing that fails is a warning, not a failed run.
void print_last_frame(const RunSummary& summary, const std::string& out_dir) {
  try {
    RenderRequest request;
    request.results = summary.results_path;
    request.out_dir = out_dir;
    request.times = {summary.last_time};
    for (const RenderedFrame& f : render_frames(request, [](const std::string&) {}))
      std::cout << "picture    " << f.path << "\n";
  } catch (const std::exception& e) {
    std::cerr << "warning: the last frame was not drawn: " << e.what() << "\n";
  }
}

// What the progress line shows of the state: clumps, contacts (sphere pairs and sphere-part), and the
// kinetic energy, 1/2 m v^2 + 1/2 w.L summed over the clumps.
ProgressThermo thermo_of(const World& world) {
  const ParticleState& p = world.particles();
  ProgressThermo t;
  t.potatoes = p.size();
  t.contacts = world.contacts().sphere_sphere.size() + world.contacts().sphere_wall.size();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double mass = world.model().templates[std::size_t(p.template_id[i])].mass;
    t.kinetic_energy +=
        0.5 * mass * p.velocity[i].squaredNorm() + 0.5 * p.angular_velocity[i].dot(p.angular_momentum[i]);
  }
  return t;
}

}  // namespace

int run_command(const RunArguments& args) {
  Scene scene;
  try {
    scene = load_scene(args.scene, args.overrides);
    if (args.strict) refuse_warnings(scene);
  } catch (const SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  print_scene_report(std::cout, scene);
  std::cout << std::flush;

  RunOptions options;
  options.out_dir = args.out.empty() ? "out/" + scene.name : args.out;
  options.restart = args.restart.empty() ? scene.run.restart_from : args.restart;
  // 0: every core. Not the default: on the 2-vCPU machines measured, a run on 2 threads took longer than
  // on 1 (the device 1.27 times, the 3100-potato bed 1.07 times; docs/benchmarks.md), because the stages
  // that stay serial read and write every clump, and the data then crosses between the cores each step.
  options.threads = args.threads > 0 ? args.threads : int(std::max(1u, std::thread::hardware_concurrency()));
  options.stop = &g_stop_signal;
  ProgressReporter progress(std::cerr, progress_mode(args.quiet), terminal_columns());
  options.on_step = [&](const RunProgress& p) {
    progress.update(p.world.time(), scene.run.duration, p.world.step_count(), p.total_steps,
                    [&] { return thermo_of(p.world); });
  };
  options.on_message = [&](const std::string& line) {
    if (args.quiet) return;
    progress.message(line);
  };
  options.on_warning = [&](const std::string& line) { progress.message(line); };
  install_stop_handlers();

  RunSummary summary;
  try {
    summary = run_scene(scene, options);
  } catch (const BlowUpError& e) {
    progress.finish();
    if (e.blow_up().step == 0) {  // the scene placed clumps into each other: nothing ran
      std::cerr << "error: " << args.scene << ": " << e.what() << "\n";
      return 2;
    }
    std::cerr << "error: " << e.what() << "\n"
              << "the run stopped there; its last frame and " << options.out_dir
              << "/checkpoint.bin hold that step (simulation.guard sets the limits, mode warn or off)\n";
    return 3;
  } catch (const std::exception& e) {
    progress.finish();
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  progress.finish();
  const double steps = double(summary.last_step - summary.first_step);
  char line[256];
  std::snprintf(line, sizeof line, "%.0f steps in %.2f s (%.0f steps/s); %zu frames\n", steps, summary.wall_seconds,
                summary.wall_seconds > 0.0 ? steps / summary.wall_seconds : 0.0, summary.frames);
  std::cout << line << "results    " << summary.results_path << "\ncheckpoint " << summary.checkpoint_path << "\n";
  if (!summary.summary_path.empty()) std::cout << "summary    " << summary.summary_path << "\n";
  if (!summary.xdmf_path.empty()) std::cout << "paraview   " << summary.xdmf_path << "\n";
  if (!args.quiet) print_last_frame(summary, options.out_dir);
  if (!summary.summary_path.empty()) print_metering_report(std::cout, summary.summary_path);
  if (summary.interrupted) {
    std::cerr << "stopped by signal " << g_stop_signal << " at step " << summary.last_step << " of "
              << summary.total_steps << "; the results file is closed and complete up to its last frame.\n"
              << "continue with: spudsim run " << args.scene << " --out " << options.out_dir << " --restart "
              << summary.checkpoint_path << "\n";
    return 128 + int(g_stop_signal);
  }
  return 0;
}

}  // namespace spudsim
