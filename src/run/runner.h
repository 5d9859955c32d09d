#pragma once
// The run loop behind `spudsim run`: steps a Simulation to the scene's duration (with its `fill:` passes
// between steps), writing a results frame every output_interval, a checkpoint every checkpoint_interval
// and at the end, and stopping cleanly (whole frames, a final checkpoint) when asked to by a signal flag.
#include <csignal>
#include <cstdint>
#include <functional>
#include <string>

#include "core/world.h"
#include "io/scene.h"
#include "run/blow_up_guard.h"

namespace spudsim {

// The scene's times as whole step counts (rounded to the nearest step; at least one step each).
struct Schedule {
  std::uint64_t total_steps = 0;
  std::uint64_t steps_per_output = 1;
  std::uint64_t steps_per_checkpoint = 0;  // 0: only at the end
};
Schedule make_schedule(const Scene& scene);

struct RunProgress {
  const World& world;
  std::uint64_t first_step;  // where this run (or restart) began
  std::uint64_t total_steps;
};

struct RunOptions {
  std::string out_dir;  // created if missing; holds results.h5 and checkpoint.bin
  std::string restart;  // checkpoint to continue from; empty for a new run
  int threads = 1;      // threads the World steps on (World::set_threads); the results do not depend on it
  // Polled after every step: non-zero means stop (set by a SIGINT/SIGTERM handler).
  const volatile std::sig_atomic_t* stop = nullptr;
  std::function<void(const RunProgress&)> on_step;  // after every step, e.g. for a progress bar
  // A line for the user, without newline: each `fill:` pass ("fill[0] potato: +198 at t = 0.000 s
  // (198/310)"). Unset: written to stdout (starting with a clear-line escape when stdout is a terminal,
  // so it does not run into a progress bar drawn there). A caller with a progress bar should set this
  // to print between bar redraws.
  std::function<void(const std::string&)> on_message;
  // A warning line (the blow-up guard's warn mode), without newline; unlike on_message, a quiet run shows
  // it too. Unset: written to stderr.
  std::function<void(const std::string&)> on_warning;
};

struct RunSummary {
  bool interrupted = false;
  std::uint64_t first_step = 0, last_step = 0, total_steps = 0;
  std::size_t frames = 0;     // frames now in the results file
  double last_time = 0.0;     // s, of the last step done
  double wall_seconds = 0.0;  // s, of the stepping loop
  std::string results_path, checkpoint_path;
  std::string summary_path;  // metering runs (a `device:` section) only; else empty
  std::string xdmf_path;     // every run: results.xdmf, ParaView's view of results.h5 (io/xdmf_writer.h)
};

// Throws SceneError/CheckpointError/Hdf5Error for bad inputs; a stop request is not an error. When the
// blow-up guard stops the run (simulation.guard), every output is written first (the blown-up step as the
// last frame and the checkpoint), then BlowUpError is thrown.
RunSummary run_scene(const Scene& scene, const RunOptions& options);

}  // namespace spudsim
