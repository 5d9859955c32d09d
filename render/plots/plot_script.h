#pragma once
// The gnuplot script behind `spudsim plot` (plots.h): the paper's time series as PNG figures with
// labelled axes and units, from the CSV files `spudsim export` writes (io/csv_export.h). gnuplot draws
// them (a well-kept plotting tool: axes, ticks, legends and fonts done properly) through its pngcairo
// terminal, which needs no display. Text only here, so it is tested without gnuplot.
#include <string>
#include <vector>

namespace spudsim {

// A gnuplot single-quoted string: no escapes inside but '' for a quote (paths and labels of every script).
std::string gnuplot_quoted(const std::string& text);

// One figure: a CSV file of each run, the columns plotted, and the text around them.
struct PlotFigure {
  std::string file;  // PNG name in the output folder
  std::string title;
  std::string xlabel, ylabel;  // with units
  std::string csv;             // activity.csv, passages.csv or clearing.csv
  std::string columns;         // gnuplot `using` columns, e.g. "1:3"
  std::string style;           // gnuplot `with`, e.g. "lines lw 2"
  int y_column = 0;            // 1-based CSV column that must hold a value >= 0 for a row to count as data
};

// zone_velocity.png and zone_angular_velocity.png (Figs 11, 16), seeds_per_large_spoon.png (stage I
// count of each passage against its collect time: Figs 13, 17), clearing.png (Figs 15, 18).
std::vector<PlotFigure> paper_figures();

// One line of a figure: a run's CSV folder, its legend entry and colour.
struct PlotLine {
  std::string data_dir;  // absolute: the script runs from any folder
  std::string label;     // legend title; empty: no entry (a further replicate of a sweep level)
  int colour = 0;        // palette index (colour_map.h categorical): one per results file or level
};

// The script: pngcairo at width x height, each figure f with lines_of[f] (not empty) into
// out_dir/figures[f].file (out_dir absolute). Quotes in paths and labels are escaped.
std::string gnuplot_script(const std::vector<PlotFigure>& figures, const std::vector<std::vector<PlotLine>>& lines_of,
                           const std::string& out_dir, int width, int height);

}  // namespace spudsim
