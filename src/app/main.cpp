// spudsim command line: `spudsim run SCENE [...]` and `spudsim verify`.
#include <CLI/CLI.hpp>

#include "app/commands.h"
#include "io/version.h"

int main(int argc, char** argv) {
  CLI::App app{"spudsim: DEM simulation of potato seed-metering machines"};
  app.set_version_flag("--version", spudsim::kVersion);
  app.require_subcommand(1);

  spudsim::RunArguments run_args;
  CLI::App* run = app.add_subcommand("run", "run a scene file");
  run->add_option("scene", run_args.scene, "scene file (YAML)")->required();
  run->add_option("--out", run_args.out, "output folder (default out/<scene name>/)");
  run->add_option("--set", run_args.overrides, "override a scene value before it is read, e.g. simulation.dt=1e-5")
      ->take_all()
      ->allow_extra_args(false);
  run->add_option("--restart", run_args.restart, "continue from this checkpoint");
  run->add_flag("--quiet", run_args.quiet, "no progress bar; a line every 10 % instead");

  CLI::App* verify = app.add_subcommand("verify", "run the built-in verification cases");

  CLI11_PARSE(app, argc, argv);
  if (run->parsed()) return spudsim::run_command(run_args);
  if (verify->parsed()) return spudsim::verify_command();
  return 1;
}
