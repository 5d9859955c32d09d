#include "experiments/diagnosis/simulated_run.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "experiments/calibration/level_stats.h"
#include "io/results_reader.h"

namespace spudsim {

namespace {

void read_secondary_measures(const ResultsReader& reader, RunCounts& run) {
  if (const std::optional<double> x = reader.device_attributes().theoretical_spacing) run.theoretical_spacing = *x;
  std::vector<double> x = reader.deliveries().ground_x;  // empty where the file has none
  std::sort(x.begin(), x.end());
  for (std::size_t i = 0; i + 1 < x.size(); ++i) run.spacings.push_back(x[i + 1] - x[i]);
  const ActivitySeries activity = reader.activity();  // empty where the file has none
  const std::vector<double>& time = activity.time;
  const std::vector<int>& count = activity.count;
  const std::vector<double>& speed = activity.mean_speed;
  std::vector<double> settled;
  for (std::size_t i = 0; i < time.size() && i < count.size() && i < speed.size(); ++i)
    if (time[i] >= kZoneSettledTime - 1e-9 && count[i] > 0) settled.push_back(speed[i]);
  if (!settled.empty()) {
    const LevelStats s = level_stats(settled);
    run.zone_velocity = ZoneVelocity{s.mean, s.n > 1 ? s.sd : 0.0};
  }
}

}  // namespace

SimulatedRun read_simulated_run(const std::string& path) {
  SimulatedRun out;
  RunCounts& run = out.run;
  try {
    const ResultsReader reader(path);
    if (!reader.has_device())
      throw std::runtime_error(path + ": no /device group: not the results of a metering run (a scene with device:)");
    const PassageSeries passages = reader.passages();
    if (!passages.present) throw std::runtime_error(path + ": no /device/passages group");
    const std::vector<std::array<int, 4>>& held = passages.held;
    const std::vector<int>& complete = passages.complete;
    if (held.size() != complete.size())
      throw std::runtime_error(path + ": /device/passages: held has " + std::to_string(4 * held.size()) +
                               " values for " + std::to_string(complete.size()) + " passages (expected 4 each)");
    for (std::size_t i = 0; i < complete.size(); ++i) {
      if (complete[i] == 0) continue;  // stage IV not final (the run ended while it was carried)
      PassageCounts p;
      for (int s = 0; s < kStageCount; ++s) {
        int n = held[i][std::size_t(s)];
        if (n < 0)
          throw std::runtime_error(path + ": /device/passages: complete passage " + std::to_string(i) +
                                   " has no count at stage " + std::to_string(s + 1));
        if (s > 0 && n > p.held[std::size_t(s - 1)]) {
          n = p.held[std::size_t(s - 1)];
          ++out.capped;
        }
        p.held[std::size_t(s)] = n;
      }
      run.passages.push_back(p);
    }
    read_secondary_measures(reader, run);
  } catch (const Hdf5Error& e) {
    throw std::runtime_error(e.what());  // the reader's messages name the file
  }
  if (const std::string problem = check_run(run); !problem.empty()) throw std::runtime_error(path + ": " + problem);
  return out;
}

}  // namespace spudsim
