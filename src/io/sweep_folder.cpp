#include "io/sweep_folder.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace spudsim {

namespace fs = std::filesystem;

std::string parameter_leaf(const std::string& parameter) {
  const auto dot = parameter.rfind('.');
  return dot == std::string::npos ? parameter : parameter.substr(dot + 1);
}

std::string sweep_run_folder(const std::string& out_dir, const std::string& parameter, const std::string& value,
                             std::uint64_t seed) {
  return (fs::path(out_dir) / (parameter_leaf(parameter) + "=" + value) / ("seed" + std::to_string(seed))).string();
}

SweepTable read_sweep_table(const std::string& dir) {
  const fs::path path = fs::path(dir) / "sweep.json";
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open");
  try {
    const nlohmann::json doc = nlohmann::json::parse(in);
    SweepTable t;
    t.parameter = doc.at("parameter").get<std::string>();
    t.values = doc.at("values").get<std::vector<std::string>>();
    for (const auto& job : doc.at("jobs"))
      t.jobs.push_back({job.at("value").get<std::string>(), job.at("seed").get<std::uint64_t>(),
                        job.at("status").get<std::string>()});
    return t;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path.string() + ": not a sweep table: " + e.what());
  }
}

}  // namespace spudsim
