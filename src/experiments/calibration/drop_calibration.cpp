#include "experiments/calibration/drop_calibration.h"

#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "experiments/calibration/report_files.h"

namespace spudsim {

DropCalibrationSpec default_drop_spec(const std::string& scene, const std::string& out_dir) {
  DropCalibrationSpec s;
  s.sweep.scene = scene;
  s.sweep.parameter = "interactions[0].restitution";
  s.sweep.values = {"0.5", "0.71", "0.9"};
  s.sweep.replicates = 6;
  s.sweep.out_dir = out_dir;
  return s;
}

DropCalibration measure_drop(const DropCalibrationSpec& spec, const std::vector<SweepRecord>& records) {
  DropCalibration c;
  c.runs = measure_runs<DropRun>(records, [](const std::string& results, DropRun& r) {
    r.rebound = drop_rebound(results);
    r.measured = r.rebound.rebounded;
    if (!r.measured) r.error = "no rebound peak before the run ended";
  });
  for (const std::string& value : spec.sweep.values) {
    DropLevel level;
    level.value = value;
    std::vector<double> e;
    for (const DropRun& r : c.runs)
      if (r.value == value && r.measured) e.push_back(r.rebound.restitution);
    level.runs = int(e.size());
    level.e = level_stats(e, spec.level);
    c.levels.push_back(level);
  }
  return c;
}

DropCalibration calibrate_drop(const DropCalibrationSpec& spec, const SweepRunOptions& options) {
  return calibrate_by_sweep(spec.sweep, options,
                            [&](const std::vector<SweepRecord>& records) { return measure_drop(spec, records); });
}

std::vector<std::string> write_drop_report(const DropCalibrationSpec& spec, const DropCalibration& c) {
  const ReportFiles files = report_files(spec.sweep.out_dir, "drop");
  std::ostringstream t;
  t << "value,seed,measured,drop_height_m,rebound_height_m,restitution,error\n";
  nlohmann::json runs = nlohmann::json::array();
  for (const DropRun& r : c.runs) {
    t << r.value << "," << r.seed << "," << int(r.measured) << "," << report_number(r.rebound.drop_height, 6) << ","
      << report_number(r.rebound.rebound_height, 6) << "," << report_number(r.rebound.restitution, 6) << ",\""
      << r.error << "\"\n";
    nlohmann::json j = {{"value", r.value}, {"seed", r.seed}, {"measured", r.measured}};
    if (r.measured) j["restitution"] = r.rebound.restitution;
    if (!r.error.empty()) j["error"] = r.error;
    runs.push_back(j);
  }
  const int pct = int(std::lround(100 * spec.level));
  std::ostringstream m;
  m << "# Drop test: measured restitution against the pair restitution given\n\nScene " << spec.sweep.scene << "; "
    << spec.sweep.parameter << " at each value below, " << spec.sweep.replicates
    << " potatoes per value (one per seed, released in a random orientation); e = sqrt(h / H) from the centre "
       "of mass (src/experiments/calibration/drop_rebound.h).\n\n| "
    << spec.sweep.parameter << " (given) | runs | measured e, mean [" << pct
    << " % interval] | SD |\n|---|---|---|---|\n";
  nlohmann::json levels = nlohmann::json::array();
  for (const DropLevel& l : c.levels) {
    m << "| " << l.value << " | " << l.runs << " | " << report_number(l.e.mean, 3) << " ["
      << report_number(l.e.ci.lower, 3) << ", " << report_number(l.e.ci.upper, 3) << "] | " << report_number(l.e.sd, 3)
      << " |\n";
    nlohmann::json j = {{"value", l.value}, {"runs", l.runs}};
    if (l.runs > 0) j["mean_e"] = l.e.mean;
    if (l.runs > 1) {
      j["mean_e_interval"] = {l.e.ci.lower, l.e.ci.upper};
      j["sd_e"] = l.e.sd;
    }
    levels.push_back(j);
  }
  m << "\nThe measured e is below the given one by what an off-centre impact turns into spin; a single sphere "
       "would give it back exactly.\n";
  if (c.stopped) m << "\nStopped before every run finished.\n";
  const nlohmann::json j = {{"scene", spec.sweep.scene},
                            {"parameter", spec.sweep.parameter},
                            {"levels", levels},
                            {"runs", runs},
                            {"stopped", c.stopped}};
  return write_report(files, t.str(), m.str(), j);
}

}  // namespace spudsim
