// `spudsim run SCENE`: load, report, run with progress, and say where the results are.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <thread>

#include "app/commands.h"
#include "app/progress.h"
#include "app/run_report.h"
#include "app/stop_signal.h"
#include "io/scene_error.h"
#include "io/scene_plausibility.h"
#include "run/runner.h"

namespace spudsim {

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
  options.restart = args.restart;
  options.threads = args.threads > 0 ? args.threads : int(std::max(1u, std::thread::hardware_concurrency()));
  options.stop = &g_stop_signal;
  ProgressReporter progress(std::cerr, progress_mode(args.quiet));
  options.on_step = [&](const RunProgress& p) {
    progress.update(p.world.time(), scene.run.duration, p.world.step_count(), p.total_steps);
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
  if (!summary.summary_path.empty())
    std::cout << "summary    " << summary.summary_path << "\nparaview   " << summary.xdmf_path << "\n";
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
