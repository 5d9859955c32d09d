#include "experiments/calibration/slide_calibration.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "experiments/calibration/report_files.h"
#include "io/scene.h"

namespace spudsim {

SlideCalibrationSpec default_slide_spec(const std::string& scene, const std::string& out_dir) {
  SlideCalibrationSpec s;
  s.sweep.scene = scene;
  s.sweep.parameter = "interactions[0].static_friction";
  s.sweep.values = {"0.3", "0.45", "0.6"};
  s.sweep.replicates = 6;
  s.sweep.out_dir = out_dir;
  return s;
}

SlideSettings slide_settings(const SlideCalibrationSpec& spec) {
  std::vector<std::string> overrides = spec.sweep.extra_overrides;
  if (!spec.sweep.values.empty())
    overrides.insert(overrides.begin(), spec.sweep.parameter + "=" + spec.sweep.values[0]);
  const Scene scene = load_scene(spec.sweep.scene, overrides);
  if (scene.model.loads.empty())
    throw std::runtime_error(spec.sweep.scene +
                             ": no loads: entry; the sliding-friction device pulls the potato "
                             "with one (see scenes/calibration/slide_steel.yaml)");
  SlideSettings s;
  s.load = scene.model.loads.front();
  s.gravity = scene.model.gravity.norm();
  s.displacement_threshold = spec.displacement_threshold;
  s.rolled_share = spec.rolled_share;
  return s;
}

SlideCalibration measure_slide(const SlideCalibrationSpec& spec, const SlideSettings& settings,
                               const std::vector<SweepRecord>& records) {
  SlideCalibration c;
  c.runs = measure_runs<SlideRun>(records, [&](const std::string& results, SlideRun& r) {
    r.onset = slide_onset(results, settings);
    r.measured = r.onset.moved;
    if (!r.measured) r.error = "the potato did not move before the run ended (pull too weak or run too short)";
  });
  std::vector<double> given, measured;  // the line's points: the runs that slid and came to rest
  for (const SlideRun& r : c.runs)
    if (r.measured && !r.onset.rolled && r.onset.at_rest) {
      given.push_back(std::stod(r.value));
      measured.push_back(r.onset.friction);
    }
  for (const std::string& value : spec.sweep.values) {
    SlideLevel level;
    level.value = value;
    std::vector<double> mu;
    for (const SlideRun& r : c.runs) {
      if (r.value != value || !r.measured) continue;
      ++level.runs;
      if (!r.onset.at_rest) {
        ++level.moving;
      } else if (r.onset.rolled) {
        ++level.rolled;
      } else {
        mu.push_back(r.onset.friction);
      }
    }
    level.slid = int(mu.size());
    level.friction = level_stats(mu, spec.level);
    c.levels.push_back(level);
  }
  try {
    c.line = fit_line(given, measured);
    c.inverse = invert_line(c.line, spec.bench_value, spec.bench_count, spec.level);
    c.fitted = true;
  } catch (const std::exception& e) {
    c.fit_error = e.what();
  }
  return c;
}

SlideCalibration calibrate_slide(const SlideCalibrationSpec& spec, const SweepRunOptions& options) {
  const SlideSettings settings = slide_settings(spec);
  return calibrate_by_sweep(spec.sweep, options, [&](const std::vector<SweepRecord>& records) {
    return measure_slide(spec, settings, records);
  });
}

std::vector<std::string> write_slide_report(const SlideCalibrationSpec& spec, const SlideCalibration& c) {
  const ReportFiles files = report_files(spec.sweep.out_dir, "slide");
  std::ostringstream t;
  t << "value,seed,measured,onset_time_s,pull_N,weight_N,friction,rotation_deg,rolled,start_speed_m_s,at_rest,error\n";
  nlohmann::json runs = nlohmann::json::array();
  for (const SlideRun& r : c.runs) {
    t << r.value << "," << r.seed << "," << int(r.measured) << "," << report_number(r.onset.time, 6) << ","
      << report_number(r.onset.force, 6) << "," << report_number(r.onset.weight, 6) << ","
      << report_number(r.onset.friction, 6) << "," << report_number(r.onset.rotation_deg, 4) << ","
      << int(r.onset.rolled) << "," << report_number(r.onset.start_speed, 4) << "," << int(r.onset.at_rest) << ",\""
      << r.error << "\"\n";
    nlohmann::json j = {{"value", r.value}, {"seed", r.seed}, {"measured", r.measured}};
    if (r.measured) {
      j["friction"] = r.onset.friction;
      j["rotation_deg"] = r.onset.rotation_deg;
      j["rolled"] = r.onset.rolled;
      j["at_rest"] = r.onset.at_rest;
    }
    if (!r.error.empty()) j["error"] = r.error;
    runs.push_back(j);
  }
  const int pct = int(std::lround(100 * spec.level));
  std::ostringstream m;
  m << "# Sliding friction: Eq 17 measured against the pair static friction given\n\nScene " << spec.sweep.scene << "; "
    << spec.sweep.parameter << " at each value below, " << spec.sweep.replicates
    << " potatoes per value (one per seed, in a random orientation), pulled by the scene's load; the onset is "
    << spec.displacement_threshold * 1000 << " mm of travel along the pull, SF = F / G there (Eq 17). A run in which "
    << "rotation about the contact explains more than " << spec.rolled_share * 100 << " % of that travel rolled or "
    << "tipped and is left out of the SF, as is one whose potato was still moving (faster than "
    << 1000 * SlideSettings{}.rest_speed << " mm/s) when the pull began.\n\n| " << spec.sweep.parameter
    << " (given) | runs | slid | rolled | moving at the start | measured SF, mean [" << pct
    << " % interval] | SD |\n|---|---|---|---|---|---|---|\n";
  nlohmann::json levels = nlohmann::json::array();
  for (const SlideLevel& l : c.levels) {
    m << "| " << l.value << " | " << l.runs << " | " << l.slid << " | " << l.rolled << " | " << l.moving << " | "
      << report_number(l.friction.mean, 3) << " [" << report_number(l.friction.ci.lower, 3) << ", "
      << report_number(l.friction.ci.upper, 3) << "] | " << report_number(l.friction.sd, 3) << " |\n";
    nlohmann::json j = {
        {"value", l.value}, {"runs", l.runs}, {"slid", l.slid}, {"rolled", l.rolled}, {"moving_at_start", l.moving}};
    if (l.slid > 0) j["mean_friction"] = l.friction.mean;
    if (l.slid > 1) {
      j["mean_friction_interval"] = {l.friction.ci.lower, l.friction.ci.upper};
      j["sd_friction"] = l.friction.sd;
    }
    levels.push_back(j);
  }
  nlohmann::json fit = {{"fitted", c.fitted}};
  if (c.fitted) {
    const Interval b = slope_interval(c.line, spec.level);
    m << "\nMeasured = " << report_number(c.line.intercept, 3) << " + " << report_number(c.line.slope, 3)
      << " x given (slope " << pct << " % interval [" << report_number(b.lower, 3) << ", " << report_number(b.upper, 3)
      << "], residual SD " << report_number(c.line.residual_sd, 3) << ", " << c.line.n << " runs). The bench's "
      << spec.bench_value << " (mean of " << spec.bench_count << ") is reproduced by a given SF of "
      << report_number(c.inverse.x, 3);
    if (c.inverse.bounded)
      m << " [" << report_number(c.inverse.interval.lower, 3) << ", " << report_number(c.inverse.interval.upper, 3)
        << "].\n";
    else
      m << " (unbounded interval: the measured SF does not follow the given one significantly).\n";
    fit["intercept"] = c.line.intercept;
    fit["slope"] = c.line.slope;
    fit["slope_interval"] = {b.lower, b.upper};
    fit["residual_sd"] = c.line.residual_sd;
    fit["bench_value"] = spec.bench_value;
    fit["given_for_bench"] = c.inverse.x;
    fit["bounded"] = c.inverse.bounded;
    if (c.inverse.bounded) fit["given_for_bench_interval"] = {c.inverse.interval.lower, c.inverse.interval.upper};
  } else {
    m << "\nNo line fitted: " << c.fit_error << "\n";
    fit["error"] = c.fit_error;
  }
  if (c.stopped) m << "\nStopped before every run finished.\n";
  const nlohmann::json j = {{"scene", spec.sweep.scene},
                            {"parameter", spec.sweep.parameter},
                            {"levels", levels},
                            {"fit", fit},
                            {"runs", runs},
                            {"stopped", c.stopped}};
  return write_report(files, t.str(), m.str(), j);
}

}  // namespace spudsim
