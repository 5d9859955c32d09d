#pragma once
// The figure of `spudsim diagnose`: for each analysed condition of a diagnosis.json
// (experiments/diagnosis/diagnosis_run.h), every candidate effect's profile deviance 2 (l(m_hat) - l(m))
// against its magnitude as a fraction of the largest simulated one (the effects have different units),
// with the interval's critical level: where a curve dips below the line, the magnitudes the bench allows.
// gnuplot draws it (pngcairo); the data go to plain files beside the script.
#include <string>
#include <vector>

namespace spudsim {

// Writes out_dir/profiles_<k>.dat and .png per analysed condition k (0-based, file order) and
// out_dir/profiles.gp; returns the PNGs' paths. Throws RenderError naming the file for a missing or
// unreadable diagnosis.json, naming gnuplot and its Debian package when it is missing.
std::vector<std::string> plot_diagnosis_profiles(const std::string& diagnosis_json, const std::string& out_dir,
                                                 const std::string& gnuplot = "gnuplot");

}  // namespace spudsim
