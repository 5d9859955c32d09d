// spudsim command line: `spudsim run SCENE [...]`, `spudsim sweep SCENE --param KEY --values ...`,
// `spudsim export RESULTS.h5 --out DIR`, `spudsim verify` and `spudsim generate-models`.
#include <iostream>

#include <CLI/CLI.hpp>

#include "app/command_suggestions.h"
#include "app/commands.h"
#include "app/mpi_ranks.h"
#include "io/version.h"

int main(int argc, char** argv) {
  CLI::App app{"spudsim: DEM simulation of potato seed-metering machines"};
  app.set_version_flag("--version", spudsim::kVersion);
  app.require_subcommand(1);
  app.failure_message(spudsim::failure_with_suggestion);

  spudsim::RunArguments run_args;
  CLI::App* run = app.add_subcommand("run", "run a scene file");
  run->add_option("scene", run_args.scene, "scene file (YAML)")->required();
  run->add_option("-o,--out", run_args.out, "output folder (default out/<scene name>/)");
  run->add_option("--set", run_args.overrides, "override a scene value before it is read, e.g. simulation.dt=1e-5")
      ->take_all()
      ->allow_extra_args(false);
  run->add_option("--restart", run_args.restart, "continue from this checkpoint");
  run->add_flag("-q,--quiet", run_args.quiet, "no progress bar; a line every 10 % instead");
  run->add_flag("--strict", run_args.strict,
                "the load's warnings (a likely unit mistake: a 21 m potato, a density of 1.048 kg/m^3) are errors");
  run->add_option("-j,--threads", run_args.threads,
                  "threads to step on (default 1; 0: every core); the results do not depend on it")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();

  CLI::App* verify = app.add_subcommand("verify", "run the built-in verification cases");

  spudsim::SweepArguments sweep_args;
  CLI::App* sweep =
      app.add_subcommand("sweep", "run a scene for each value of one parameter and several seeds, in parallel");
  sweep->add_option("scene", sweep_args.scene, "scene file (YAML)")->required();
  sweep
      ->add_option("--param", sweep_args.parameter,
                   "the --set key path to sweep, e.g. interactions[0].rolling_friction")
      ->required();
  sweep->add_option("--values", sweep_args.values, "its values, comma-separated, e.g. 0.01,0.06,0.12")
      ->required()
      ->delimiter(',');
  sweep->add_option("--replicates", sweep_args.replicates, "runs per value, with seeds first-seed, first-seed + 1, ...")
      ->capture_default_str();
  sweep->add_option("--first-seed", sweep_args.first_seed, "simulation.seed of the first replicate")
      ->capture_default_str();
  sweep->add_option("--set", sweep_args.overrides, "override a scene value in every run, e.g. simulation.duration=2")
      ->take_all()
      ->allow_extra_args(false);
  sweep->add_option("-j,--jobs", sweep_args.jobs, "runs at a time (0: all cores)")->capture_default_str();
  sweep
      ->add_option("--threads", sweep_args.threads,
                   "threads per run (0: the cores shared out between the runs at a time)")
      ->capture_default_str();
  sweep->add_option("-o,--out", sweep_args.out, "sweep folder (default out/<scene name>_<parameter>_sweep/)");
  sweep->add_option("--restart", sweep_args.restart, spudsim::kRestartHelp);
  sweep
      ->add_option("--anova-start", sweep_args.anova_start,
                   "s: the ANOVA (anova.md) leaves out activity samples before this time")
      ->capture_default_str();

  spudsim::ExportArguments export_args;
  CLI::App* export_ = app.add_subcommand("export", "write a metering run's sensor series (/device) as CSV files");
  export_->add_option("results", export_args.results, "results.h5 of a metering run")->required();
  export_->add_option("-o,--out", export_args.out, "folder for activity.csv, clearing.csv, ... (created)")->required();

  std::string models_out = "models";
  CLI::App* generate = app.add_subcommand("generate-models", "write the default device and potato meshes (OBJ, mm)");
  generate->add_option("-o,--out", models_out, "folder: device/ and potatoes/ are written inside")
      ->capture_default_str();

  spudsim::ZoneArguments zone_args;
  CLI::App* zone =
      app.add_subcommand("zone", "count and average the potatoes in a box, frame by frame, from saved states");
  zone->add_option("results", zone_args.results, "results.h5 of any run")->required();
  zone->add_option("--lo", zone_args.lo, "box corner x,y,z (m)")->required()->delimiter(',');
  zone->add_option("--hi", zone_args.hi, "box corner x,y,z (m)")->required()->delimiter(',');
  zone->add_option("-o,--out", zone_args.out, "CSV file to write")->required();

  spudsim::RenderArguments render_args;
  CLI::App* render = spudsim::add_render_subcommand(app, render_args);
  spudsim::PlotArguments plot_args;
  CLI::App* plot = spudsim::add_plot_subcommand(app, plot_args);

  spudsim::CalibrateArgumentSet calibrate_args;
  CLI::App* calibrate = spudsim::add_calibrate_subcommand(app, calibrate_args);

  spudsim::DiagnoseArguments diagnose_args;
  CLI::App* diagnose = spudsim::add_diagnose_subcommand(app, diagnose_args);

  spudsim::SyntheticBenchArguments synthetic_args;
  CLI::App* synthetic = spudsim::add_synthetic_bench_subcommand(app, synthetic_args);

  CLI11_PARSE(app, argc, argv);
  // Under mpirun, the commands that run one ensemble spread its runs over the ranks (app/mpi_ranks.h);
  // `calibrate all` runs one sweep per device and plate, which the ranks > 0 (they end after their first
  // share) cannot follow.
  // `calibrate device` runs one ensemble per stage (none for fit), so `--stage all` is refused there too.
  const std::string calibrated = calibrate->parsed() ? calibrate->get_subcommands().at(0)->get_name() : "";
  const bool calibrate_one =
      !calibrated.empty() && calibrated != "all" &&
      (calibrated != "device" || (calibrate_args.device.stage != "all" && calibrate_args.device.stage != "fit"));
  const bool ensemble = sweep->parsed() || calibrate_one || synthetic->parsed() || diagnose->parsed();
  spudsim::MpiRanks ranks(ensemble);
  if (!ranks.refusal().empty()) {
    std::cerr << "error: " << ranks.refusal() << "\n";
    return 2;
  }
  const auto dispatch = [&]() -> int {
    if (generate->parsed()) return spudsim::generate_models_command(models_out);
    if (run->parsed()) return spudsim::run_command(run_args);
    if (sweep->parsed()) return spudsim::sweep_command(sweep_args);
    if (export_->parsed()) return spudsim::export_command(export_args);
    if (zone->parsed()) return spudsim::zone_command(zone_args);
    if (render->parsed()) return spudsim::render_command(render_args);
    if (plot->parsed()) return spudsim::plot_command(plot_args);
    if (calibrate->parsed())
      return spudsim::calibrate_command(calibrate_args, calibrate->get_subcommands().at(0)->get_name());
    if (synthetic->parsed()) return spudsim::synthetic_bench_command(synthetic_args);
    if (diagnose->parsed()) return spudsim::diagnose_command(diagnose_args);
    if (verify->parsed()) return spudsim::verify_command();
    return 1;
  };
  try {
    return ranks.finish(dispatch());
  } catch (const spudsim::RankShareSent&) {  // a rank > 0 sent its share of the runs to rank 0
    return ranks.finish(0);
  }
}
