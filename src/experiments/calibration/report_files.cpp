#include "experiments/calibration/report_files.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace spudsim {
namespace fs = std::filesystem;

ReportFiles report_files(const std::string& out_dir, const std::string& stem) {
  fs::create_directories(out_dir);
  const fs::path dir(out_dir);
  return {(dir / (stem + ".csv")).string(), (dir / (stem + ".md")).string(), (dir / (stem + ".json")).string()};
}

void write_report_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error(path + ": cannot write");
}

std::vector<std::string> write_report(const ReportFiles& files, const std::string& csv, const std::string& md,
                                      const nlohmann::json& json) {
  write_report_text(files.csv, csv);
  write_report_text(files.md, md);
  write_report_text(files.json, json.dump(2) + "\n");
  return {files.csv, files.md, files.json};
}

std::string report_number(double v, int digits) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

std::string finished_results(const SweepRecord& record, std::string& error) {
  if (record.result.status != JobStatus::kOk) {
    error = std::string("run ") + to_string(record.result.status) + " (see " + record.log_path + ")";
    return "";
  }
  return (fs::path(record.out_dir) / "results.h5").string();
}

}  // namespace spudsim
