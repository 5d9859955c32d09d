#include "experiments/sweep_anova.h"

#include <nlohmann/json.hpp>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "io/results_reader.h"

namespace spudsim {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double mean_of(const std::vector<double>& x) {
  if (x.empty()) return kNaN;
  double s = 0.0;
  for (double v : x) s += v;
  return s / double(x.size());
}

// Sample standard deviation (n - 1); NaN for fewer than 2 values.
double sd_of(const std::vector<double>& x) {
  if (x.size() < 2) return kNaN;
  const double m = mean_of(x);
  double ss = 0.0;
  for (double v : x) ss += (v - m) * (v - m);
  return std::sqrt(ss / double(x.size() - 1));
}

// r1 = sum_t (x_t - m)(x_(t+1) - m) / sum_t (x_t - m)^2; NaN for fewer than 3 values or no variation.
double lag1_autocorrelation(const std::vector<double>& x) {
  if (x.size() < 3) return kNaN;
  const double m = mean_of(x);
  double num = 0.0, den = 0.0;
  for (std::size_t t = 0; t < x.size(); ++t) {
    den += (x[t] - m) * (x[t] - m);
    if (t + 1 < x.size()) num += (x[t] - m) * (x[t + 1] - m);
  }
  return den > 0.0 ? num / den : kNaN;
}

struct RunData {
  RunSummary summary;
  std::vector<double> speed, angular_speed;
};

struct Level {
  std::string value;
  std::vector<RunData> runs;
  std::size_t failed = 0;  // runs left out (not finished, unreadable, no samples)
};

// Which series of a run a quantity is.
using Series = std::vector<double> RunData::*;

QuantityAnova analyse_quantity(const std::string& name, const std::string& units, const std::vector<Level>& levels,
                               Series series, double alpha) {
  QuantityAnova q;
  q.name = name;
  q.units = units;

  double r_sum = 0.0;
  int r_count = 0;
  std::vector<std::vector<double>> pooled_groups, replicate_groups;
  std::vector<std::string> too_few;
  for (const Level& level : levels) {
    std::vector<double> pooled, means;
    for (const RunData& run : level.runs) {
      const std::vector<double>& x = run.*series;
      pooled.insert(pooled.end(), x.begin(), x.end());
      means.push_back(mean_of(x));
      const double r = lag1_autocorrelation(x);
      if (std::isfinite(r)) {
        r_sum += r;
        ++r_count;
      }
    }
    q.pooled.levels.push_back({level.value, level.runs.size(), pooled.size(), mean_of(pooled), sd_of(pooled)});
    q.replicate.levels.push_back({level.value, level.runs.size(), means.size(), mean_of(means), sd_of(means)});
    if (means.size() < 2) too_few.push_back(level.value + " has " + std::to_string(means.size()));
    pooled_groups.push_back(std::move(pooled));
    replicate_groups.push_back(std::move(means));
  }
  q.lag1_autocorrelation = r_count > 0 ? r_sum / r_count : kNaN;

  const auto run_anova = [&](AnalysisResult& result, const std::vector<std::vector<double>>& groups) {
    if (groups.size() < 2) {
      result.note = "not possible: needs at least 2 levels with samples, got " + std::to_string(groups.size());
      return;
    }
    try {
      result.anova = one_way_anova(groups, alpha);
    } catch (const std::invalid_argument& e) {
      result.note = std::string("not possible: ") + e.what();
    }
  };
  run_anova(q.pooled, pooled_groups);
  if (!too_few.empty() && levels.size() >= 2) {
    std::string list;
    for (std::size_t i = 0; i < too_few.size(); ++i) list += (i ? ", " : "") + too_few[i];
    q.replicate.note =
        "not possible: it takes each run's time-mean as one observation and needs at least 2 runs (seeds) per "
        "level to estimate the run-to-run variation; runs with samples per level: " +
        list + " (run the sweep with --replicates 2 or more)";
  } else {
    run_anova(q.replicate, replicate_groups);
  }
  return q;
}

std::string run_name(const std::string& leaf, const SweepRecord& r) {
  return leaf + "=" + r.value + " seed " + std::to_string(r.seed);
}

// Numbers for people: 6 significant digits; "-" for NaN (not defined), "inf" for infinity.
std::string fmt(double x, const char* format = "%.6g") {
  if (std::isnan(x)) return "-";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, x);
  return buffer;
}

