#include "experiments/calibration/device_calibration.h"

#include <cstdio>
#include <stdexcept>

#include "experiments/calibration/device_calibration_report.h"
#include "experiments/calibration/device_campaign.h"
#include "experiments/calibration/device_fit.h"
#include "io/hash.h"

namespace spudsim {

namespace {

const std::vector<std::string> kStages = {"screen", "explore", "fit", "predict", "all"};

std::vector<std::size_t> fitted_levels(const DeviceCampaign& c) {
  std::vector<std::size_t> l;
  for (std::size_t i = 0; i < c.levels.size(); ++i)
    if (!c.levels[i].held_out) l.push_back(i);
  return l;
}

std::vector<std::size_t> every_level(const DeviceCampaign& c) {
  std::vector<std::size_t> l;
  for (std::size_t i = 0; i < c.levels.size(); ++i) l.push_back(i);
  return l;
}

// One stage's runs: the plan, the runs not yet done, and every run's result (the reused ones' from their
// outcome.json). `execute` false: nothing is run (the fit reads what is there).
struct StageRuns {
  std::vector<CampaignJob> jobs;
  std::vector<JobResult> results;
  std::size_t reused = 0, failed = 0;
  bool stopped = false;
};

StageRuns run_stage(const DeviceCalibrationSpec& spec, const std::vector<CampaignPoint>& points,
                    const std::vector<std::size_t>& levels, bool execute, const SweepRunOptions& options,
                    std::ostream& log, const std::string& what) {
  const DeviceCampaign& c = spec.campaign;
  StageRuns s;
  s.jobs = plan_campaign(c, points, levels, spec.out_dir);
  s.results.resize(s.jobs.size());
  std::vector<SweepJob> to_run;
  std::vector<std::size_t> where;
  for (std::size_t i = 0; i < s.jobs.size(); ++i) {
    if (s.jobs[i].reused) {
      s.results[i] = s.jobs[i].reused_result;
      ++s.reused;
    } else {
      SweepJob j = s.jobs[i].job;
      j.index = to_run.size();
      to_run.push_back(j);
      where.push_back(i);
    }
  }
  log << what << ": " << points.size() << " designs x " << levels.size() << " levels x " << c.replicates
      << " seeds = " << s.jobs.size() << " runs; " << s.reused << " already done";
  if (!execute) {
    log << ", " << to_run.size() << " not run (the fit uses what is there)\n";
    return s;
  }
  log << ", " << to_run.size() << " to run, " << effective_jobs(spec.jobs) << " at a time" << std::endl;
  if (to_run.empty()) return s;
  std::vector<CampaignJob> pending;
  for (std::size_t i : where) pending.push_back(s.jobs[i]);
  write_job_records(pending);
  SweepRunOptions o = options;
  o.on_end = [&](const SweepJob& job, const JobResult& r, std::size_t ended, std::size_t all) {
    write_outcome(job, r);  // at once, so that a campaign killed mid-stage keeps what finished
    if (options.on_end) options.on_end(job, r, ended, all);
  };
  const std::vector<JobResult> results = run_jobs(c.scene, to_run, spec.jobs, o);
  for (std::size_t k = 0; k < results.size(); ++k) {
    const std::size_t i = where[k];
    s.results[i] = results[k];
    if (results[k].status == JobStatus::kOk || results[k].status == JobStatus::kFailed)
      write_outcome(s.jobs[i].job, results[k]);  // again, for runs an MPI rank ran elsewhere
    if (results[k].status == JobStatus::kInterrupted || results[k].status == JobStatus::kNotRun) s.stopped = true;
    if (results[k].status == JobStatus::kFailed && results[k].exit_code != 2 && results[k].exit_code != 3) ++s.failed;
  }
  return s;
}

void add(DeviceCalibrationOutcome& out, const StageRuns& s) {
  out.runs += s.jobs.size();
  out.reused += s.reused;
  out.failed += s.failed;
  out.stopped = out.stopped || s.stopped;
}

// The screening's responses and the parameters it keeps; `execute` runs what is missing.
std::vector<int> screening(const DeviceCalibrationSpec& spec, bool execute, const SweepRunOptions& options,
                           std::ostream& log, DeviceCalibrationOutcome& out, std::vector<PointResponse>& responses) {
  const DeviceCampaign& c = spec.campaign;
  const std::vector<CampaignPoint> points = screening_points(c);
  const StageRuns s = run_stage(spec, points, fitted_levels(c), execute, options, log, "screen");
  add(out, s);
  // The space-filling design is drawn over the parameters the screening keeps: on a partial screening
  // that set could change between calls, and the runs already made would belong to another design.
  const std::size_t missing = s.jobs.size() - s.reused;
  if (!execute && missing > 0)
    throw std::runtime_error("stage " + spec.stage + " needs the whole screening: " + std::to_string(missing) +
                             " of its " + std::to_string(s.jobs.size()) +
                             " runs are not done; run --stage screen first");
  responses = gather_campaign(c, points, s.jobs, s.results);
  const ElementaryEffects e = screening_effects(c, responses);
  const std::vector<int> kept = most_influential(e, c.design.keep);
  for (const std::string& p : write_screening_report(c, e, kept, spec.out_dir)) out.reports.push_back(p);
  return kept;
}

}  // namespace

void check_stage(const std::string& stage) {
  for (const std::string& s : kStages)
    if (s == stage) return;
  throw std::invalid_argument("--stage " + stage + ": expected screen, explore, fit, predict or all");
}

DeviceCalibrationOutcome calibrate_device(const DeviceCalibrationSpec& spec, const SweepRunOptions& options,
                                          std::ostream& log) {
  check_stage(spec.stage);
  const DeviceCampaign& c = spec.campaign;
  DeviceCalibrationOutcome out;
  const bool all = spec.stage == "all";
  std::vector<PointResponse> responses;
  const std::vector<int> kept = screening(spec, all || spec.stage == "screen", options, log, out, responses);
  if (spec.stage == "screen" || out.stopped) return out;

  const std::vector<CampaignPoint> explore = exploration_points(c, kept);
  const StageRuns e =
      run_stage(spec, explore, fitted_levels(c), all || spec.stage == "explore", options, log, "explore");
  add(out, e);
  if (spec.stage == "explore" || out.stopped) return out;
  for (PointResponse& r : gather_campaign(c, explore, e.jobs, e.results)) responses.push_back(std::move(r));

  const DeviceFit fit = fit_device(c, responses);
  for (const std::string& p : write_calibration_report(c, fit, spec.out_dir)) out.reports.push_back(p);
  log << "fit: " << fit.emulators.size() << " emulators over " << fit.feasible_points << " feasible designs ("
      << fit.infeasible.size() << " infeasible); " << fit.not_ruled_out << " of " << fit.samples
      << " draws not ruled out" << (fit.consistent ? "" : ": no design is consistent with the paper") << "\n";
  if (spec.stage == "fit") return out;

  // Named by its values: more runs can move the chosen geometry, and each one keeps a folder of its own.
  Fnv1a hash;
  for (double u : fit.chosen.unit) hash.f64(u);
  char name[32];
  std::snprintf(name, sizeof name, "chosen_%08llx", static_cast<unsigned long long>(hash.value() & 0xffffffffull));
  const std::vector<CampaignPoint> chosen = {make_point(c, "predict", name, fit.chosen.unit)};
  // The chosen geometry's own replicates (design.predict_replicates): the check of the fit and the
  // held-out prediction rest on them alone.
  DeviceCalibrationSpec predict = spec;
  if (c.design.predict_replicates > 0) predict.campaign.replicates = c.design.predict_replicates;
  const StageRuns p = run_stage(predict, chosen, every_level(c), true, options, log, "predict");
  add(out, p);
  if (out.stopped) return out;
  const std::vector<PointResponse> r = gather_campaign(predict.campaign, chosen, p.jobs, p.results);
  for (const std::string& path : write_prediction_report(c, fit, r.front(), spec.out_dir)) out.reports.push_back(path);
  return out;
}

}  // namespace spudsim
