#include "experiments/calibration/calibration_suite.h"

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "experiments/calibration/drop_calibration.h"
#include "experiments/calibration/incline_calibration.h"
#include "experiments/calibration/report_files.h"
#include "experiments/calibration/repose_calibration.h"
#include "experiments/calibration/slide_calibration.h"

namespace spudsim {
namespace fs = std::filesystem;

const char* to_string(CalibrationDevice d) {
  switch (d) {
    case CalibrationDevice::slide:
      return "slide";
    case CalibrationDevice::drop:
      return "drop";
    case CalibrationDevice::incline:
      return "incline";
    case CalibrationDevice::repose:
      return "repose";
  }
  return "?";
}

std::vector<SuiteEntry> paper_calibration_suite() {
  const double none = std::numeric_limits<double>::quiet_NaN();
  const std::string sf = "interactions[0].static_friction", e = "interactions[0].restitution",
                    rf = "interactions[0].rolling_friction";
  auto entry = [](CalibrationDevice d, std::string plate, std::string quantity, std::string parameter,
                  std::vector<std::string> values, int replicates, double bench, double sd, double other, int count,
                  double table4) {
    SuiteEntry x;
    x.device = d;
    x.plate = plate;
    x.scene = (d == CalibrationDevice::repose ? std::string("repose_drum") : std::string(to_string(d)) + "_" + plate) +
              ".yaml";
    x.quantity = std::move(quantity);
    x.parameter = std::move(parameter);
    x.values = std::move(values);
    x.replicates = replicates;
    x.bench = bench;
    x.bench_sd = sd;
    x.bench_other = other;
    x.bench_count = count;
    x.table4 = table4;
    return x;
  };
  using D = CalibrationDevice;
  // Table 1 (SF; washed, with soil), Table 2 (e; one column), Table 3 (RF as tan of the onset angle;
  // washed, with soil). The paper measured each "thrice" (it says so for the incline; taken for all).
  return {
      entry(D::slide, "steel", "SF (Eq 17)", sf, {"0.3", "0.445", "0.6"}, 6, 0.455, 0.041, 0.420, 3, 0.445),
      entry(D::slide, "plastic", "SF (Eq 17)", sf, {"0.35", "0.517", "0.7"}, 6, 0.526, 0.027, 0.496, 3, 0.517),
      entry(D::slide, "potato", "SF (Eq 17)", sf, {"0.3", "0.483", "0.65"}, 10, 0.483, 0.027, 0.442, 3, none),
      entry(D::drop, "steel", "e (Eq 18)", e, {"0.5", "0.71", "0.9"}, 6, 0.44, 0.07, none, 3, 0.71),
      entry(D::drop, "plastic", "e (Eq 18)", e, {"0.45", "0.66", "0.85"}, 6, 0.49, 0.02, none, 3, 0.66),
      entry(D::drop, "soil", "e (Eq 18)", e, {"0.1", "0.3", "0.5"}, 6, 0.15, 0.04, none, 3, none),
      entry(D::drop, "potato", "e (Eq 18)", e, {"0.55", "0.79", "0.95"}, 6, 0.37, 0.09, none, 3, 0.79),
      entry(D::incline, "steel", "tan(onset angle)", rf, {"0.15", "0.269", "0.4"}, 8, 0.312, 0.04, 0.256, 3, 0.269),
      entry(D::incline, "plastic", "tan(onset angle)", rf, {"0.15", "0.301", "0.45"}, 8, 0.413, 0.06, 0.327, 3, 0.301),
      entry(D::repose, "drum", "repose angle (deg; paper method)", rf, {"0.01", "0.022", "0.07", "0.13"}, 3, 24.72,
            none, none, 4, 0.022),
  };
}

void fit_suite_row(SuiteRow& row, double level) {
  std::vector<double> middle;
  const double x_middle = row.entry.values.size() > 1 ? std::stod(row.entry.values[1]) : std::stod(row.entry.values[0]);
  for (std::size_t i = 0; i < row.given.size(); ++i)
    if (row.given[i] == x_middle) middle.push_back(row.measured[i]);
  row.at_middle = level_stats(middle, level);
  try {
    row.line = fit_line(row.given, row.measured);
    row.inverse = invert_line(row.line, row.entry.bench, row.entry.bench_count, level);
    row.fitted = true;
  } catch (const std::exception& e) {
    row.fitted = false;
    row.error = e.what();
  }
}

namespace {

SweepSpec sweep_of(const SuiteSpec& spec, const SuiteEntry& e, const std::string& out_dir) {
  SweepSpec s;
  s.scene = (fs::path(spec.scene_dir) / e.scene).string();
  s.parameter = e.parameter;
  s.values = e.values;
  s.replicates = std::max(2, int(std::lround(e.replicates * spec.replicate_scale)));
  s.jobs = spec.jobs;
  s.out_dir = out_dir;
  return s;
}

// Runs one device and collects its (coefficient, reading) points and report files; true if stopped.
bool run_entry(const SuiteSpec& spec, SuiteRow& row, const SweepRunOptions& options) {
  const SuiteEntry& e = row.entry;
  const SweepSpec sweep = sweep_of(spec, e, row.out_dir);
  switch (e.device) {
    case CalibrationDevice::slide: {
      SlideCalibrationSpec s = default_slide_spec(sweep.scene, sweep.out_dir);
      s.sweep = sweep;
      s.bench_value = e.bench;
      s.bench_count = e.bench_count;
      const SlideCalibration c = calibrate_slide(s, options);
      for (const SlideRun& r : c.runs)
        if (r.measured && !r.onset.rolled && r.onset.at_rest) {
          row.given.push_back(std::stod(r.value));
          row.measured.push_back(r.onset.friction);
        }
      row.reports = write_slide_report(s, c);
      return c.stopped;
    }
    case CalibrationDevice::drop: {
      DropCalibrationSpec s = default_drop_spec(sweep.scene, sweep.out_dir);
      s.sweep = sweep;
      const DropCalibration c = calibrate_drop(s, options);
      for (const DropRun& r : c.runs)
        if (r.measured) {
          row.given.push_back(std::stod(r.value));
          row.measured.push_back(r.rebound.restitution);
        }
      row.reports = write_drop_report(s, c);
      return c.stopped;
    }
    case CalibrationDevice::incline: {
      InclineCalibrationSpec s = default_incline_spec(sweep.scene, sweep.out_dir);
      s.sweep = sweep;
      const InclineCalibration c = calibrate_incline(s, options);
      for (const InclineRun& r : c.runs)
        if (r.measured && r.onset.moved) {
          row.given.push_back(std::stod(r.value));
          row.measured.push_back(std::tan(r.onset.angle_deg * M_PI / 180.0));
        }
      row.reports = write_incline_report(s, c);
      return c.stopped;
    }
    case CalibrationDevice::repose: {
      ReposeCalibrationSpec s = default_repose_spec(sweep.scene, sweep.out_dir);
      s.sweep = sweep;
      s.measured_angle = e.bench;
      s.measured_count = e.bench_count;
      const ReposeCalibration c = calibrate_repose(s, options);
      for (const ReposeRun& r : c.runs)
        if (r.measured && std::isfinite(r.angles.paper_mean_deg)) {
          row.given.push_back(r.x);
          row.measured.push_back(r.angles.paper_mean_deg);
        }
      row.reports = write_repose_report(s, c);
      return c.stopped;
    }
  }
  return false;
}

std::string cell(double v, int digits = 3) { return report_number(v, digits); }

}  // namespace

void validate_calibration_suite(const SuiteSpec& spec) {
  for (const SuiteEntry& e : spec.entries) {
    const fs::path scene = fs::path(spec.scene_dir) / e.scene;
    std::error_code ec;
    if (!fs::is_regular_file(scene, ec))
      throw std::runtime_error(scene.string() + ": no such scene file (calibrate all expects the " +
                               to_string(e.device) + " device's scene there; see scenes/calibration/)");
    validate_sweep(sweep_of(spec, e, spec.out_dir));
  }
}

SuiteResult run_calibration_suite(const SuiteSpec& spec, const SweepRunOptions& options) {
  validate_calibration_suite(spec);
  SuiteResult result;
  for (const SuiteEntry& e : spec.entries) {
    SuiteRow row;
    row.entry = e;
    row.out_dir = (fs::path(spec.out_dir) / (std::string(to_string(e.device)) + "_" + e.plate)).string();
    result.stopped = run_entry(spec, row, options);
    fit_suite_row(row, spec.level);
    result.rows.push_back(row);
    if (result.stopped) break;
  }
  return result;
}

std::vector<std::string> write_suite_report(const SuiteSpec& spec, const SuiteResult& r) {
  const ReportFiles files = report_files(spec.out_dir, "calibration");
  const int pct = int(std::lround(100 * spec.level));
  std::ostringstream t, m;
  t << "device,plate,quantity,parameter,bench,bench_sd,bench_with_soil,table4,runs,reading_at_middle,"
       "reading_at_middle_lower,reading_at_middle_upper,slope,slope_p,coefficient_for_bench,bounded,"
       "coefficient_lower,coefficient_upper\n";
  m << "# Calibration lab: every device against the paper's bench\n\n"
    << "Each device is a sweep of the pair coefficient it responds to (replicate potatoes or heaps per value); "
       "the reading at the middle value (Table 4's, where it has one) with its "
    << pct
    << " % interval, and the coefficient whose reading is the bench's, from the line reading = a + b "
       "coefficient over all runs, inverted with Fieller's interval (unbounded: the reading does not follow the "
       "coefficient significantly, so the device cannot calibrate it). Bench: Tables 1-3 washed (with soil in "
       "brackets), Table 2, Fig 8.\n\n"
    << "| device | plate | reading | bench | coefficient (middle) | reading there [" << pct
    << " %] | slope (p) | coefficient for the bench [" << pct
    << " %] | Table 4 |\n|---|---|---|---|---|---|---|---|---|\n";
  nlohmann::json rows = nlohmann::json::array();
  for (const SuiteRow& row : r.rows) {
    const SuiteEntry& e = row.entry;
    const std::string middle = e.values.size() > 1 ? e.values[1] : e.values[0];
    t << to_string(e.device) << "," << e.plate << "," << e.quantity << "," << e.parameter << "," << e.bench << ","
      << cell(e.bench_sd, 4) << "," << cell(e.bench_other, 4) << "," << cell(e.table4, 4) << "," << row.given.size()
      << "," << cell(row.at_middle.mean, 5) << "," << cell(row.at_middle.ci.lower, 5) << ","
      << cell(row.at_middle.ci.upper, 5) << "," << (row.fitted ? cell(row.line.slope, 5) : "-") << ","
      << (row.fitted ? cell(row.line.slope_p, 3) : "-") << "," << (row.fitted ? cell(row.inverse.x, 5) : "-") << ","
      << int(row.fitted && row.inverse.bounded) << ","
      << (row.fitted && row.inverse.bounded ? cell(row.inverse.interval.lower, 5) : "-") << ","
      << (row.fitted && row.inverse.bounded ? cell(row.inverse.interval.upper, 5) : "-") << "\n";
    m << "| " << to_string(e.device) << " | " << e.plate << " | " << e.quantity << " | " << e.bench;
    if (std::isfinite(e.bench_other)) m << " (" << e.bench_other << ")";
    m << " | " << middle << " | " << cell(row.at_middle.mean) << " [" << cell(row.at_middle.ci.lower) << ", "
      << cell(row.at_middle.ci.upper) << "] | ";
    if (row.fitted) {
      m << cell(row.line.slope) << " (" << cell(row.line.slope_p, 2) << ") | " << cell(row.inverse.x);
      if (row.inverse.bounded)
        m << " [" << cell(row.inverse.interval.lower) << ", " << cell(row.inverse.interval.upper) << "]";
      else
        m << " (unbounded)";
    } else {
      m << "- | no fit: " << row.error;
    }
    m << " | " << cell(e.table4) << " |\n";
    nlohmann::json j = {{"device", to_string(e.device)}, {"plate", e.plate},       {"quantity", e.quantity},
                        {"parameter", e.parameter},      {"values", e.values},     {"bench", e.bench},
                        {"runs", row.given.size()},      {"out_dir", row.out_dir}, {"fitted", row.fitted}};
    if (std::isfinite(e.bench_sd)) j["bench_sd"] = e.bench_sd;
    if (std::isfinite(e.bench_other)) j["bench_with_soil"] = e.bench_other;
    if (std::isfinite(e.table4)) j["table4"] = e.table4;
    if (row.at_middle.n > 0) j["reading_at_middle"] = row.at_middle.mean;
    if (row.at_middle.n > 1) j["reading_at_middle_interval"] = {row.at_middle.ci.lower, row.at_middle.ci.upper};
    if (row.fitted) {
      j["slope"] = row.line.slope;
      j["slope_p"] = row.line.slope_p;
      j["intercept"] = row.line.intercept;
      j["coefficient_for_bench"] = row.inverse.x;
      j["bounded"] = row.inverse.bounded;
      if (row.inverse.bounded) j["coefficient_interval"] = {row.inverse.interval.lower, row.inverse.interval.upper};
    } else {
      j["error"] = row.error;
    }
    rows.push_back(j);
  }
  if (r.stopped) m << "\nStopped before every device ran.\n";
  write_report_text(files.csv, t.str());
  write_report_text(files.md, m.str());
  write_report_text(files.json, nlohmann::json({{"rows", rows}, {"stopped", r.stopped}}).dump(2) + "\n");
  return {files.csv, files.md, files.json};
}

}  // namespace spudsim
