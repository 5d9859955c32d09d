// `spudsim plot RESULTS.h5 [RESULTS2.h5 ...] --out DIR [--labels "RF 0.01,RF 0.06"] [--size 900x560]`
// or `spudsim plot SWEEP_DIR --out DIR`: the paper's time series (Figs 11, 13, 15-18) of metering runs as
// PNG figures, drawn by gnuplot from the runs' exported CSV series (render/plots/plots.h).
#include <CLI/CLI.hpp>

#include <iostream>
#include <sstream>

#include "app/commands.h"
#include "render/frames/render_job.h"
#include "render/plots/plots.h"
#include "render/render_error.h"

namespace spudsim {

CLI::App* add_plot_subcommand(CLI::App& app, PlotArguments& args) {
  CLI::App* plot =
      app.add_subcommand("plot", "plot metering runs' sensor series (zone velocity, seeds per spoon, clearing) as PNG");
  plot->add_option("inputs", args.inputs, "results.h5 files of metering runs, or one sweep folder (sweep.json)")
      ->required();
  plot->add_option("-o,--out", args.out, "folder for the PNG figures, plots.gp and data/ (created)")->required();
  plot->add_option("--labels", args.labels, "legend labels, comma-separated: one per results file (or sweep value)");
  plot->add_option("--size", args.size, "figure size WIDTHxHEIGHT (pixels)")->capture_default_str();
  return plot;
}

int plot_command(const PlotArguments& args) {
  try {
    PlotRequest r;
    r.inputs = args.inputs;
    r.out_dir = args.out;
    // Split by hand, not by CLI11's delimiter, so a label keeps its spaces ("RF 0.01").
    std::istringstream labels(args.labels);
    for (std::string label; std::getline(labels, label, ',');) r.labels.push_back(label);
    parse_size(args.size, r.width, r.height);
    const auto figures = render_plots(r, [](const std::string& line) { std::cout << line << "\n" << std::flush; });
    std::cout << figures.size() << " figures -> " << args.out << "\n";
    return 0;
  } catch (const RenderError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace spudsim