void table6(std::ostream& out, const OneWayAnova& a) {
  out << "| Source of difference | SS | df | MS | F | p-value | F crit |\n"
      << "|---|---|---|---|---|---|---|\n"
      << "| Between groups | " << fmt(a.between.ss) << " | " << a.between.df << " | " << fmt(a.between.ms) << " | "
      << fmt(a.f) << " | " << fmt(a.p_value, "%.3g") << " | " << fmt(a.f_crit) << " |\n"
      << "| In group | " << fmt(a.within.ss) << " | " << a.within.df << " | " << fmt(a.within.ms) << " | | | |\n"
      << "| Total | " << fmt(a.total.ss) << " | " << a.total.df << " | | | | |\n";
}

void markdown_quantity(std::ostream& out, const std::string& leaf, const QuantityAnova& q, double alpha) {
  std::string title = q.name;
  title[0] = char(std::toupper(static_cast<unsigned char>(title[0])));
  const std::string u = " (" + q.units + ")";
  out << "\n## " << title << u << "\n\n"
      << "| " << leaf << " | runs | time samples | mean" << u << " | SD" << u << " | mean of run means" << u
      << " | SD of run means" << u << " |\n|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < q.pooled.levels.size(); ++i) {
    const LevelStats& p = q.pooled.levels[i];
    const LevelStats& r = q.replicate.levels[i];
    out << "| " << p.value << " | " << p.runs << " | " << p.n << " | " << fmt(p.mean) << " | " << fmt(p.sd) << " | "
        << fmt(r.mean) << " | " << fmt(r.sd) << " |\n";
  }

  out << "\n### Time samples pooled by level (as the paper's Table 6)\n\n";
  if (q.pooled.anova) {
    table6(out, *q.pooled.anova);
    out << "\nNot a valid test: the time samples of a run are a time series, autocorrelated rather than "
           "independent observations";
    if (std::isfinite(q.lag1_autocorrelation))
      out << " (mean lag-1 autocorrelation within runs here " << fmt(q.lag1_autocorrelation, "%.3f")
          << "; short series bias it low)";
    out << ", so this F grows with the sampling rate and its p-value is not trustworthy. Shown for comparison "
           "with the paper; the runs-as-units table below is the test.\n";
  } else {
    out << "The pooled ANOVA is " << q.pooled.note << ".\n";
  }

  out << "\n### Runs as units (each run's time-mean is one observation)\n\n";
  if (q.replicate.anova) {
    const OneWayAnova& a = *q.replicate.anova;
    table6(out, a);
    out << "\neta squared = " << fmt(a.eta_squared, "%.4f") << "; "
        << (a.significant ? "significant" : "not significant") << " at alpha = " << fmt(alpha) << ".\n";
  } else {
    out << "The replicate ANOVA is " << q.replicate.note << ".\n";
  }
}

void check_written(std::ofstream& out, const std::string& path) {
  out.close();
  if (!out) throw std::runtime_error(path + ": cannot write");
}

using Json = nlohmann::ordered_json;

Json anova_json(const std::optional<OneWayAnova>& a) {
  if (!a) return Json(nullptr);
  const auto row = [](const AnovaRow& r) { return Json{{"ss", r.ss}, {"df", r.df}, {"ms", r.ms}}; };
  Json j;
  j["between"] = row(a->between);
  j["within"] = row(a->within);
  j["total"] = row(a->total);
  j["f"] = a->f;
  j["p_value"] = a->p_value;
  j["f_crit"] = a->f_crit;
  j["alpha"] = a->alpha;
  j["significant"] = a->significant;
  j["eta_squared"] = a->eta_squared;
  return j;
}

Json analysis_json(const AnalysisResult& r) {
  Json levels = Json::array();
  for (const LevelStats& s : r.levels)
    levels.push_back({{"value", s.value}, {"runs", s.runs}, {"n", s.n}, {"mean", s.mean}, {"sd", s.sd}});
  Json j;
  j["levels"] = std::move(levels);
  j["anova"] = anova_json(r.anova);
  if (!r.note.empty()) j["note"] = r.note;
  return j;
}

