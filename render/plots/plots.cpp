#include "render/plots/plots.h"

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/child_process.h"
#include "io/csv_export.h"
#include "io/sweep_folder.h"
#include "render/frames/render_job.h"
#include "render/plots/plot_script.h"
#include "render/render_error.h"

namespace spudsim {

namespace fs = std::filesystem;

namespace {

// Rows of a CSV file (after its header) whose 1-based `column` holds a number >= 0: the points a
// figure would draw (passages.csv's held_I is -1 where not counted).
std::size_t data_rows(const fs::path& csv, int column) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  std::size_t n = 0;
  while (std::getline(in, line)) {
    std::istringstream cells(line);
    std::string cell;
    for (int c = 0; c < column && std::getline(cells, cell, ','); ++c) {}
    char* end = nullptr;
    const double v = std::strtod(cell.c_str(), &end);
    if (end != cell.c_str() && v >= 0.0) ++n;
  }
  return n;
}

std::string count_text(std::size_t n, const std::string& what) { return std::to_string(n) + " " + what; }

// The finished runs of a sweep folder, value by value.
std::vector<PlotInput> sweep_inputs(const fs::path& dir, const std::vector<std::string>& labels) {
  const SweepTable table = [&] {
    try {
      return read_sweep_table(dir.string());
    } catch (const std::runtime_error& e) {
      throw RenderError(e.what());
    }
  }();
  if (!labels.empty() && labels.size() != table.values.size())
    throw RenderError("--labels: " + count_text(labels.size(), "labels") + " for a sweep of " +
                      count_text(table.values.size(), "values"));
  const std::string leaf = parameter_leaf(table.parameter);
  std::vector<PlotInput> out;
  for (std::size_t v = 0; v < table.values.size(); ++v) {
    bool first = true;
    for (const SweepTableJob& job : table.jobs) {
      if (job.value != table.values[v] || job.status != "ok") continue;
      // The folder by the sweep's layout, not the recorded path, so a moved sweep still plots.
      const fs::path run = sweep_run_folder(dir.string(), table.parameter, table.values[v], job.seed);
      out.push_back({(run / "results.h5").string(),
                     first ? (labels.empty() ? leaf + " = " + table.values[v] : labels[v]) : "", int(v)});
      first = false;
    }
  }
  if (out.empty()) throw RenderError((dir / "sweep.json").string() + ": no run of this sweep finished (status ok)");
  return out;
}

}  // namespace

std::vector<PlotInput> plot_inputs(const PlotRequest& request) {
  if (request.inputs.empty()) throw RenderError("spudsim plot: give one or more results files, or a sweep folder");
  std::vector<PlotInput> out;
  for (std::size_t k = 0; k < request.inputs.size(); ++k) {
    fs::path p = request.inputs[k];
    if (fs::is_directory(p) && fs::exists(p / "sweep.json")) {
      if (request.inputs.size() != 1)
        throw RenderError(p.string() + ": a sweep folder is plotted on its own, not with other inputs");
      return sweep_inputs(p, request.labels);
    }
    if (fs::is_directory(p)) {
      if (!fs::exists(p / "results.h5"))
        throw RenderError(p.string() + ": a folder with neither sweep.json (a sweep) nor results.h5 (a run)");
      p /= "results.h5";
    }
    if (!fs::exists(p)) throw RenderError(p.string() + ": no such file");
    // By default a run is known by its folder (out/baseline/results.h5: "baseline").
    const std::string folder = fs::absolute(p).parent_path().filename().string();
    out.push_back({p.string(), folder.empty() ? p.stem().string() : folder, int(k)});
  }
  if (!request.labels.empty()) {
    if (request.labels.size() != out.size())
      throw RenderError("--labels: " + count_text(request.labels.size(), "labels") + " for " +
                        count_text(out.size(), "results files"));
    for (std::size_t k = 0; k < out.size(); ++k) out[k].label = request.labels[k];
  }
  return out;
}

std::vector<std::string> render_plots(const PlotRequest& request,
                                      const std::function<void(const std::string&)>& on_message) {
  const std::vector<PlotInput> inputs = plot_inputs(request);
  make_output_folder(request.out_dir);
  const fs::path out = fs::absolute(request.out_dir);
  std::vector<std::string> data;
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    data.push_back((out / "data" / std::to_string(k)).string());
    try {
      export_device_csv(inputs[k].results, data.back());
    } catch (const ExportError& e) {
      throw RenderError(e.what());
    }
  }

  std::vector<PlotFigure> figures;
  std::vector<std::vector<PlotLine>> lines_of;
  for (const PlotFigure& f : paper_figures()) {
    std::vector<PlotLine> lines;
    for (std::size_t k = 0; k < inputs.size(); ++k)
      if (data_rows(fs::path(data[k]) / f.csv, f.y_column) > 0)
        lines.push_back({data[k], inputs[k].label, inputs[k].colour});
    if (lines.empty()) {
      on_message(f.file + ": not drawn, no run has data in " + f.csv);
      continue;
    }
    fs::remove(out / f.file);  // so a figure gnuplot failed to write is not an old one
    figures.push_back(f);
    lines_of.push_back(lines);
  }
  if (figures.empty()) throw RenderError("spudsim plot: no run has any sensor samples to plot");
  const fs::path script = out / "plots.gp";
  {
    std::ofstream s(script);
    s << gnuplot_script(figures, lines_of, out.string(), request.width, request.height);
    if (!s.good()) throw RenderError("cannot write " + script.string());
  }

  ChildProcess gnuplot = [&] {
    ChildOptions options;
    options.missing_hint =
        "spudsim plot needs this command to draw the figures; install the Debian package "
        "gnuplot-nox (apt-get install gnuplot-nox, or ./setup.sh)";
    try {
      return ChildProcess({request.gnuplot, script.string()}, options);
    } catch (const ChildProcessError& e) {
      throw RenderError(e.what());
    }
  }();
  if (const int status = gnuplot.finish(); status != 0)
    throw RenderError(request.gnuplot + " failed on " + script.string() + " (exit status " + std::to_string(status) +
                      "):\n" + gnuplot.stderr_tail());
  std::vector<std::string> written;
  for (const PlotFigure& f : figures) {
    const fs::path png = out / f.file;
    if (!fs::exists(png))
      throw RenderError(request.gnuplot + " did not write " + png.string() + ":\n" + gnuplot.stderr_tail());
    written.push_back(png.string());
    on_message(f.file + " -> " + png.string());
  }
  return written;
}

}  // namespace spudsim
