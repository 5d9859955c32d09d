// `spudsim diagnose --measured FILE --scene SCENE ...`: the sim-to-real gap diagnosis
// (experiments/diagnosis/diagnosis_run.h): the base model and the effect library simulated at every
// measured condition, in parallel, then the report.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>

#include "app/commands.h"
#include "app/mpi_ranks.h"
#include "app/stop_signal.h"
#include "experiments/diagnosis/diagnosis_run.h"
#include "experiments/diagnosis/effect_library.h"
#include "io/scene_error.h"
#include "render/plots/diagnosis_plot.h"

namespace spudsim {

CLI::App* add_diagnose_subcommand(CLI::App& app, DiagnoseArguments& args) {
  std::string names;
  for (const LibraryEffect& e : effect_library()) names += (names.empty() ? "" : ", ") + e.name;
  CLI::App* d = app.add_subcommand(
      "diagnose",
      "where a simulation departs from bench measurements, which unmodelled effect explains it, by how much");
  d->add_option("--measured", args.measured, "measurements file (YAML; docs/diagnosis.md)")->required();
  d->add_option("--scene", args.scene, "the device scene simulated")->required();
  d->add_option("--effects", args.effects, "candidate effects, comma-separated (default all: " + names + ")")
      ->delimiter(',');
  d->add_option("--magnitudes", args.magnitudes, "EFFECT=m1,m2,... (> 0, increasing); repeatable")->take_all();
  d->add_option("--replicates", args.replicates, "seeds per model and magnitude (>= 2)")->capture_default_str();
  d->add_option("--first-seed", args.first_seed, "simulation.seed of the first replicate")->capture_default_str();
  d->add_option("--set", args.overrides, "override a scene value in every run, e.g. simulation.duration=6");
  d->add_option("-j,--jobs", args.jobs, "runs at a time (0: all cores)")->capture_default_str();
  d->add_option("--threads", args.threads, "threads per run (0: the cores shared out between the runs at a time)")
      ->capture_default_str();
  d->add_option("--naming-threshold", args.naming_threshold, "QAIC lead needed to name an effect")
      ->capture_default_str();
  d->add_option("--hold-out", args.hold_out,
                "a condition left out of the joint magnitude fit, to check that the best effect shrinks its gap");
  d->add_option("-o,--out", args.out, "folder (default out/<scene name>_diagnosis/)");
  d->add_option("--restart", args.restart, kRestartHelp);
  return d;
}

namespace {

// "soil_adhesion=5000,10000" -> the map entry; false with a message for a bad one.
bool parse_magnitudes(const std::string& text, std::map<std::string, std::vector<double>>& out) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    std::cerr << "error: --magnitudes " << text << ": expected EFFECT=m1,m2,...\n";
    return false;
  }
  std::vector<double> values;
  std::stringstream list(text.substr(eq + 1));
  for (std::string item; std::getline(list, item, ',');) {
    try {
      std::size_t used = 0;
      values.push_back(std::stod(item, &used));
      if (used != item.size() || !std::isfinite(values.back())) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      std::cerr << "error: --magnitudes " << text << ": '" << item << "' is not a finite number\n";
      return false;
    }
  }
  out[text.substr(0, eq)] = values;
  return true;
}

}  // namespace

int diagnose_command(const DiagnoseArguments& args) {
  DiagnosisSpec spec;
  spec.measured = args.measured;
  spec.scene = args.scene;
  spec.effects = args.effects;
  for (const std::string& m : args.magnitudes)
    if (!parse_magnitudes(m, spec.magnitudes)) return 2;
  spec.replicates = args.replicates;
  spec.first_seed = args.first_seed;
  spec.extra_overrides = args.overrides;
  spec.jobs = args.jobs;
  if (!std::isfinite(args.naming_threshold) || args.naming_threshold < 0) {
    std::cerr << "error: --naming-threshold " << args.naming_threshold
              << ": expected a finite QAIC lead >= 0 (the default is 2)\n";
    return 2;
  }
  spec.ranking.naming_threshold = args.naming_threshold;
  spec.hold_out = args.hold_out;
  spec.restart = args.restart;
  spec.out_dir =
      !args.out.empty() ? args.out : "out/" + std::filesystem::path(args.scene).stem().string() + "_diagnosis";
  Measurements measured;
  std::vector<DiagnosisJob> plan;
  try {
    measured = read_measurements(args.measured);
    plan = plan_diagnosis(spec, measured);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  std::cout << "diagnose: " << plan.size() << " runs of " << spec.scene << " (" << measured.conditions.size()
            << " conditions), " << effective_jobs(spec.jobs) << " at a time, into " << spec.out_dir << "/" << std::endl;
  SweepRunOptions options;
  options.threads_per_run = args.threads;
  options.stop = &g_stop_signal;
  spread_over_ranks(options);  // under mpirun: this rank's share of the runs (app/mpi_ranks.h)
  options.on_end = [](const SweepJob& job, const JobResult& r, std::size_t ended, std::size_t all) {
    const int width = 30, filled = int(width * ended / all);
    std::printf("[%s%s] %zu/%zu  %s seed %llu: %s in %.1f s\n", std::string(std::size_t(filled), '#').c_str(),
                std::string(std::size_t(width - filled), '.').c_str(), ended, all, job.value.c_str(),
                static_cast<unsigned long long>(job.seed), to_string(r.status), r.wall_seconds);
    std::fflush(stdout);
  };
  install_stop_handlers();
  try {
    std::vector<SweepJob> jobs;
    for (const DiagnosisJob& j : plan) jobs.push_back(j.job);
    const std::vector<JobResult> results = run_jobs(spec.scene, jobs, spec.jobs, options);
    Diagnosis d = analyse_diagnosis(spec, measured, plan, results);
    for (const JobResult& r : results)
      d.stopped = d.stopped || r.status == JobStatus::kInterrupted || r.status == JobStatus::kNotRun;
    const std::vector<std::string> reports = write_diagnosis_report(spec, measured, d);
    for (const std::string& path : reports) std::cout << "report " << path << "\n";
    try {
      for (const std::string& png : plot_diagnosis_profiles(reports.back(), spec.out_dir))
        std::cout << "plot " << png << "\n";
    } catch (const std::exception& e) {
      std::cerr << "warning: no plots: " << e.what() << "\n";
    }
    for (const ConditionDiagnosis& c : d.conditions)
      std::cout << c.name << ": " << (c.analysed ? c.ranking.verdict : "not analysed: " + c.error) << "\n";
    return d.stopped ? 130 : 0;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace spudsim
