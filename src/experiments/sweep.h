#pragma once
// Parameter sweeps: every (value, replicate) of one scene parameter run as a child `spudsim run` process,
// at most `jobs` at a time, and their summary.json files gathered into one table.
//
//   plan_sweep      the jobs, in order value-major (v0 seed s0, v0 seed s1, ..., v1 seed s0, ...); no side effects
//   validate_sweep  loads the scene once per value with that job's overrides, so a bad scene, key or value
//                   throws SceneError (naming the key) before anything runs
//   execute_jobs    the child processes; a failed job does not stop the others; a stop request (Ctrl-C)
//                   is forwarded to the running children, which are waited for, and no new job starts
//   run_jobs        execute_jobs, or the options' executor when one is set (app/mpi_ranks.h spreads the
//                   plan over MPI ranks with it); every ensemble (sweep, calibration, diagnosis) runs through it
//   gather_sweep    each job's outcome and the top-level numbers of its summary.json
//   write_sweep_csv / write_sweep_json   out_dir/sweep.csv and out_dir/sweep.json
//   run_sweep       all of the above except validation
//
// Folders: out_dir/<parameter leaf>=<value>/seed<N>/ holds a job's results.h5, checkpoint.bin,
// summary.json (when the run writes one) and log.txt (the child's stdout and stderr).
#include <csignal>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "io/sweep_folder.h"  // parameter_leaf, the folder layout

