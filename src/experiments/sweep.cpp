#include "experiments/sweep.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <thread>

#include "experiments/sweep_anova.h"
#include "io/checkpoint.h"
#include "io/child_process.h"
#include "io/scene.h"

namespace spudsim {

namespace fs = std::filesystem;

namespace {

// "a.b=c" -> "a.b"
std::string override_key(const std::string& override_text) { return override_text.substr(0, override_text.find('=')); }

[[noreturn]] void bad_spec(const std::string& what) { throw std::invalid_argument("sweep: " + what); }

}  // namespace

std::vector<SweepJob> plan_sweep(const SweepSpec& spec) {
  if (spec.scene.empty()) bad_spec("no scene file");
  if (spec.parameter.empty()) bad_spec("no parameter (--param KEY)");
  if (spec.parameter.find('=') != std::string::npos)
    bad_spec("the parameter '" + spec.parameter + "' is a key path; its values go in --values");
  if (spec.out_dir.empty()) bad_spec("no output folder");
  if (spec.values.empty()) bad_spec("no values for " + spec.parameter + " (--values v1,v2,...)");
  if (spec.replicates < 1) bad_spec("replicates must be >= 1, got " + std::to_string(spec.replicates));
  if (spec.jobs < 0) bad_spec("jobs must be >= 0 (0: all cores), got " + std::to_string(spec.jobs));
  if (std::uint64_t(spec.replicates - 1) > std::numeric_limits<std::uint64_t>::max() - spec.first_seed)
    bad_spec("seeds from " + std::to_string(spec.first_seed) + " for " + std::to_string(spec.replicates) +
             " replicates pass 2^64 - 1");
  const std::string seed_key = "simulation.seed";
  if (spec.parameter == seed_key) bad_spec("the replicates set simulation.seed; it cannot be the swept parameter");
  for (const std::string& extra : spec.extra_overrides) {
    const std::string key = override_key(extra);
    if (key == seed_key) bad_spec("--set " + extra + ": the replicates set simulation.seed (use --first-seed)");
    if (key == spec.parameter) bad_spec("--set " + extra + " would overwrite the swept parameter " + spec.parameter);
  }
  std::set<std::string> seen;
  for (const std::string& value : spec.values) {
    if (value.empty()) bad_spec("an empty value in the values of " + spec.parameter);
    if (value.find('/') != std::string::npos)
      bad_spec("value '" + value + "' contains '/', which cannot be part of a folder name");
    if (!seen.insert(value).second) bad_spec("value '" + value + "' is given twice");
  }

  std::vector<SweepJob> plan;
  plan.reserve(spec.values.size() * std::size_t(spec.replicates));
  for (const std::string& value : spec.values) {
    for (int r = 0; r < spec.replicates; ++r) {
      SweepJob job;
      job.index = plan.size();
      job.value = value;
      job.replicate = r;
      job.seed = spec.first_seed + std::uint64_t(r);
      job.overrides = {spec.parameter + "=" + value, seed_key + "=" + std::to_string(job.seed)};
      job.overrides.insert(job.overrides.end(), spec.extra_overrides.begin(), spec.extra_overrides.end());
      const fs::path dir = sweep_run_folder(spec.out_dir, spec.parameter, value, job.seed);
      job.out_dir = dir.string();
      job.restart = spec.restart;
      job.log_path = (dir / "log.txt").string();
      plan.push_back(std::move(job));
    }
  }
  return plan;
}

void validate_sweep(const SweepSpec& spec) {
  const std::vector<SweepJob> plan = plan_sweep(spec);
  std::error_code ec;
  if (fs::exists(spec.out_dir, ec) && !fs::is_directory(spec.out_dir, ec))
    bad_spec("the output folder " + spec.out_dir + " exists and is not a folder");
  // The seed cannot make a scene invalid, so one load per value (its first replicate) checks every job.
  for (const SweepJob& job : plan)
    if (job.replicate == 0) {
      const Scene scene = load_scene(spec.scene, job.overrides);
      if (!spec.restart.empty()) check_restart(spec.restart, scene, job.value, spec.replicates);
    }
}

void check_restart(const std::string& checkpoint, const Scene& scene, const std::string& job, int replicates) {
  const Checkpoint c = read_checkpoint(checkpoint);  // CheckpointError names the file
  const std::string head = "--restart " + checkpoint + ": run " + job + ": ";
  if (c.scene_hash != scene.state_hash)
    throw std::invalid_argument(head +
                                "the checkpoint is of another state (its clumps, parts, their motion, fill or dt "
                                "differ from the scene's with this run's overrides); a restart can change only "
                                "materials, interactions, the contact settings, the seed and friction variability");
  if (!(scene.run.duration > c.time))
    throw std::invalid_argument(head + "simulation.duration " + std::to_string(scene.run.duration) +
                                " s does not go past the checkpoint's time " + std::to_string(c.time) + " s");
  if (replicates > 1 && !(scene.run.restart_jitter > 0.0))
    throw std::invalid_argument(head +
                                "replicates from one checkpoint differ only through simulation.restart_jitter, "
                                "which is 0: add --set simulation.restart_jitter=0.01");
}

const char* to_string(JobStatus status) {
  switch (status) {
    case JobStatus::kNotRun:
      return "not_run";
    case JobStatus::kOk:
      return "ok";
    case JobStatus::kFailed:
      return "failed";
    case JobStatus::kInterrupted:
      return "interrupted";
  }
  return "?";
}

int threads_per_run(int threads, int jobs, int cores) {
  if (threads > 0) return threads;
  cores = std::max(cores, 1);
  const int at_a_time = jobs > 0 ? std::min(jobs, cores) : cores;
  return std::max(1, cores / at_a_time);
}

std::vector<std::string> job_command(const std::string& executable, const std::string& scene, const SweepJob& job,
                                     int threads) {
  std::vector<std::string> argv = {executable, "run",       scene,       "--quiet",
                                   "--out",    job.out_dir, "--threads", std::to_string(threads)};
  if (!job.restart.empty()) {
    argv.push_back("--restart");
    argv.push_back(job.restart);
  }
  for (const std::string& o : job.overrides) {
    argv.push_back("--set");
    argv.push_back(o);
  }
  return argv;
}

int effective_jobs(int jobs) {
  if (jobs > 0) return jobs;
  return std::max(1, int(std::thread::hardware_concurrency()));
}

namespace {

using Clock = std::chrono::steady_clock;

struct Child {
  std::unique_ptr<ChildProcess> process;
  std::size_t job;  // index into the plan
  Clock::time_point start;
};

// Starts one job: stdin /dev/null, stdout and stderr its log, its own process group (a terminal's
// Ctrl-C reaches only the sweep, which forwards it exactly once), an empty signal mask and default
// dispositions. Returns nothing with `error` set when it cannot start.
std::unique_ptr<ChildProcess> spawn_job(const std::string& executable, const std::string& scene, const SweepJob& job,
                                        int threads, std::string& error) {
  std::error_code ec;
  fs::create_directories(job.out_dir, ec);
  if (ec) {
    error = "cannot create " + job.out_dir + ": " + ec.message();
    return nullptr;
  }
  // A summary.json left by an earlier sweep into the same folder must not pass for this run's.
  fs::remove(fs::path(job.out_dir) / "summary.json", ec);

  ChildOptions options;
  options.search_path = false;
  options.stdout_path = job.log_path;
  options.stderr_to_stdout = true;
  options.own_process_group = true;
  options.default_signals = true;
  try {
    return std::make_unique<ChildProcess>(job_command(executable, scene, job, threads), options);
  } catch (const ChildProcessError& e) {
    error = "cannot start " + executable + " (log " + job.log_path + "): " + std::strerror(e.error_number());
    return nullptr;
  }
}

}  // namespace

std::vector<JobResult> execute_jobs(const std::string& scene, const std::vector<SweepJob>& plan, int jobs,
                                    const SweepRunOptions& options) {
  std::string executable = options.executable;
  if (executable.empty()) {
    std::error_code ec;
    executable = fs::read_symlink("/proc/self/exe", ec).string();
    if (ec) throw std::runtime_error("sweep: cannot find this executable through /proc/self/exe: " + ec.message());
  }
  const std::size_t limit = std::size_t(effective_jobs(jobs));
  const int threads = threads_per_run(options.threads_per_run, jobs, int(std::thread::hardware_concurrency()));
  std::vector<JobResult> results(plan.size());
  std::vector<Child> running;
  std::size_t next = 0, ended = 0;
  bool stopping = false, exhausted = plan.empty();
  const auto take = [&](std::size_t& job) {
    if (options.next_job) {
      if (!options.next_job(job)) return false;
      if (job >= plan.size())
        throw std::logic_error("sweep: next_job gave job " + std::to_string(job) + " of a plan of " +
                               std::to_string(plan.size()));
      return true;
    }
    if (next == plan.size()) return false;
    job = next++;
    return true;
  };

  const auto finish = [&](std::size_t job) {
    ++ended;
    if (options.on_end) options.on_end(plan[job], results[job], ended, plan.size());
  };

  while (!running.empty() || (!stopping && !exhausted)) {
    if (options.on_poll) options.on_poll();
    if (!stopping && options.stop != nullptr && *options.stop != 0) {
      stopping = true;
      const int requested = int(*options.stop);
      const int signal = requested == SIGINT || requested == SIGTERM || requested == SIGHUP ? requested : SIGINT;
      for (const Child& c : running) c.process->signal(signal);  // the group, else the child alone
    }
    while (!stopping && running.size() < limit && !exhausted) {
      std::size_t job = 0;
      if (!take(job)) {
        exhausted = true;
        break;
      }
      if (options.on_start) options.on_start(plan[job]);
      std::string error;
      std::unique_ptr<ChildProcess> process = spawn_job(executable, scene, plan[job], threads, error);
      if (!process) {
        results[job].status = JobStatus::kFailed;
        results[job].error = error;
        finish(job);
        continue;
      }
      running.push_back(Child{std::move(process), job, Clock::now()});
      // A stop requested from on_start (or a signal now) is seen before the next start.
      if (options.stop != nullptr && *options.stop != 0) break;
    }

    bool reaped = false;
    for (auto it = running.begin(); it != running.end();) {
      std::optional<int> exit_status;
      std::string lost;
      try {
        exit_status = it->process->poll();
        if (!exit_status) {
          ++it;
          continue;
        }
      } catch (const ChildProcessError& e) {
        lost = e.what();  // "lost the child process: <reason>"
      }
      JobResult& result = results[it->job];
      result.wall_seconds = std::chrono::duration<double>(Clock::now() - it->start).count();
      if (!exit_status) {
        result.status = JobStatus::kFailed;
        result.error = lost;
      } else if (it->process->term_signal() == 0) {
        result.exit_code = *exit_status;
        result.status = result.exit_code == 0                 ? JobStatus::kOk
                        : stopping && result.exit_code >= 128 ? JobStatus::kInterrupted
                                                              : JobStatus::kFailed;
      } else {
        result.term_signal = it->process->term_signal();
        result.exit_code = *exit_status;  // 128 + the signal
        result.status = stopping ? JobStatus::kInterrupted : JobStatus::kFailed;
      }
      const std::size_t job = it->job;
      it = running.erase(it);
      finish(job);
      reaped = true;
    }
    if (!reaped) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return results;
}

std::map<std::string, double> read_summary_numbers(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": not valid JSON: " + e.what());
  }
  if (!doc.is_object()) throw std::runtime_error(path + ": expected a JSON object at the top level");
  std::map<std::string, double> numbers;
  for (const auto& [key, value] : doc.items())
    if (value.is_number()) numbers[key] = value.get<double>();  // is_number() excludes booleans
  return numbers;
}