Json quantity_json(const QuantityAnova& q) {
  Json j;
  j["name"] = q.name;
  j["units"] = q.units;
  j["lag1_autocorrelation"] = q.lag1_autocorrelation;
  j["pooled"] = analysis_json(q.pooled);
  j["replicate"] = analysis_json(q.replicate);
  return j;
}

}  // namespace

ZoneActivity read_zone_activity(const std::string& results_path, double start_time) {
  const ResultsReader reader(results_path);  // throws Hdf5Error naming the file
  ZoneActivity zone;
  if (!reader.has_device()) return zone;
  zone.has_device = true;
  const ActivitySeries activity = reader.activity();
  if (!activity.present) throw Hdf5Error(results_path + ": no /device/activity group");
  const std::vector<double>& time = activity.time;
  const std::vector<int>& count = activity.count;
  const std::vector<double>& speed = activity.mean_speed;
  const std::vector<double>& angular = activity.mean_angular_speed;
  if (count.size() != time.size() || speed.size() != time.size() || angular.size() != time.size())
    throw Hdf5Error(results_path +
                    ": /device/activity: time, count, mean_speed and mean_angular_speed differ in length");
  zone.samples_in_file = time.size();
  for (std::size_t i = 0; i < time.size(); ++i)
    if (time[i] >= start_time && count[i] > 0) {
      zone.speed.push_back(speed[i]);
      zone.angular_speed.push_back(angular[i]);
    }
  return zone;
}

SweepAnovaReport analyse_sweep_activity(const std::vector<SweepRecord>& records, const SweepAnovaOptions& options) {
  if (!std::isfinite(options.start_time)) throw std::invalid_argument("sweep ANOVA: the start time must be finite");
  if (!(options.alpha > 0.0 && options.alpha < 1.0))
    throw std::invalid_argument("sweep ANOVA: alpha must be in (0, 1)");
  SweepAnovaReport report;
  report.options = options;
  if (!records.empty()) report.parameter = records.front().parameter;
  const std::string leaf = parameter_leaf(report.parameter);

  std::vector<Level> levels;
  std::size_t with_device = 0, without_device = 0;
  std::vector<std::string> no_device_runs;
  for (const SweepRecord& r : records) {
    Level* level = nullptr;
    for (Level& l : levels)
      if (l.value == r.value) level = &l;
    if (level == nullptr) {  // levels in the order the records first name them (the sweep's order)
      levels.push_back({r.value, {}, 0});
      report.values.push_back(r.value);
      level = &levels.back();
    }
    if (r.result.status != JobStatus::kOk) {
      report.notes.push_back(run_name(leaf, r) + ": " + to_string(r.result.status) + ", left out");
      ++level->failed;
      continue;
    }
    const std::string path = (fs::path(r.out_dir) / "results.h5").string();
    ZoneActivity zone;
    try {
      zone = read_zone_activity(path, options.start_time);
    } catch (const std::exception& e) {
      report.notes.push_back(run_name(leaf, r) + ": " + e.what() + "; left out");
      ++level->failed;
      continue;
    }
    if (!zone.has_device) {
      ++without_device;
      no_device_runs.push_back(run_name(leaf, r));
      ++level->failed;
      continue;
    }
    ++with_device;
    if (zone.speed.empty()) {
      std::ostringstream note;
      note << run_name(leaf, r) << ": no activity samples with time >= " << options.start_time
           << " s and a potato in the zone (" << zone.samples_in_file << " samples in " << path << "); left out";
      report.notes.push_back(note.str());
      ++level->failed;
      continue;
    }
    RunData run;
    run.summary = {r.value, r.seed, path, zone.speed.size(), mean_of(zone.speed), mean_of(zone.angular_speed)};
    run.speed = std::move(zone.speed);
    run.angular_speed = std::move(zone.angular_speed);
    level->runs.push_back(std::move(run));
  }

  if (with_device == 0 && without_device > 0) {
    report.nothing_to_analyse = true;
    report.notes.push_back("the results have no /device group (not a metering scene): nothing to analyse");
  } else {
    for (const std::string& name : no_device_runs)
      report.notes.push_back(name + ": its results have no /device group; left out");
  }

  std::vector<Level> analysed;
  for (Level& level : levels) {
    if (level.runs.empty()) {
      report.skipped_values.push_back(level.value);
      if (!report.nothing_to_analyse)
        report.notes.push_back(leaf + "=" + level.value + ": no run gave samples (" + std::to_string(level.failed) +
                               " left out); the level is skipped");
      continue;
    }
    for (const RunData& run : level.runs) report.runs.push_back(run.summary);
    analysed.push_back(std::move(level));
  }
  report.velocity = analyse_quantity("velocity", "m/s", analysed, &RunData::speed, options.alpha);
  report.angular_velocity =
      analyse_quantity("angular velocity", "rad/s", analysed, &RunData::angular_speed, options.alpha);
  return report;
}

