#include "experiments/calibration/device_campaign.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "experiments/calibration/device_targets.h"
#include "io/bounded_read.h"
#include "io/hash.h"
#include "io/results_reader.h"
#include "io/scene.h"

namespace spudsim {

namespace {

namespace fs = std::filesystem;

// Six significant digits: what an override carries, and finer than any dimension of the device is known.
std::string override_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

std::vector<std::string> run_overrides(const DeviceCampaign& c, const CampaignPoint& p, const CampaignLevel& level,
                                       std::uint64_t seed) {
  std::vector<std::string> o = c.overrides;
  for (std::size_t i = 0; i < c.parameters.size(); ++i)
    o.push_back(c.parameters[i].key + "=" + override_number(p.values[i]));
  o.insert(o.end(), level.overrides.begin(), level.overrides.end());
  o.push_back("simulation.seed=" + std::to_string(seed));
  return o;
}

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path.string() + ": not valid JSON: " + e.what());
  }
}

void write_json(const fs::path& path, const nlohmann::json& j) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path);
  out << j.dump(2) << "\n";
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
}

// `spudsim run`'s exit statuses that belong to the design, not to the machine: kept on resumption, and the
// design ruled out.
constexpr int kRefusedExit = 2;  // the scene refused the design (a geometry that cannot be built)
constexpr int kGuardExit = 3;    // the blow-up guard stopped the run (a pinch)

// FNV-1a of the scene file's bytes, in hex ("" when it cannot be read: the runs then fail, naming it).
std::string scene_file_hash(const std::string& scene) {
  std::string why;
  const std::optional<std::string> text = read_file_bounded(scene, std::uintmax_t(16) << 20, why);
  if (!text) return "";
  Fnv1a hash;
  hash.text(*text);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash.value()));
  return hex;
}

// The last line the run wrote, which says why it ended.
std::string last_log_line(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

// The per-spoon sd of the picks over a run's passages (sum of squares and count, to pool over runs).
void add_picks_spread(const std::string& results, double& sum, double& sum_sq, int& n) {
  const ResultsReader reader(results);
  const PassageSeries passages = reader.passages();
  for (const auto& held : passages.held)
    if (held[0] >= 0) {
      sum += held[0];
      sum_sq += double(held[0]) * held[0];
      ++n;
    }
}

}  // namespace

CampaignPoint make_point(const DeviceCampaign& c, const std::string& stage, const std::string& name,
                         const DesignPoint& unit) {
  if (unit.size() != c.parameters.size())
    throw std::invalid_argument("design point " + name + " has " + std::to_string(unit.size()) + " coordinates for " +
                                std::to_string(c.parameters.size()) + " parameters");
  CampaignPoint p{name, stage, {}, {}};
  for (std::size_t i = 0; i < unit.size(); ++i) {
    if (!(unit[i] >= 0.0 && unit[i] <= 1.0))
      throw std::invalid_argument("design point " + name + ": coordinate " + std::to_string(i) + " outside [0, 1]");
    const CampaignParameter& q = c.parameters[i];
    const double raw = q.low + unit[i] * (q.high - q.low);
    const double value = q.integer ? std::round(raw) : std::stod(override_number(raw));
    p.values.push_back(value);
    p.unit.push_back(std::clamp((value - q.low) / (q.high - q.low), 0.0, 1.0));
  }
  return p;
}

DesignPoint base_point(const DeviceCampaign& c) {
  DesignPoint u;
  for (const CampaignParameter& q : c.parameters) u.push_back((q.base - q.low) / (q.high - q.low));
  return u;
}

void validate_campaign(const DeviceCampaign& c) {
  const CampaignPoint base = make_point(c, "base", "base", base_point(c));
  for (const CampaignLevel& level : c.levels) (void)load_scene(c.scene, run_overrides(c, base, level, c.first_seed));
}

std::vector<CampaignPoint> screening_points(const DeviceCampaign& c) {
  std::vector<CampaignPoint> points;
  const auto trajectories = morris_trajectories(c.design.screening_trajectories, int(c.parameters.size()),
                                                c.design.screening_grid, c.design.seed);
  for (std::size_t t = 0; t < trajectories.size(); ++t)
    for (std::size_t k = 0; k < trajectories[t].points.size(); ++k)
      points.push_back(make_point(c, "screen", "screen_t" + std::to_string(t) + "_p" + std::to_string(k),
                                  trajectories[t].points[k]));
  return points;
}

