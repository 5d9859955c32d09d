#include "render/plots/plot_script.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "render/frames/colour_map.h"

namespace spudsim {

std::string gnuplot_quoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

namespace {

std::string hex_colour(int k) {
  const Rgb c = categorical(std::size_t(k));
  char text[16];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", int(std::lround(255 * c.r)), int(std::lround(255 * c.g)),
                int(std::lround(255 * c.b)));
  return text;
}

}  // namespace

std::vector<PlotFigure> paper_figures() {
  const std::string lines = "lines lw 2";
  return {
      {"zone_velocity.png", "Activity zone: mean velocity of the potatoes (paper Figs 11, 16)", "time (s)",
       "mean velocity (m/s)", "activity.csv", "1:3", lines, 3},
      {"zone_angular_velocity.png", "Activity zone: mean angular velocity of the potatoes (paper Figs 11, 16)",
       "time (s)", "mean angular velocity (rad/s)", "activity.csv", "1:4", lines, 4},
      // held_I is -1 where a passage was not counted: NaN leaves the point out.
      {"seeds_per_large_spoon.png", "Seeds in each large spoon after collecting, stage I (paper Figs 13, 17)",
       "collect time (s)", "seeds per large spoon", "passages.csv", "4:($5 >= 0 ? $5 : NaN)",
       "linespoints lw 1.5 pt 7 ps 0.7", 5},
      {"clearing.png", "Potatoes entering the clearing zone, per sample (paper Figs 15, 18)", "time (s)",
       "potatoes entering per sample", "clearing.csv", "1:2", "linespoints lw 1.5 pt 7 ps 0.5", 2},
  };
}

std::string gnuplot_script(const std::vector<PlotFigure>& figures, const std::vector<std::vector<PlotLine>>& lines_of,
                           const std::string& out_dir, int width, int height) {
  std::ostringstream s;
  s << "# Written by spudsim plot: the paper's time series from the CSV files in data/ (spudsim export).\n"
    << "# Run again with: gnuplot " << out_dir << "/plots.gp\n"
    << "set terminal pngcairo size " << width << "," << height << " noenhanced font 'sans,11'\n"
    << "set datafile separator ','\n"
    << "set grid\n"
    << "set yrange [0:*]\n"  // every series is a speed or a count: the axis starts at zero
    << "set key outside right top\n";
  for (std::size_t f = 0; f < figures.size() && f < lines_of.size(); ++f) {
    const PlotFigure& fig = figures[f];
    s << "\nset output " << gnuplot_quoted(out_dir + "/" + fig.file) << "\n"
      << "set title " << gnuplot_quoted(fig.title) << "\n"
      << "set xlabel " << gnuplot_quoted(fig.xlabel) << "\n"
      << "set ylabel " << gnuplot_quoted(fig.ylabel) << "\n"
      << "plot";
    for (std::size_t k = 0; k < lines_of[f].size(); ++k) {
      const PlotLine& l = lines_of[f][k];
      s << (k ? ", \\\n     " : " ") << gnuplot_quoted(l.data_dir + "/" + fig.csv) << " skip 1 using " << fig.columns
        << " with " << fig.style << " lc rgb '" << hex_colour(l.colour) << "' "
        << (l.label.empty() ? std::string("notitle") : "title " + gnuplot_quoted(l.label));
    }
    s << "\nunset output\n";
  }
  return s.str();
}

}  // namespace spudsim