void write_anova_markdown(const std::string& path, const SweepAnovaReport& report) {
  const std::string leaf = parameter_leaf(report.parameter);
  std::ostringstream out;
  out << "# ANOVA of the activity zone's velocities across " << report.parameter << "\n\n"
      << "Observations: /device/activity of each finished run (mean resultant velocity and angular velocity of "
         "the potatoes in the activity zone), samples with time >= "
      << fmt(report.options.start_time)
      << " s and at least one potato in the zone; alpha = " << fmt(report.options.alpha) << ". Levels: ";
  for (std::size_t i = 0; i < report.values.size(); ++i) out << (i ? ", " : "") << report.values[i];
  out << "; " << report.runs.size() << " runs analysed.\n";
  if (report.nothing_to_analyse)
    out << "\n**Nothing to analyse**: the runs' results have no /device group (the scene is not a metering "
           "device).\n";
  if (!report.notes.empty()) {
    out << "\n## Notes\n\n";
    for (const std::string& note : report.notes) out << "- " << note << "\n";
  }
  if (!report.nothing_to_analyse) {
    markdown_quantity(out, leaf, report.velocity, report.options.alpha);
    markdown_quantity(out, leaf, report.angular_velocity, report.options.alpha);
    if (!report.runs.empty()) {
      out << "\n## Runs\n\n| " << leaf
          << " | seed | time samples | mean velocity (m/s) | mean angular velocity "
             "(rad/s) |\n|---|---|---|---|---|\n";
      for (const RunSummary& r : report.runs)
        out << "| " << r.value << " | " << r.seed << " | " << r.samples << " | " << fmt(r.mean_speed) << " | "
            << fmt(r.mean_angular_speed) << " |\n";
    }
  }
  std::ofstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error(path + ": cannot create");
  file << out.str();
  check_written(file, path);
}

void write_anova_json(const std::string& path, const SweepAnovaReport& report) {
  Json doc;
  doc["parameter"] = report.parameter;
  doc["start_time_s"] = report.options.start_time;
  doc["alpha"] = report.options.alpha;
  doc["values"] = report.values;
  doc["skipped_values"] = report.skipped_values;
  doc["nothing_to_analyse"] = report.nothing_to_analyse;
  doc["notes"] = report.notes;
  Json runs = Json::array();
  for (const RunSummary& r : report.runs)
    runs.push_back({{"value", r.value},
                    {"seed", r.seed},
                    {"results", r.results_path},
                    {"samples", r.samples},
                    {"mean_speed_m_s", r.mean_speed},
                    {"mean_angular_speed_rad_s", r.mean_angular_speed}});
  doc["runs"] = std::move(runs);
  doc["velocity"] = quantity_json(report.velocity);
  doc["angular_velocity"] = quantity_json(report.angular_velocity);
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error(path + ": cannot create");
  out << doc.dump(2) << "\n";  // NaN and infinity are written as null
  check_written(out, path);
}

AnovaReportPaths anova_report_paths(const std::string& out_dir) {
  return {(fs::path(out_dir) / "anova.md").string(), (fs::path(out_dir) / "anova.json").string()};
}

AnovaReportPaths write_sweep_anova(const SweepSpec& spec, const std::vector<SweepRecord>& records,
                                   const SweepAnovaOptions& options) {
  SweepAnovaReport report = analyse_sweep_activity(records, options);
  if (report.parameter.empty()) report.parameter = spec.parameter;
  const AnovaReportPaths paths = anova_report_paths(spec.out_dir);
  write_anova_markdown(paths.markdown, report);
  write_anova_json(paths.json, report);
  return paths;
}

}  // namespace spudsim