std::vector<SweepRecord> gather_sweep(const SweepSpec& spec, const std::vector<SweepJob>& plan,
                                      const std::vector<JobResult>& results) {
  if (plan.size() != results.size())
    throw std::invalid_argument("gather_sweep: " + std::to_string(plan.size()) + " jobs but " +
                                std::to_string(results.size()) + " results");
  std::vector<SweepRecord> records;
  records.reserve(plan.size());
  for (std::size_t i = 0; i < plan.size(); ++i) {
    SweepRecord rec;
    rec.parameter = spec.parameter;
    rec.value = plan[i].value;
    rec.seed = plan[i].seed;
    rec.replicate = plan[i].replicate;
    rec.result = results[i];
    rec.out_dir = plan[i].out_dir;
    rec.log_path = plan[i].log_path;
    const std::string summary = (fs::path(plan[i].out_dir) / "summary.json").string();
    std::error_code ec;
    // A job that never ran has only an earlier sweep's files, if any: those are not its results.
    if (results[i].status != JobStatus::kNotRun && fs::exists(summary, ec)) {
      rec.summary_found = true;
      try {
        rec.fields = read_summary_numbers(summary);
      } catch (const std::exception& e) {
        rec.summary_error = e.what();
      }
    }
    records.push_back(std::move(rec));
  }
  return records;
}

