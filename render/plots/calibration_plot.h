#pragma once
// The figure of `spudsim calibrate all`: every device's reading at the middle coefficient (Table 4's)
// over the bench's value, with its interval, beside the bench's own spread (1 +- SD / value), so devices
// with readings on different scales (a friction, a restitution, an angle) share one axis. gnuplot draws
// it from the suite's calibration.csv (experiments/calibration/calibration_suite.h).
#include <string>

namespace spudsim {

// The gnuplot script that draws `csv` (absolute path) into `png`.
std::string calibration_plot_script(const std::string& csv, const std::string& png, int width = 1000, int height = 560);

// Writes out_dir/calibration.gp and out_dir/calibration.png; returns the PNG's path. Throws RenderError
// naming gnuplot and its Debian package when it is missing, or quoting gnuplot's error.
std::string plot_calibration_summary(const std::string& csv, const std::string& out_dir,
                                     const std::string& gnuplot = "gnuplot");

}  // namespace spudsim
