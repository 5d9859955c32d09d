#include "run/runner.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "io/device_results.h"
#include "io/results_writer.h"
#include "io/xdmf_writer.h"
#include "run/simulation.h"

namespace spudsim {

namespace {

std::uint64_t steps_for(double seconds, double dt) {
  return std::max<std::uint64_t>(1, std::uint64_t(std::llround(seconds / dt)));
}

void print_message(const RunOptions& options, const std::string& line) {
  if (options.on_message) {
    options.on_message(line);
    return;
  }
  static const bool terminal = isatty(STDOUT_FILENO) != 0;
  std::cout << (terminal ? "\r\033[K" : "") << line << std::endl;
}

}  // namespace

Schedule make_schedule(const Scene& scene) {
  const double dt = scene.model.dt;
  Schedule s;
  s.total_steps = steps_for(scene.run.duration, dt);
  s.steps_per_output = steps_for(scene.run.output_interval, dt);
  if (scene.run.checkpoint_interval) s.steps_per_checkpoint = steps_for(*scene.run.checkpoint_interval, dt);
  return s;
}

RunSummary run_scene(const Scene& scene, const RunOptions& options) {
  const Schedule schedule = make_schedule(scene);
  std::filesystem::create_directories(options.out_dir);
  RunSummary summary;
  summary.results_path = (std::filesystem::path(options.out_dir) / "results.h5").string();
  summary.checkpoint_path = (std::filesystem::path(options.out_dir) / "checkpoint.bin").string();
  summary.total_steps = schedule.total_steps;

  const bool restart = !options.restart.empty();
  const FillLog log = [&options](const FillEvent& e) { print_message(options, fill_line(e)); };
  Simulation sim =
      restart ? Simulation::from_checkpoint(scene, options.restart, log) : Simulation::from_scene(scene, log);
  sim.world().set_threads(options.threads);
  sim.set_warning_log([&options](const std::string& line) {
    if (options.on_warning)
      options.on_warning(line);
    else
      std::cerr << line << std::endl;
  });
  World& world = sim.world();
  summary.first_step = world.step_count();
  if (restart && world.step_count() >= schedule.total_steps)
    throw std::runtime_error(options.restart + ": the checkpoint is at t = " + std::to_string(world.time()) +
                             " s (step " + std::to_string(world.step_count()) +
                             "), and simulation.duration = " + std::to_string(scene.run.duration) +
                             " s ends there or before: the restart would do no steps. Give a longer duration, "
                             "e.g. --set simulation.duration=" +
                             std::to_string(world.time() + scene.run.duration) + "; nothing was written");
  if (restart)
    print_message(options,
                  "restart from " + options.restart + " at t = " + std::to_string(world.time()) + " s" +
                      (scene.run.restart_jitter > 0.0 ? ", velocities kicked by simulation.restart_jitter" : ""));
  // A restart appends to this folder's results if they exist (dropping frames past the checkpoint, which
  // the continued run rewrites); otherwise it starts a results file whose first frame is the restored state.
  const bool append = restart && std::filesystem::exists(summary.results_path);
  ResultsWriter results = append ? ResultsWriter::reopen(summary.results_path, scene, world.step_count())
                                 : ResultsWriter::create(summary.results_path, scene);
  if (!append) results.write_frame(world);

  std::optional<BlowUp> blow_up;
  const auto start = std::chrono::steady_clock::now();
  while (world.step_count() < schedule.total_steps) {
    if (options.stop != nullptr && *options.stop != 0) {
      summary.interrupted = true;
      break;
    }
    try {
      sim.step();  // every stage of the run's step (run/simulation.cpp)
    } catch (const BlowUpError& e) {
      // The step is complete: its state is the last frame and the checkpoint, then the run fails.
      blow_up = e.blow_up();
      results.write_frame(world);
      break;
    }
    const std::uint64_t step = world.step_count();
    if (step % schedule.steps_per_output == 0 || step == schedule.total_steps) results.write_frame(world);
    if (schedule.steps_per_checkpoint != 0 && step % schedule.steps_per_checkpoint == 0 && step != schedule.total_steps)
      sim.write_checkpoint(summary.checkpoint_path);
    if (options.on_step) options.on_step(RunProgress{world, summary.first_step, schedule.total_steps});
  }
  summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  sim.write_checkpoint(summary.checkpoint_path);  // at the end, or where a stop request left the run
  summary.last_step = world.step_count();
  summary.last_time = world.time();
  summary.frames = results.frames();
  const ImpactReport impacts = sim.impacts().report();
  results.write_impacts(impacts);
  if (const MeteringSensors* sensors = sim.sensors()) {
    // The outputs a metering run adds; written also when a stop request ended the run early.
    results.write_device(*sensors);
    summary.summary_path = (std::filesystem::path(options.out_dir) / "summary.json").string();
    write_summary_json(summary.summary_path, scene, *sensors,
                       RunTotals{summary.wall_seconds, world.stage_times(), world.collision_counters(),
                                 summary.last_step - summary.first_step, summary.interrupted, sim.guard_extremes()},
                       &impacts);
  }
  results.close();
  // Every run: ParaView's view of the results file as it now stands (a restart's earlier frames included),
  // read back from the closed file rather than kept alongside the run, so the run loop knows nothing of it.
  try {
    summary.xdmf_path = write_xdmf(summary.results_path).xdmf;
  } catch (const std::exception& e) {
    if (!blow_up) throw;  // a blow-up's own error is the one to report; the XDMF is only a view of the file
    if (options.on_warning) options.on_warning(std::string("warning: results.xdmf not written: ") + e.what());
  }
  if (blow_up) throw BlowUpError(*blow_up);  // after every output is written
  return summary;
}

}  // namespace spudsim
