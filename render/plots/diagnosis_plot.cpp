#include "render/plots/diagnosis_plot.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/child_process.h"
#include "render/plots/plot_script.h"
#include "render/render_error.h"

namespace spudsim {
namespace fs = std::filesystem;

std::vector<std::string> plot_diagnosis_profiles(const std::string& diagnosis_json, const std::string& out_dir,
                                                 const std::string& gnuplot) {
  std::ifstream in(diagnosis_json);
  if (!in) throw RenderError(diagnosis_json + ": no such file (the diagnosis' JSON)");
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw RenderError(diagnosis_json + ": not a diagnosis JSON: " + e.what());
  }
  const fs::path dir = fs::absolute(out_dir);
  fs::create_directories(dir);
  std::ostringstream script;
  // noenhanced: effect names have underscores, which gnuplot's enhanced text would take for subscripts.
  script << "set terminal pngcairo noenhanced size 900,560 font 'sans,10'\nset grid\nset key top left\n"
         << "set xlabel 'magnitude / largest simulated magnitude (-)'\nset ylabel 'profile deviance 2 (l(m_hat) - "
            "l(m)) phi / phi_m (-)'\n";
  std::vector<std::string> pngs;
  int k = 0;
  for (const auto& c : doc.value("conditions", nlohmann::json::array())) {
    if (!c.value("analysed", false)) continue;
    const fs::path data = dir / ("profiles_" + std::to_string(k) + ".dat");
    const fs::path png = dir / ("profiles_" + std::to_string(k) + ".png");
    std::ofstream out(data);
    std::vector<std::string> titles;
    double critical = 0.0;
    for (const auto& e : c.value("ranking", nlohmann::json::array())) {
      if (!e.contains("profile") || e["profile"].empty()) continue;
      const double m_max = e["profile"].back()[0].get<double>();
      // The interval's scale (response_fit.h): the profile is on phi's, the critical value on phi_m's.
      const double to_interval =
          e.value("dispersion", 1.0) / e.value("interval_dispersion", e.value("dispersion", 1.0));
      out << "# " << e["effect"].get<std::string>() << "\n";
      for (const auto& point : e["profile"])
        out << (m_max > 0 ? point[0].get<double>() / m_max : 0.0) << " " << point[1].get<double>() * to_interval
            << "\n";
      out << "\n\n";  // a gnuplot data block per effect
      std::ostringstream title;
      title << e["effect"].get<std::string>() << " (largest " << m_max << ")";
      titles.push_back(title.str());
      critical = e.value("critical", critical);
    }
    if (!out) throw RenderError(data.string() + ": cannot write");
    if (titles.empty()) continue;
    script << "set output " << gnuplot_quoted(png.string()) << "\nset title "
           << gnuplot_quoted("Condition " + c.value("name", std::string())) << "\nplot ";
    for (std::size_t i = 0; i < titles.size(); ++i)
      script << gnuplot_quoted(data.string()) << " index " << i << " using 1:2 with lines lw 2 title "
             << gnuplot_quoted(titles[i]) << ", ";
    script << critical << " with lines dt 2 lc rgb '#666666' title 'interval level'\n";
    pngs.push_back(png.string());
    ++k;
  }
  const fs::path gp = dir / "profiles.gp";
  {
    std::ofstream out(gp);
    out << script.str();
    if (!out) throw RenderError(gp.string() + ": cannot write");
  }
  if (pngs.empty()) return pngs;
  for (const std::string& p : pngs) fs::remove(p);
  ChildProcess child = [&] {
    ChildOptions options;
    options.missing_hint = "gnuplot-nox (apt-get install gnuplot-nox, or ./setup.sh)";
    try {
      return ChildProcess({gnuplot, gp.string()}, options);
    } catch (const ChildProcessError& e) {
      throw RenderError(e.what());
    }
  }();
  if (const int status = child.finish(); status != 0)
    throw RenderError(gnuplot + " failed on " + gp.string() + " (exit status " + std::to_string(status) + "):\n" +
                      child.stderr_tail());
  for (const std::string& p : pngs)
    if (!fs::exists(p)) throw RenderError(gnuplot + " did not write " + p + ":\n" + child.stderr_tail());
  return pngs;
}

}  // namespace spudsim
