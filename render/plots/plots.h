#pragma once
// `spudsim plot`'s work: the paper's time series of one or more metering runs as PNG figures (the
// figures and the gnuplot script: plot_script.h). Each run's /device series are exported to CSV
// (io/csv_export.h) into OUT/data/<k>/, the script is written to OUT/plots.gp beside them (edit and
// rerun it with gnuplot), and gnuplot draws OUT/<figure>.png. The results files are only read.
#include <functional>
#include <string>
#include <vector>

namespace spudsim {

struct PlotRequest {
  // results.h5 files of metering runs (or run folders holding one), or a single sweep folder (holding
  // sweep.json from `spudsim sweep`), whose finished runs are plotted by level.
  std::vector<std::string> inputs;
  std::vector<std::string> labels;  // one per results file, or per sweep level; empty: defaults
  std::string out_dir;              // created if missing
  int width = 900, height = 560;    // pixels
  std::string gnuplot = "gnuplot";  // the command (on PATH, or a path)
};

// A run to plot, its legend entry and its colour.
struct PlotInput {
  std::string results;  // results.h5
  std::string label;    // empty: the same level as an earlier input (no second legend entry)
  int colour = 0;       // one per results file, or per sweep level
};

// The runs of a request, in order. Results files get the labels given or their folder's name; a sweep
// folder gives its runs with status ok, value by value in the sweep's order, labelled "<leaf> = <value>"
// (or by --labels, one per value) on the first run of each value. Throws RenderError: a missing input,
// a sweep folder among other inputs, labels not one per file or level, a sweep with no finished run.
std::vector<PlotInput> plot_inputs(const PlotRequest& request);

// Writes the figures; returns their paths. A figure no run has data for (a run too short for a
// passage) is left out, with a line to `on_message`. Throws RenderError: a results file without /device
// (or missing, or not HDF5), gnuplot not found (naming the Debian package), gnuplot failing (its
// messages), a figure it did not write.
std::vector<std::string> render_plots(const PlotRequest& request,
                                      const std::function<void(const std::string&)>& on_message);

}  // namespace spudsim