std::vector<CampaignPoint> exploration_points(const DeviceCampaign& c, const std::vector<int>& varied) {
  if (varied.empty()) throw std::invalid_argument("the space-filling design needs at least one parameter to vary");
  const DesignPoint base = base_point(c);
  // A sequence, so that raising design.points adds designs and keeps the ones run; a seed of its own, so
  // that changing the screening's trajectories leaves this design as it was.
  const auto design = halton_sequence(0, c.design.points, int(varied.size()), c.design.seed + 1000003);
  // The scene as it stands first: the design the campaign sets out from, often the one known to work,
  // and the emulators should know it.
  std::vector<CampaignPoint> points = {make_point(c, "explore", "explore_base", base)};
  for (std::size_t k = 0; k < design.size(); ++k) {
    DesignPoint u = base;
    for (std::size_t j = 0; j < varied.size(); ++j) {
      const int i = varied[j];
      if (i < 0 || std::size_t(i) >= u.size()) throw std::invalid_argument("no parameter " + std::to_string(i));
      u[std::size_t(i)] = design[k][j];
    }
    points.push_back(make_point(c, "explore", "explore_p" + std::to_string(k), u));
  }
  return points;
}

std::vector<CampaignJob> plan_campaign(const DeviceCampaign& c, const std::vector<CampaignPoint>& points,
                                       const std::vector<std::size_t>& levels, const std::string& out_dir) {
  const std::string scene_hash = scene_file_hash(c.scene);
  std::vector<CampaignJob> jobs;
  for (std::size_t p = 0; p < points.size(); ++p)
    for (std::size_t l : levels)
      for (int r = 0; r < c.replicates; ++r) {
        CampaignJob cj;
        cj.point = p;
        cj.level = l;
        cj.scene_hash = scene_hash;
        SweepJob& j = cj.job;
        j.index = jobs.size();
        j.value = points[p].name + "/" + c.levels[l].name;
        j.replicate = r;
        j.seed = c.first_seed + std::uint64_t(r);
        j.overrides = run_overrides(c, points[p], c.levels[l], j.seed);
        const fs::path folder =
            fs::path(out_dir) / points[p].stage / points[p].name / c.levels[l].name / ("seed" + std::to_string(j.seed));
        j.out_dir = folder.string();
        j.log_path = (folder / "log.txt").string();
        if (fs::exists(folder / "job.json")) {
          const nlohmann::json known = read_json(folder / "job.json");
          if (known.value("overrides", std::vector<std::string>{}) != j.overrides)
            throw std::runtime_error(folder.string() +
                                     "/job.json: this folder holds a run with other overrides; the campaign "
                                     "file changed since the campaign began. Use a new --out folder, or restore "
                                     "the campaign file");
          // Runs recorded before job.json carried the hash have none: they are taken as they are.
          const std::string known_hash = known.value("scene_hash", std::string());
          if (!known_hash.empty() && known_hash != scene_hash)
            throw std::runtime_error(folder.string() + "/job.json: this run was made from another version of " +
                                     c.scene + " (scene_hash " + known_hash + ", now " + scene_hash +
                                     "); the scene changed since the campaign began. Use a new --out folder, or "
                                     "restore the scene");
          if (fs::exists(folder / "outcome.json")) {
            const nlohmann::json outcome = read_json(folder / "outcome.json");
            const int exit_code = outcome.value("exit_status", -1);
            if ((exit_code == 0 && fs::exists(folder / "summary.json")) || exit_code == kGuardExit ||
                exit_code == kRefusedExit) {
              cj.reused = true;
              cj.reused_result.status = exit_code == 0 ? JobStatus::kOk : JobStatus::kFailed;
              cj.reused_result.exit_code = exit_code;
              cj.reused_result.wall_seconds = outcome.value("wall_seconds", 0.0);
            }
          }
        }
        jobs.push_back(std::move(cj));
      }
  return jobs;
}

void write_job_records(const std::vector<CampaignJob>& jobs) {
  for (const CampaignJob& j : jobs) {
    if (j.reused) continue;
    const fs::path folder(j.job.out_dir);
    fs::remove(folder / "outcome.json");  // an interrupted run's leftovers are run again
    write_json(folder / "job.json",
               {{"overrides", j.job.overrides}, {"seed", j.job.seed}, {"scene_hash", j.scene_hash}});
  }
}

void write_outcome(const SweepJob& job, const JobResult& result) {
  write_json(
      fs::path(job.out_dir) / "outcome.json",
      {{"status", to_string(result.status)}, {"exit_status", result.exit_code}, {"wall_seconds", result.wall_seconds}});
}

