#include "app/metering_report.h"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace spudsim {

namespace {

void print_report(std::ostream& out, const nlohmann::json& j) {
  char line[256];
  std::snprintf(line, sizeof line, "%-15s %9s %7s %12s\n", "stage", "passages", "seeds", "per passage");
  out << line;
  const char* stages[4][2] = {{"collecting", "I   collecting"},
                              {"bridging", "II  bridging"},
                              {"carrying", "III carrying"},
                              {"throwing", "IV  throwing"}};
  for (const auto& [key, label] : stages) {
    const nlohmann::json& s = j.at("stage_totals").at(key);
    std::snprintf(line, sizeof line, "%-15s %9d %7.0f %12.2f\n", label, s.at("passages").get<int>(),
                  s.at("seeds").get<double>(), s.at("mean_per_passage").get<double>());
    out << line;
  }
  if (j.contains("D")) {
    const auto& d = j.at("D_interval");
    std::snprintf(line, sizeof line,
                  "D %.1f %% (95 %% interval %.1f-%.1f), M1 %.1f %%, multiples %.1f %%, from %d complete passages\n",
                  j.at("D").get<double>(), d.at(0).get<double>(), d.at(1).get<double>(), j.at("M1").get<double>(),
                  j.at("multiple").get<double>(), j.at("complete_passages").get<int>());
    out << line;
  }
  for (const auto& w : j.value("warnings", nlohmann::json::array())) out << "warning: " << w.get<std::string>() << "\n";
}

}  // namespace

void print_metering_report(std::ostream& out, const std::string& summary_json_path) {
  std::ifstream in(summary_json_path);
  try {
    print_report(out, nlohmann::json::parse(in));  // a missing key or a wrong type throws too
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(summary_json_path + ": cannot read the run summary: " + e.what());
  }
}

}  // namespace spudsim
