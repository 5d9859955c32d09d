// `spudsim sweep SCENE --param KEY --values v1,v2,...`: check every value against the scene, run the
// (value, seed) jobs as child `spudsim run` processes, a line per finished job, a table at the end.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "app/commands.h"
#include "app/mpi_ranks.h"
#include "app/stop_signal.h"
#include "experiments/sweep.h"
#include "experiments/sweep_anova.h"
#include "io/scene_error.h"

namespace spudsim {

namespace {

std::string job_name(const std::string& leaf, const SweepJob& job) {
  return leaf + "=" + job.value + " seed " + std::to_string(job.seed);
}

std::string outcome_text(const JobResult& r, const std::string& log_path) {
  char line[128];
  switch (r.status) {
    case JobStatus::kOk:
      std::snprintf(line, sizeof line, "done in %.1f s", r.wall_seconds);
      return line;
    case JobStatus::kFailed:
      if (!r.error.empty()) return "FAILED: " + r.error;
      if (r.term_signal != 0) return "FAILED (signal " + std::to_string(r.term_signal) + "), see " + log_path;
      return "FAILED (exit " + std::to_string(r.exit_code) + "), see " + log_path;
    case JobStatus::kInterrupted:
      return "stopped (exit " + std::to_string(r.exit_code) + "), see " + log_path;
    case JobStatus::kNotRun:
      return "not run";
  }
  return "";
}

void print_table(std::ostream& out, const std::string& leaf, const std::vector<SweepRecord>& records) {
  std::size_t value_width = leaf.size();
  for (const SweepRecord& r : records) value_width = std::max(value_width, r.value.size());
  char line[512];
  std::snprintf(line, sizeof line, "%-*s  %6s  %-11s  %9s  %s\n", int(value_width), leaf.c_str(), "seed", "status",
                "time (s)", "folder");
  out << line;
  for (const SweepRecord& r : records) {
    const bool ran = r.result.status != JobStatus::kNotRun && r.result.exit_code >= 0;
    char time[32] = "";
    if (ran) std::snprintf(time, sizeof time, "%.1f", r.result.wall_seconds);
    std::snprintf(line, sizeof line, "%-*s  %6llu  %-11s  %9s  %s\n", int(value_width), r.value.c_str(),
                  static_cast<unsigned long long>(r.seed), to_string(r.result.status), time, r.out_dir.c_str());
    out << line;
  }
}

}  // namespace

int sweep_command(const SweepArguments& args) {
  SweepSpec spec;
  spec.scene = args.scene;
  spec.parameter = args.parameter;
  spec.values = args.values;
  spec.replicates = args.replicates;
  spec.first_seed = args.first_seed;
  spec.extra_overrides = args.overrides;
  spec.jobs = args.jobs;
  spec.restart = args.restart;
  const std::string leaf = parameter_leaf(args.parameter);
  spec.out_dir =
      !args.out.empty() ? args.out : "out/" + std::filesystem::path(args.scene).stem().string() + "_" + leaf + "_sweep";

  // Everything that can be wrong with the input is found here, before a single run starts.
  if (!std::isfinite(args.anova_start)) {
    std::cerr << "error: --anova-start must be a finite time in seconds\n";
    return 2;
  }
  try {
    validate_sweep(spec);
  } catch (const SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::runtime_error& e) {  // CheckpointError: the --restart file
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }

  const std::size_t total = spec.values.size() * std::size_t(spec.replicates);
  const int parallel = std::min<int>(effective_jobs(spec.jobs), int(total));
  std::cout << "sweep: " << total << " runs of " << spec.scene << " (" << spec.values.size() << " values of "
            << spec.parameter << " x " << spec.replicates << " seeds from " << spec.first_seed << "), " << parallel
            << " at a time, into " << spec.out_dir << "/" << std::endl;

  SweepRunOptions options;
  options.threads_per_run = args.threads;
  options.stop = &g_stop_signal;
  spread_over_ranks(options);  // under mpirun: this rank's share of the runs (app/mpi_ranks.h)
  options.on_end = [&](const SweepJob& job, const JobResult& r, std::size_t ended, std::size_t all) {
    std::cout << "[" << ended << "/" << all << "] " << job_name(leaf, job) << ": " << outcome_text(r, job.log_path)
              << std::endl;
  };
  install_stop_handlers();

  SweepOutcome outcome;
  try {
    outcome = run_sweep(spec, options);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }

  std::cout << "\n";
  print_table(std::cout, leaf, outcome.records);
  std::size_t ok = 0, not_run = 0;
  for (const SweepRecord& r : outcome.records) {
    ok += r.result.status == JobStatus::kOk;
    not_run += r.result.status == JobStatus::kNotRun;
  }
  std::cout << "\n" << ok << " of " << outcome.records.size() << " runs done, " << outcome.failed << " failed";
  if (not_run > 0) std::cout << ", " << not_run << " not run";
  std::cout << "\ntable  " << outcome.csv_path << "\n       " << outcome.json_path << "\n";
  // run_sweep wrote the ANOVA with the default start time; SweepSpec has no field for another, so a
  // different --anova-start redoes it here (it only reads the activity series).
  SweepAnovaOptions anova;
  anova.start_time = args.anova_start;
  AnovaReportPaths anova_paths = anova_report_paths(spec.out_dir);
  if (anova.start_time != SweepAnovaOptions{}.start_time) {
    try {
      anova_paths = write_sweep_anova(spec, outcome.records, anova);
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      return 1;
    }
  }
  std::cout << "anova  " << anova_paths.markdown << "\n       " << anova_paths.json << "\n";
  for (const SweepRecord& r : outcome.records)
    if (!r.summary_error.empty()) std::cerr << "warning: " << r.summary_error << "\n";

  if (outcome.stopped) {
    std::cerr << "stopped by signal " << g_stop_signal
              << "; the runs that were going stopped cleanly (each folder's results file is complete up to its "
                 "last frame, with a checkpoint to --restart from).\n";
    return 128 + int(g_stop_signal);
  }
  return outcome.failed > 0 ? 1 : 0;
}

}  // namespace spudsim
