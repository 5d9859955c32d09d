// `spudsim synthetic-bench --scene SCENE --out FILE --conditions NAME=SPEED,... [--effect E=m]`: bench
// data made by spudsim with a withheld effect (experiments/diagnosis/synthetic_bench.h), for checking a
// diagnosis on data whose cause is known to the checker only.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>

#include "app/commands.h"
#include "app/mpi_ranks.h"
#include "app/stop_signal.h"
#include "experiments/diagnosis/synthetic_bench.h"

namespace spudsim {

CLI::App* add_synthetic_bench_subcommand(CLI::App& app, SyntheticBenchArguments& args) {
  CLI::App* s = app.add_subcommand(
      "synthetic-bench", "bench measurements simulated with a withheld effect, as a file for spudsim diagnose");
  s->add_option("--scene", args.scene, "the device scene")->required();
  s->add_option("-o,--out", args.out, "the measurements file to write (YAML)")->required();
  s->add_option("--conditions", args.conditions, "NAME=CHAIN_SPEED (m/s), comma-separated")->delimiter(',')->required();
  s->add_option("--effect", args.effect, "EFFECT=MAGNITUDE of the effect library, or none")->capture_default_str();
  s->add_option("--runs", args.runs, "bench groups per condition")->capture_default_str();
  s->add_option("--seed", args.seed, "the hidden seed (the runs' seeds derive from it)")->capture_default_str();
  s->add_flag("--stages", args.stages, "also write collecting, bridging and carrying counts (a high-speed camera)");
  s->add_option("--set", args.overrides, "override a scene value in every run, e.g. simulation.duration=6");
  s->add_option("-j,--jobs", args.jobs, "runs at a time (0: all cores)")->capture_default_str();
  s->add_option("--threads", args.threads, "threads per run (0: the cores shared out between the runs at a time)")
      ->capture_default_str();
  s->add_option("--restart", args.restart, kRestartHelp);
  return s;
}

int synthetic_bench_command(const SyntheticBenchArguments& args) {
  SyntheticBenchSpec spec;
  spec.scene = args.scene;
  spec.runs = args.runs;
  spec.seed = args.seed;
  spec.stage_counts = args.stages;
  spec.extra_overrides = args.overrides;
  spec.jobs = args.jobs;
  spec.out_dir = args.out + ".runs";
  spec.restart = args.restart;
  for (const std::string& c : args.conditions) {
    const auto eq = c.find('=');
    ConditionData cond;
    try {
      if (eq == std::string::npos || eq == 0) throw std::invalid_argument(c);
      cond.name = c.substr(0, eq);
      cond.chain_speed = std::stod(c.substr(eq + 1));
    } catch (const std::exception&) {
      std::cerr << "error: --conditions " << c << ": expected NAME=CHAIN_SPEED (m/s)\n";
      return 2;
    }
    spec.conditions.push_back(cond);
  }
  if (args.effect != "none") {
    const auto eq = args.effect.find('=');
    try {
      if (eq == std::string::npos || eq == 0) throw std::invalid_argument(args.effect);
      spec.effect = args.effect.substr(0, eq);
      spec.magnitude = std::stod(args.effect.substr(eq + 1));
    } catch (const std::exception&) {
      std::cerr << "error: --effect " << args.effect << ": expected EFFECT=MAGNITUDE or none\n";
      return 2;
    }
  }
  try {
    const std::size_t runs = plan_synthetic_bench(spec).size();
    std::cout << "synthetic-bench: " << runs << " runs of " << spec.scene << " into " << spec.out_dir << "/"
              << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  SweepRunOptions options;
  options.threads_per_run = args.threads;
  options.stop = &g_stop_signal;
  spread_over_ranks(options);  // under mpirun: this rank's share of the runs (app/mpi_ranks.h)
  options.on_end = [](const SweepJob& job, const JobResult& r, std::size_t ended, std::size_t all) {
    std::printf("[%zu/%zu] %s run %d: %s in %.1f s\n", ended, all, job.value.c_str(), job.replicate + 1,
                to_string(r.status), r.wall_seconds);
    std::fflush(stdout);
  };
  install_stop_handlers();
  try {
    const Measurements m = generate_synthetic_bench(spec, options);
    // The file says how it was made only in a comment the reader ignores; keep it out of a blind check.
    const std::string note = "Synthetic bench data from spudsim synthetic-bench (scene " + spec.scene + ", " +
                             std::to_string(spec.runs) +
                             " runs per condition). The effect and seed are not recorded here.";
    std::ofstream out(args.out);
    out << measurements_yaml(m, spec.stage_counts, note);
    if (!out) throw std::runtime_error(args.out + ": cannot write");
    std::cout << "wrote " << args.out << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace spudsim
