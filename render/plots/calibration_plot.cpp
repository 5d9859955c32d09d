#include "render/plots/calibration_plot.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/child_process.h"
#include "render/plots/plot_script.h"
#include "render/render_error.h"

namespace spudsim {
namespace fs = std::filesystem;

std::string calibration_plot_script(const std::string& csv, const std::string& png, int width, int height) {
  // Columns of calibration.csv: 1 device, 2 plate, 5 bench, 6 bench_sd, 10 reading_at_middle, 11-12 its
  // interval. "-" cells are not numbers, so gnuplot leaves those points out.
  std::ostringstream s;
  s << "set terminal pngcairo size " << width << "," << height << " font 'sans,10'\n"
    << "set output " << gnuplot_quoted(png) << "\n"
    << "set datafile separator ','\n"
    << "set key top left autotitle columnhead\n"
    << "set title 'Calibration devices: simulated reading at the Table 4 coefficient / bench reading'\n"
    << "set ylabel 'reading / bench value (-)'\n"
    << "set xtics rotate by -30\n"
    << "set grid ytics\n"
    << "set offsets 0.5, 0.5, 0, 0\n"
    << "set arrow from graph 0, first 1 to graph 1, first 1 nohead dt 2 lc rgb '#666666'\n"
    << "plot " << gnuplot_quoted(csv)
    << " using ($0 - 0.1):($10 / $5):($11 / $5):($12 / $5):xtic(stringcolumn(1).' '.stringcolumn(2)) "
       "with yerrorbars pt 7 ps 1.2 lc rgb '#d62728' title 'simulated, 95 % interval', \\\n     "
    << gnuplot_quoted(csv)
    << " using ($0 + 0.1):(1):(1 - $6 / $5):(1 + $6 / $5) with yerrorbars pt 5 ps 1 lc rgb '#1f77b4' "
       "title 'bench +- SD'\n";
  return s.str();
}

std::string plot_calibration_summary(const std::string& csv, const std::string& out_dir, const std::string& gnuplot) {
  const fs::path dir = fs::absolute(out_dir);
  const fs::path png = dir / "calibration.png", script = dir / "calibration.gp";
  std::error_code ec;
  if (!fs::is_regular_file(csv, ec)) throw RenderError(csv + ": no such file (the suite's table)");
  fs::remove(png, ec);
  {
    std::ofstream out(script);
    out << calibration_plot_script(fs::absolute(csv).string(), png.string());
    if (!out) throw RenderError(script.string() + ": cannot write");
  }
  ChildProcess child = [&] {
    ChildOptions options;
    options.missing_hint = "gnuplot-nox (apt-get install gnuplot-nox, or ./setup.sh)";
    try {
      return ChildProcess({gnuplot, script.string()}, options);
    } catch (const ChildProcessError& e) {
      throw RenderError(e.what());
    }
  }();
  if (const int status = child.finish(); status != 0)
    throw RenderError(gnuplot + " failed on " + script.string() + " (exit status " + std::to_string(status) + "):\n" +
                      child.stderr_tail());
  if (!fs::exists(png)) throw RenderError(gnuplot + " did not write " + png.string() + ":\n" + child.stderr_tail());
  return png.string();
}

}  // namespace spudsim
