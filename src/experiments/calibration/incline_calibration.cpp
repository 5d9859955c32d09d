#include "experiments/calibration/incline_calibration.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include <nlohmann/json.hpp>

#include "experiments/calibration/level_stats.h"
#include "experiments/calibration/report_files.h"

namespace spudsim {
namespace fs = std::filesystem;

namespace {

std::string number(double v, int digits = 4) { return report_number(v, digits); }

}  // namespace

InclineCalibrationSpec default_incline_spec(const std::string& scene, const std::string& out_dir) {
  InclineCalibrationSpec s;
  s.sweep.scene = scene;
  s.sweep.parameter = "interactions[0].rolling_friction";
  s.sweep.values = {"0.269", "0"};  // Table 4's potato-steel RF, and none: the shape's share
  s.sweep.replicates = 8;
  s.sweep.out_dir = out_dir;
  return s;
}

InclineCalibration measure_incline(const InclineCalibrationSpec& spec, const std::vector<SweepRecord>& records) {
  InclineCalibration c;
  c.runs = measure_runs<InclineRun>(records, [&](const std::string& results, InclineRun& r) {
    r.onset = incline_onset(results, spec.settings);
    r.measured = true;
  });
  for (const std::string& value : spec.sweep.values) {
    InclineLevel level;
    level.value = value;
    std::vector<double> angles;
    for (const InclineRun& r : c.runs)
      if (r.value == value && r.measured) {
        ++level.runs;
        if (r.onset.moved) angles.push_back(r.onset.angle_deg);
      }
    level.moved = int(angles.size());
    const LevelStats stats = level_stats(angles, spec.level);
    level.mean_deg = stats.mean;
    level.sd_deg = stats.sd;
    level.mean_ci = stats.ci;
    level.rf_of_mean = std::tan(level.mean_deg * M_PI / 180.0);
    c.levels.push_back(level);
  }
  return c;
}

InclineCalibration calibrate_incline(const InclineCalibrationSpec& spec, const SweepRunOptions& options) {
  return calibrate_by_sweep(spec.sweep, options,
                            [&](const std::vector<SweepRecord>& records) { return measure_incline(spec, records); });
}

std::vector<std::string> write_incline_report(const InclineCalibrationSpec& spec, const InclineCalibration& c) {
  const ReportFiles files = report_files(spec.sweep.out_dir, "incline");
  std::ostringstream t;
  t << "value,seed,measured,moved,onset_angle_deg,onset_time_s,final_tilt_deg,error\n";
  nlohmann::json runs = nlohmann::json::array();
  for (const InclineRun& r : c.runs) {
    t << r.value << "," << r.seed << "," << int(r.measured) << "," << int(r.onset.moved) << ","
      << number(r.onset.angle_deg, 6) << "," << number(r.onset.time, 6) << "," << number(r.onset.final_tilt_deg, 6)
      << ",\"" << r.error << "\"\n";
    nlohmann::json j = {{"value", r.value}, {"seed", r.seed}, {"measured", r.measured}, {"moved", r.onset.moved}};
    if (r.onset.moved) j["onset_angle_deg"] = r.onset.angle_deg;
    if (!r.error.empty()) j["error"] = r.error;
    runs.push_back(j);
  }
  const int pct = int(std::lround(100 * spec.level));
  std::ostringstream m;
  m << "# Inclined plane: onset of rolling\n\nScene " << spec.sweep.scene << "; " << spec.sweep.parameter
    << " at each value below, " << spec.sweep.replicates << " potatoes per value (one per seed, in a random "
    << "orientation); onset: a speed over the plate above " << spec.settings.speed_threshold << " m/s after "
    << spec.settings.settle_time << " s. The paper's Table 3 (potato-steel, with soil): RF " << spec.paper_rf << " (SD "
    << spec.paper_rf_sd << "), an angle of " << number(std::atan(spec.paper_rf) * 180.0 / M_PI, 3) << " degrees.\n\n| "
    << spec.sweep.parameter << " | runs | moved | onset angle (deg), mean [" << pct
    << " % interval] | SD (deg) | tan(mean angle) |\n|---|---|---|---|---|---|\n";
  nlohmann::json levels = nlohmann::json::array();
  for (const InclineLevel& l : c.levels) {
    m << "| " << l.value << " | " << l.runs << " | " << l.moved << " | " << number(l.mean_deg, 3) << " ["
      << number(l.mean_ci.lower, 3) << ", " << number(l.mean_ci.upper, 3) << "] | " << number(l.sd_deg, 3) << " | "
      << number(l.rf_of_mean, 3) << " |\n";
    nlohmann::json j = {{"value", l.value}, {"runs", l.runs}, {"moved", l.moved}};
    if (l.moved > 0) {
      j["mean_deg"] = l.mean_deg;
      j["rf_of_mean"] = l.rf_of_mean;
    }
    if (l.moved > 1) {
      j["mean_interval_deg"] = {l.mean_ci.lower, l.mean_ci.upper};
      j["sd_deg"] = l.sd_deg;
    }
    levels.push_back(j);
  }
  m << "\nA run at rolling friction 0 shows what the potato's shape alone holds; the difference to the run at "
       "the scene's value is the contact law's share. A potato that never moved held to the end of the tilt.\n";
  if (c.stopped) m << "\nStopped before every run finished.\n";
  const nlohmann::json j = {{"scene", spec.sweep.scene},
                            {"parameter", spec.sweep.parameter},
                            {"levels", levels},
                            {"runs", runs},
                            {"stopped", c.stopped}};
  return write_report(files, t.str(), m.str(), j);
}

}  // namespace spudsim