std::vector<PointResponse> gather_campaign(const DeviceCampaign& c, const std::vector<CampaignPoint>& points,
                                           const std::vector<CampaignJob>& jobs,
                                           const std::vector<JobResult>& results) {
  if (jobs.size() != results.size())
    throw std::invalid_argument("gather_campaign: " + std::to_string(jobs.size()) + " jobs but " +
                                std::to_string(results.size()) + " results");
  std::vector<PointResponse> out;
  for (const CampaignPoint& p : points) out.push_back({p, std::vector<LevelResponse>(c.levels.size()), true, ""});
  // Per point and level: each target's values over the runs, and the picks' pooled spread.
  struct Accumulator {
    std::map<std::string, std::vector<double>> values;
    double sum = 0.0, sum_sq = 0.0;
    int n = 0;
  };
  std::vector<std::vector<Accumulator>> acc(points.size(), std::vector<Accumulator>(c.levels.size()));
  auto rule_out = [&](PointResponse& pr, const std::string& why) {
    if (pr.feasible) pr.infeasible = why;
    pr.feasible = false;
  };
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const CampaignJob& j = jobs[i];
    PointResponse& pr = out[j.point];
    LevelResponse& lr = pr.levels[j.level];
    const CampaignLevel& level = c.levels[j.level];
    const fs::path folder(j.job.out_dir);
    if (results[i].exit_code == kGuardExit) {
      ++lr.stopped;
      rule_out(pr, level.name + " seed " + std::to_string(j.job.seed) + ": stopped by the blow-up guard");
      continue;
    }
    if (results[i].exit_code == kRefusedExit) {
      ++lr.stopped;
      rule_out(pr, level.name + " seed " + std::to_string(j.job.seed) +
                       ": the scene refused the design: " + last_log_line(folder / "log.txt"));
      continue;
    }
    if (results[i].status != JobStatus::kOk || !fs::exists(folder / "summary.json")) {
      ++lr.failed;
      continue;
    }
    const nlohmann::json s = read_json(folder / "summary.json");
    const int strays = s.value("strays", 0);
    const double impact = s.contains("impacts") ? s["impacts"].value("max_energy_J", 0.0) : 0.0;
    lr.strays += strays;
    lr.max_impact = std::max(lr.max_impact, impact);
    if (strays > c.max_strays)
      rule_out(pr, level.name + " seed " + std::to_string(j.job.seed) + ": " + std::to_string(strays) + " strays");
    if (impact > c.max_impact_j)
      rule_out(pr, level.name + " seed " + std::to_string(j.job.seed) + ": an impact of " + override_number(impact) +
                       " J (limit " + override_number(c.max_impact_j) + " J)");
    Accumulator& a = acc[j.point][j.level];
    for (const auto& [name, paper] : level.targets) {
      (void)paper;
      const TargetDefinition& t = *find_target(name);
      const std::string& key = t.summary_key;
      if (!s.contains("passages"))
        throw std::runtime_error((folder / "summary.json").string() +
                                 ": no 'passages': not the summary of a metering run (a scene with device:)");
      // Absent or null: nothing to count (D and M1 before a whole chain lap has passed, in a short run):
      // this run says nothing of that target.
      if (s.contains(key) && s[key].is_number())
        a.values[name].push_back(target_from_summary(t, s[key].get<double>(), level.spoons));
    }
    if (fs::exists(folder / "results.h5")) add_picks_spread((folder / "results.h5").string(), a.sum, a.sum_sq, a.n);
    ++lr.runs;
  }
  for (std::size_t p = 0; p < points.size(); ++p)
    for (std::size_t l = 0; l < c.levels.size(); ++l) {
      const Accumulator& a = acc[p][l];
      LevelResponse& lr = out[p].levels[l];
      for (const auto& [name, v] : a.values) {
        double m = 0.0, ss = 0.0;
        for (double x : v) m += x;
        m /= double(v.size());
        for (double x : v) ss += (x - m) * (x - m);
        lr.mean[name] = m;
        lr.mean_var[name] = v.size() > 1 ? ss / double(v.size() - 1) / double(v.size()) : 0.0;
      }
      if (a.n > 1) {
        const double m = a.sum / a.n;
        lr.spoon_sd = std::sqrt(std::max(0.0, (a.sum_sq - a.n * m * m) / (a.n - 1)));
      }
    }
  return out;
}

}  // namespace spudsim
