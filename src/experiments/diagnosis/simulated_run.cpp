#include "experiments/diagnosis/simulated_run.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "experiments/calibration/level_stats.h"
#include "io/hdf5_handle.h"

namespace spudsim {

namespace {

void read_secondary_measures(hid_t device, RunCounts& run) {
  if (H5Aexists(device, "theoretical_spacing") > 0) run.theoretical_spacing = read_double_attribute(device, "theoretical_spacing");
  if (link_exists(device, "deliveries")) {
    const H5Id deliveries = open_group(device, "deliveries");
    if (link_exists(deliveries.get(), "ground_x")) {
      std::vector<double> x = read_doubles(deliveries.get(), "ground_x");
      std::sort(x.begin(), x.end());
      for (std::size_t i = 0; i + 1 < x.size(); ++i) run.spacings.push_back(x[i + 1] - x[i]);
    }
  }
  if (link_exists(device, "activity")) {
    const H5Id activity = open_group(device, "activity");
    const std::vector<double> time = read_doubles(activity.get(), "time");
    const std::vector<double> count = read_doubles(activity.get(), "count");
    const std::vector<double> speed = read_doubles(activity.get(), "mean_speed");
    std::vector<double> settled;
    for (std::size_t i = 0; i < time.size() && i < count.size() && i < speed.size(); ++i)
      if (time[i] >= kZoneSettledTime - 1e-9 && count[i] > 0.0) settled.push_back(speed[i]);
    if (!settled.empty()) {
      const LevelStats s = level_stats(settled);
      run.zone_velocity = ZoneVelocity{s.mean, s.n > 1 ? s.sd : 0.0};
    }
  }
}

}  // namespace

SimulatedRun read_simulated_run(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw std::runtime_error(path + ": no such file");
  silence_hdf5_errors();
  if (H5Fis_hdf5(path.c_str()) <= 0) throw std::runtime_error(path + ": not an HDF5 file");
  SimulatedRun out;
  RunCounts& run = out.run;
  try {
    const H5Id file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open " + path);
    if (!link_exists(file.get(), "device"))
      throw std::runtime_error(path + ": no /device group: not the results of a metering run (a scene with device:)");
    const H5Id device = open_group(file.get(), "device");
    const H5Id passages = open_group(device.get(), "passages");
    const std::vector<double> held = read_doubles(passages.get(), "held");
    const std::vector<double> complete = read_doubles(passages.get(), "complete");
    if (held.size() != 4 * complete.size())
      throw std::runtime_error(path + ": /device/passages: held has " + std::to_string(held.size()) +
                               " values for " + std::to_string(complete.size()) + " passages (expected 4 each)");
    for (std::size_t i = 0; i < complete.size(); ++i) {
      if (complete[i] == 0.0) continue;   // stage IV not final (the run ended while it was carried)
      PassageCounts p;
      for (int s = 0; s < kStageCount; ++s) {
        int n = int(held[4 * i + std::size_t(s)]);
        if (n < 0) throw std::runtime_error(path + ": /device/passages: complete passage " + std::to_string(i) +
                                            " has no count at stage " + std::to_string(s + 1));
        if (s > 0 && n > p.held[std::size_t(s - 1)]) {
          n = p.held[std::size_t(s - 1)];
          ++out.capped;
        }
        p.held[std::size_t(s)] = n;
      }
      run.passages.push_back(p);
    }
    read_secondary_measures(device.get(), run);
  } catch (const Hdf5Error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  if (const std::string problem = check_run(run); !problem.empty()) throw std::runtime_error(path + ": " + problem);
  return out;
}

}  // namespace spudsim