std::vector<std::string> field_names(const std::vector<SweepRecord>& records) {
  std::set<std::string> names;
  for (const SweepRecord& r : records)
    for (const auto& [name, value] : r.fields) names.insert(name);
  return {names.begin(), names.end()};
}

namespace {

std::string number_text(double x) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x);  // shortest round-trip form
  return ec == std::errc() ? std::string(buffer, end) : std::string();
}

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

const std::vector<std::string> kFixedColumns = {"parameter",   "value",        "seed",   "replicate", "status",
                                                "exit_status", "wall_seconds", "folder", "log"};

void check_written(std::ofstream& out, const std::string& path) {
  out.close();
  if (!out) throw std::runtime_error(path + ": cannot write");
}

}  // namespace

void write_sweep_csv(const std::string& path, const std::vector<SweepRecord>& records) {
  const std::vector<std::string> names = field_names(records);
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error(path + ": cannot create");
  std::vector<std::string> header = kFixedColumns;
  for (const std::string& name : names) {
    const bool clash = std::find(kFixedColumns.begin(), kFixedColumns.end(), name) != kFixedColumns.end();
    header.push_back(clash ? "summary." + name : name);
  }
  for (std::size_t i = 0; i < header.size(); ++i) out << (i ? "," : "") << csv_cell(header[i]);
  out << "\n";
  for (const SweepRecord& r : records) {
    const bool ran = r.result.status != JobStatus::kNotRun && r.result.exit_code >= 0;
    std::vector<std::string> row = {r.parameter,
                                    r.value,
                                    std::to_string(r.seed),
                                    std::to_string(r.replicate),
                                    to_string(r.result.status),
                                    ran ? std::to_string(r.result.exit_code) : "",
                                    ran ? number_text(r.result.wall_seconds) : "",
                                    r.out_dir,
                                    r.log_path};
    for (const std::string& name : names) {
      const auto it = r.fields.find(name);
      row.push_back(it == r.fields.end() ? "" : number_text(it->second));
    }
    for (std::size_t i = 0; i < row.size(); ++i) out << (i ? "," : "") << csv_cell(row[i]);
    out << "\n";
  }
  check_written(out, path);
}

