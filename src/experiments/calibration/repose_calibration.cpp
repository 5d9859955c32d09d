#include "experiments/calibration/repose_calibration.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "experiments/calibration/report_files.h"
#include "io/frame_spheres.h"

namespace spudsim {
namespace fs = std::filesystem;

namespace {

ReposeFit fit(const std::vector<ReposeRun>& runs, double ReposeMeasurement::*mean, const ReposeCalibrationSpec& spec) {
  ReposeFit f;
  std::vector<double> x, y;
  for (const ReposeRun& r : runs)
    if (r.measured && std::isfinite(r.angles.*mean)) {
      x.push_back(r.x);
      y.push_back(r.angles.*mean);
    }
  if (x.size() < 3 || std::set<double>(x.begin(), x.end()).size() < 2) {
    f.error = std::to_string(x.size()) + " measured runs over " +
              std::to_string(std::set<double>(x.begin(), x.end()).size()) +
              " values: a line with an interval needs at least 3 runs at 2 or more values";
    return f;
  }
  f.line = fit_line(x, y);
  f.slope_ci = slope_interval(f.line, spec.level);
  f.inverse = invert_line(f.line, spec.measured_angle, spec.measured_count, spec.level);
  f.fitted = true;
  return f;
}

std::string number(double v, int digits = 4) { return report_number(v, digits); }

std::string describe(const ReposeFit& f, const ReposeCalibrationSpec& spec, const std::string& method) {
  std::ostringstream m;
  m << "### " << method << "\n\n";
  if (!f.fitted) {
    m << "No fit: " << f.error << ".\n\n";
    return m.str();
  }
  const int pct = int(std::lround(100 * spec.level));
  m << "angle = " << number(f.line.slope, 5) << " RF + " << number(f.line.intercept, 5) << " degrees (paper Eq 19: "
    << "253.43 RF + 19.01); slope " << pct << " % interval [" << number(f.slope_ci.lower) << ", "
    << number(f.slope_ci.upper) << "], t = " << number(f.line.slope_t) << ", p = " << number(f.line.slope_p, 3)
    << ", R^2 = " << number(f.line.r_squared, 3) << ", residual sd " << number(f.line.residual_sd, 3) << " degrees, "
    << f.line.n << " runs.\n\n";
  if (f.inverse.bounded)
    m << "Measured " << number(spec.measured_angle) << " degrees (mean of " << spec.measured_count
      << ") -> RF = " << number(f.inverse.x, 3) << ", " << pct << " % calibration interval ["
      << number(f.inverse.interval.lower, 3) << ", " << number(f.inverse.interval.upper, 3)
      << "] (Fieller; the paper: RF 0.022 from 24.72 degrees).\n\n";
  else
    m << "The slope is not significantly different from zero at this level (g = " << number(f.inverse.g, 3)
      << " >= 1): the RF consistent with " << number(spec.measured_angle)
      << " degrees is unbounded, so on these runs the repose angle cannot calibrate RF (point estimate "
      << number(f.inverse.x, 3) << ").\n\n";
  return m.str();
}

nlohmann::json fit_json(const ReposeFit& f) {
  nlohmann::json j = {{"fitted", f.fitted}};
  if (!f.fitted) {
    j["error"] = f.error;
    return j;
  }
  j["slope"] = f.line.slope;
  j["intercept"] = f.line.intercept;
  j["slope_interval"] = {f.slope_ci.lower, f.slope_ci.upper};
  j["slope_p"] = f.line.slope_p;
  j["r_squared"] = f.line.r_squared;
  j["residual_sd_deg"] = f.line.residual_sd;
  j["runs"] = f.line.n;
  j["inverse_rf"] = std::isfinite(f.inverse.x) ? nlohmann::json(f.inverse.x) : nlohmann::json(nullptr);
  j["inverse_bounded"] = f.inverse.bounded;
  if (f.inverse.bounded) j["inverse_interval"] = {f.inverse.interval.lower, f.inverse.interval.upper};
  j["g"] = f.inverse.g;
  return j;
}

}  // namespace

ReposeCalibrationSpec default_repose_spec(const std::string& scene, const std::string& out_dir) {
  ReposeCalibrationSpec s;
  s.sweep.scene = scene;
  s.sweep.parameter = "interactions[0].rolling_friction";
  s.sweep.values = {"0.01", "0.04", "0.07", "0.10", "0.13"};
  s.sweep.replicates = 2;
  s.sweep.out_dir = out_dir;
  return s;
}

ReposeCalibration measure_and_fit(const ReposeCalibrationSpec& spec, const std::vector<SweepRecord>& records) {
  ReposeCalibration c;
  for (const SweepRecord& rec : records) {
    ReposeRun r;
    r.value = rec.value;
    r.seed = rec.seed;
    try {
      r.x = std::stod(rec.value);
    } catch (const std::exception&) {
      r.error = "value '" + rec.value + "' is not a number";
      c.runs.push_back(r);
      continue;
    }
    const std::string results = finished_results(rec, r.error);
    if (results.empty()) {
      c.runs.push_back(r);
      continue;
    }
    try {
      const FrameSpheres frame = read_frame_spheres(results);
      std::vector<HeapSphere> heap;
      for (const WorldSphere& s : frame.spheres) heap.push_back({s.centre, s.radius});
      r.time = frame.time;
      r.angles = measure_repose(heap, spec.settings);
      r.measured = true;
    } catch (const std::exception& e) {
      r.error = e.what();
    }
    c.runs.push_back(r);
  }
  c.paper = fit(c.runs, &ReposeMeasurement::paper_mean_deg, spec);
  c.envelope = fit(c.runs, &ReposeMeasurement::envelope_all_deg, spec);
  return c;
}

ReposeCalibration calibrate_repose(const ReposeCalibrationSpec& spec, const SweepRunOptions& options) {
  return calibrate_by_sweep(spec.sweep, options,
                            [&](const std::vector<SweepRecord>& records) { return measure_and_fit(spec, records); });
}

std::vector<std::string> write_repose_report(const ReposeCalibrationSpec& spec, const ReposeCalibration& c) {
  const ReportFiles files = report_files(spec.sweep.out_dir, "repose");

  std::ostringstream t;
  t << "value,seed,measured,time_s,height_m";
  for (const char* method : {"paper", "envelope"})
    for (const char* d : {"px", "mx", "py", "my"}) t << "," << method << "_" << d << "_deg";
  t << ",paper_mean_deg,envelope_mean_deg,envelope_all_deg,excluded,error\n";
  std::ostringstream table;
  table << "| " << spec.sweep.parameter
        << " | seed | height (mm) | paper method (+x, -x, +y, -y) | mean | envelope (+x, -x, +y, -y) | envelope, all "
           "azimuths |\n"
        << "|---|---|---|---|---|---|---|\n";
  nlohmann::json runs = nlohmann::json::array();
  for (const ReposeRun& r : c.runs) {
    t << r.value << "," << r.seed << "," << (r.measured ? 1 : 0) << "," << number(r.time, 6) << ","
      << number(r.angles.height, 6);
    for (const ProfileAngle& p : r.angles.profiles) t << "," << number(r.measured ? p.paper_deg : NAN, 6);
    for (const ProfileAngle& p : r.angles.profiles) t << "," << number(r.measured ? p.envelope_deg : NAN, 6);
    t << "," << number(r.measured ? r.angles.paper_mean_deg : NAN, 6) << ","
      << number(r.measured ? r.angles.envelope_mean_deg : NAN, 6) << ","
      << number(r.measured ? r.angles.envelope_all_deg : NAN, 6) << "," << r.angles.excluded << ",\"" << r.error
      << "\"\n";
    nlohmann::json j = {{"value", r.value}, {"seed", r.seed}, {"measured", r.measured}};
    if (!r.measured) {
      j["error"] = r.error;
      table << "| " << r.value << " | " << r.seed << " | not measured: " << r.error << " | | | | |\n";
    } else {
      std::ostringstream paper, envelope;
      for (const ProfileAngle& p : r.angles.profiles) {
        paper << (paper.tellp() > 0 ? ", " : "") << number(p.paper_deg, 3);
        envelope << (envelope.tellp() > 0 ? ", " : "") << number(p.envelope_deg, 3);
      }
      table << "| " << r.value << " | " << r.seed << " | " << number(1000 * r.angles.height, 3) << " | " << paper.str()
            << " | " << number(r.angles.paper_mean_deg, 3) << " | " << envelope.str() << " | "
            << number(r.angles.envelope_all_deg, 3) << " |\n";
      j["time_s"] = r.time;
      j["height_m"] = r.angles.height;
      j["paper_mean_deg"] = r.angles.paper_mean_deg;
      j["envelope_mean_deg"] = r.angles.envelope_mean_deg;
      j["envelope_all_deg"] = r.angles.envelope_all_deg;
      j["excluded_spheres"] = r.angles.excluded;
    }
    runs.push_back(j);
  }

  std::ostringstream m;
  m << "# Repose-angle calibration of " << spec.sweep.parameter << "\n\n"
    << "Scene " << spec.sweep.scene << "; " << spec.sweep.values.size() << " values x " << spec.sweep.replicates
    << " replicates; each heap measured on its last frame, four half profiles (+x, -x, +y, -y) about the axis ("
    << spec.settings.axis_x << ", " << spec.settings.axis_y << ") m. Paper method: atan(height / half base); "
    << "envelope: the slope of the highest sphere tops between " << spec.settings.fit_from << " and "
    << spec.settings.fit_to << " of the half base, per half profile and over all azimuths at once (the fit uses the "
    << "latter; src/experiments/calibration/repose_angle.h). The paper: "
    << "24.72 degrees on the bench, 24.39 simulated (436 mm base, 99 mm high) at RF 0.022.\n\n"
    << table.str() << "\n## Fits (runs as units)\n\n"
    << describe(c.paper, spec, "Paper method") << describe(c.envelope, spec, "Surface envelope (all azimuths)");
  if (c.stopped) m << "Stopped before every run finished: the fits use the runs that did.\n";

  const nlohmann::json j = {{"scene", spec.sweep.scene},
                            {"parameter", spec.sweep.parameter},
                            {"measured_angle_deg", spec.measured_angle},
                            {"measured_count", spec.measured_count},
                            {"level", spec.level},
                            {"runs", runs},
                            {"paper_method", fit_json(c.paper)},
                            {"envelope_method", fit_json(c.envelope)},
                            {"stopped", c.stopped}};
  return write_report(files, t.str(), m.str(), j);
}

}  // namespace spudsim