namespace spudsim {

struct Scene;

struct SweepSpec {
  std::string scene;                         // scene file, as `spudsim run` takes it
  std::string parameter;                     // a --set key path, e.g. interactions[0].rolling_friction
  std::vector<std::string> values;           // as typed; each becomes `parameter=value`
  int replicates = 1;                        // runs per value, >= 1, with seeds first_seed, first_seed + 1, ...
  std::uint64_t first_seed = 1;              // simulation.seed of replicate 0
  std::vector<std::string> extra_overrides;  // further --set key=value, the same for every job
  std::string out_dir;                       // the sweep's folder (created)
  int jobs = 0;                              // child processes at a time; 0: all cores
  std::string restart;                       // a checkpoint every run continues from; empty: each from t = 0
};

struct SweepJob {
  std::size_t index = 0;               // position in the plan, 0-based
  std::string value;                   // the parameter's value, as typed
  int replicate = 0;                   // 0-based
  std::uint64_t seed = 0;              // first_seed + replicate
  std::vector<std::string> overrides;  // {parameter=value, simulation.seed=seed, extra...}, in that order
  std::string out_dir;                 // out_dir/<leaf>=<value>/seed<seed>
  std::string log_path;                // out_dir/log.txt of this job
  std::string restart;                 // --restart CHECKPOINT for the run; empty: from t = 0
};

// One job per (value, replicate). Throws std::invalid_argument (saying which input) for an empty scene,
// parameter or out_dir, no values, an empty or duplicated value or one containing '/', replicates < 1,
// seeds past 2^64, or a parameter or extra override that sets simulation.seed or the swept parameter
// (either would overwrite what the sweep sets).
std::vector<SweepJob> plan_sweep(const SweepSpec& spec);

// plan_sweep's checks, then load_scene(spec.scene, overrides) for the first replicate of each value.
// Throws std::invalid_argument or SceneError (its message names the file and the key path).
void validate_sweep(const SweepSpec& spec);

// How a job ended.
enum class JobStatus { kNotRun, kOk, kFailed, kInterrupted };
const char* to_string(JobStatus status);  // "not_run", "ok", "failed", "interrupted"

struct JobResult {
  JobStatus status = JobStatus::kNotRun;
  int exit_code = -1;         // the child's exit status; 128 + signal when a signal ended it; -1 if not run
  int term_signal = 0;        // the signal that ended the child, 0 if it exited
  double wall_seconds = 0.0;  // s, from start to end of the child
  std::string error;          // why it could not start (posix_spawn, log file), empty otherwise
};

struct SweepRunOptions;
// Runs a plan and returns one result per job, in plan order, as execute_jobs does; it may run the jobs
// anywhere, as long as each job's files end up in its out_dir.
using JobExecutor = std::function<std::vector<JobResult>(const std::string& scene, const std::vector<SweepJob>& plan,
                                                         int jobs, const SweepRunOptions& options)>;

struct SweepRunOptions {
  std::string executable;  // the spudsim to run; empty: this process's own (/proc/self/exe)
  // Polled while children run: non-zero (a signal number) means stop: the signal (SIGINT for values that
  // are not a signal) goes to each running child's process group, the children are waited for, and jobs
  // not yet started stay kNotRun. Children run in their own process groups, so a terminal's Ctrl-C
  // reaches only this process, which forwards it once (a second SIGINT would kill a child mid-frame).
  const volatile std::sig_atomic_t* stop = nullptr;
  std::function<void(const SweepJob&)> on_start;
  // After each job ends: the job, its result, how many have ended (1-based) and the plan's size.
  std::function<void(const SweepJob&, const JobResult&, std::size_t ended, std::size_t total)> on_end;
  // Where execute_jobs takes its next job from, when a slot is free: set, the plan index it writes (true),
  // or none more (false, asked no more), so that processes can share one plan (app/mpi_ranks.h: a queue
  // on rank 0); unset, the plan in order. Jobs never taken stay kNotRun.
  std::function<bool(std::size_t& job)> next_job;
  // Called on every pass of execute_jobs' wait loop, about every 20 ms while children run.
  std::function<void()> on_poll;
  // Empty: run_jobs runs the plan here (execute_jobs). The executor gets these options with this field empty.
  JobExecutor executor;
  // Threads each run steps on (`spudsim run --threads`); 0: the cores shared out between the runs at a
  // time (threads_per_run), so 1 while there are as many runs as cores.
  int threads_per_run = 0;
};

// The threads per run for `jobs` runs at a time (0: one per core) on `cores` cores, unless `threads`
// (> 0) says: the cores shared out, at least 1. An ensemble of many runs is fastest one thread a run
// (runs scale perfectly, threads do not); a few long runs on many cores take the cores left over.
int threads_per_run(int threads, int jobs, int cores);

// Whether runs of `scene` (loaded with a job's overrides) can continue from `checkpoint`: it is readable
// (CheckpointError naming the file otherwise), comes from a scene with the same state (clumps, parts and
// their motion, fill, dt: Scene::state_hash), ends before the scene's duration, and, when `replicates` > 1,
// the scene kicks the replicates apart (simulation.restart_jitter > 0; without it every seed would continue
// bit for bit alike). Throws std::invalid_argument naming `job` and what to change.
void check_restart(const std::string& checkpoint, const Scene& scene, const std::string& job, int replicates);

// The child's argument vector: executable run SCENE --quiet --out DIR --threads T [--restart CHECKPOINT]
// --set O1 --set O2 ...
std::vector<std::string> job_command(const std::string& executable, const std::string& scene, const SweepJob& job,
                                     int threads = 1);

// Resolves jobs = 0 to the number of cores (at least 1).
int effective_jobs(int jobs);

// Runs the jobs, at most effective_jobs(jobs) at a time, each with stdin /dev/null and stdout + stderr to its
// log_path (its folder is created). Returns one result per job, in plan order.
std::vector<JobResult> execute_jobs(const std::string& scene, const std::vector<SweepJob>& plan, int jobs,
                                    const SweepRunOptions& options);

// options.executor(scene, plan, jobs, options without it) when set, else execute_jobs.
std::vector<JobResult> run_jobs(const std::string& scene, const std::vector<SweepJob>& plan, int jobs,
                                const SweepRunOptions& options);

// One row of sweep.csv / one entry of sweep.json.
struct SweepRecord {
  std::string parameter, value;
  std::uint64_t seed = 0;
  int replicate = 0;
  JobResult result;
  std::string out_dir, log_path;
  bool summary_found = false;            // summary.json existed
  std::string summary_error;             // it existed but was not a readable JSON object
  std::map<std::string, double> fields;  // its top-level number fields (booleans, strings, arrays skipped)
};

// The top-level number fields of a summary.json. Throws std::runtime_error when the file cannot be read,
// is not JSON or is not an object.
std::map<std::string, double> read_summary_numbers(const std::string& path);

// Pairs plan[i] with results[i] (same sizes, else std::invalid_argument) and reads each job's
// out_dir/summary.json if present; an unreadable one is noted in summary_error, not thrown.
std::vector<SweepRecord> gather_sweep(const SweepSpec& spec, const std::vector<SweepJob>& plan,
                                      const std::vector<JobResult>& results);

// The union of the records' field names, sorted.
std::vector<std::string> field_names(const std::vector<SweepRecord>& records);

// CSV, one row per record: parameter, value, seed, replicate, status, exit_status (empty if not run),
// wall_seconds, folder, log, then every name of field_names (a name equal to one of these columns gets a
// "summary." prefix), an empty cell where a record lacks it. Numbers in shortest round-trip form; cells
// with a comma, quote or newline are quoted (RFC 4180). Throws std::runtime_error if it cannot write.
void write_sweep_csv(const std::string& path, const std::vector<SweepRecord>& records);

// JSON: {"scene", "parameter", "values", "replicates", "first_seed", "extra_overrides", "fields",
// "jobs": [{"value", "seed", "replicate", "status", "exit_status" (null if not run), "wall_seconds",
// "folder", "log", "summary_found", "summary_error"?, "summary": {name: number}}]}; a missing field is
// absent from that job's "summary". Throws std::runtime_error if it cannot write.
void write_sweep_json(const std::string& path, const SweepSpec& spec, const std::vector<SweepRecord>& records);

struct SweepOutcome {
  std::vector<SweepJob> plan;
  std::vector<SweepRecord> records;  // one per job, plan order
  std::string csv_path, json_path;
  bool stopped = false;    // a stop request ended the sweep early
  std::size_t failed = 0;  // jobs kFailed
};

// plan_sweep, execute_jobs, gather_sweep, and the two tables in spec.out_dir (written also when stopped).
SweepOutcome run_sweep(const SweepSpec& spec, const SweepRunOptions& options);

}  // namespace spudsim