void write_sweep_json(const std::string& path, const SweepSpec& spec, const std::vector<SweepRecord>& records) {
  using Json = nlohmann::ordered_json;  // keys in the order written, for people reading the file
  Json doc;
  doc["scene"] = spec.scene;
  doc["parameter"] = spec.parameter;
  doc["values"] = spec.values;
  doc["replicates"] = spec.replicates;
  doc["first_seed"] = spec.first_seed;
  doc["extra_overrides"] = spec.extra_overrides;
  doc["fields"] = field_names(records);
  Json jobs = Json::array();
  for (const SweepRecord& r : records) {
    const bool ran = r.result.status != JobStatus::kNotRun && r.result.exit_code >= 0;
    Json job;
    job["value"] = r.value;
    job["seed"] = r.seed;
    job["replicate"] = r.replicate;
    job["status"] = to_string(r.result.status);
    job["exit_status"] = ran ? Json(r.result.exit_code) : Json(nullptr);
    job["wall_seconds"] = ran ? Json(r.result.wall_seconds) : Json(nullptr);
    job["folder"] = r.out_dir;
    job["log"] = r.log_path;
    if (!r.result.error.empty()) job["error"] = r.result.error;
    job["summary_found"] = r.summary_found;
    if (!r.summary_error.empty()) job["summary_error"] = r.summary_error;
    Json summary = Json::object();
    for (const auto& [name, value] : r.fields) summary[name] = value;
    job["summary"] = std::move(summary);
    jobs.push_back(std::move(job));
  }
  doc["jobs"] = std::move(jobs);
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error(path + ": cannot create");
  out << doc.dump(2) << "\n";
  check_written(out, path);
}

std::vector<JobResult> run_jobs(const std::string& scene, const std::vector<SweepJob>& plan, int jobs,
                                const SweepRunOptions& options) {
  if (!options.executor) return execute_jobs(scene, plan, jobs, options);
  SweepRunOptions local = options;
  local.executor = nullptr;
  std::vector<JobResult> results = options.executor(scene, plan, jobs, local);
  if (results.size() != plan.size())
    throw std::logic_error("sweep: the executor returned " + std::to_string(results.size()) + " results for " +
                           std::to_string(plan.size()) + " jobs");
  return results;
}

SweepOutcome run_sweep(const SweepSpec& spec, const SweepRunOptions& options) {
  SweepOutcome outcome;
  outcome.plan = plan_sweep(spec);
  fs::create_directories(spec.out_dir);
  const std::vector<JobResult> results = run_jobs(spec.scene, outcome.plan, spec.jobs, options);
  outcome.records = gather_sweep(spec, outcome.plan, results);
  outcome.stopped = options.stop != nullptr && *options.stop != 0;
  for (const JobResult& r : results)
    if (r.status == JobStatus::kFailed) ++outcome.failed;
  outcome.csv_path = (fs::path(spec.out_dir) / "sweep.csv").string();
  outcome.json_path = (fs::path(spec.out_dir) / "sweep.json").string();
  write_sweep_csv(outcome.csv_path, outcome.records);
  write_sweep_json(outcome.json_path, spec, outcome.records);
  write_sweep_anova(spec, outcome.records);  // out_dir/anova.md and anova.json (experiments/sweep_anova.h)
  return outcome;
}

}  // namespace spudsim
