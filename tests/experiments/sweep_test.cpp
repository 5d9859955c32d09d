// Parameter sweeps: the plan (folders, overrides, seeds), validation naming the key, the child processes
// (failures, a forwarded stop), the gathered tables, and a real sweep of a tiny scene through the executable.
#include "experiments/sweep.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/scene_error.h"
#include "test_support.h"

namespace spudsim {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

SweepSpec spec_3x2(const fs::path& out) {
  SweepSpec spec;
  spec.scene = "scene.yaml";
  spec.parameter = "interactions[0].rolling_friction";
  spec.values = {"0.01", "0.06", "0.12"};
  spec.replicates = 2;
  spec.first_seed = 7;
  spec.extra_overrides = {"simulation.duration=0.02"};
  spec.out_dir = out.string();
  return spec;
}

TEST(SweepPlan, OneJobPerValueAndReplicateWithItsFolderOverridesAndSeed) {
  const fs::path out = "sweeps/rf";
  const std::vector<SweepJob> plan = plan_sweep(spec_3x2(out));
  ASSERT_EQ(plan.size(), 6u);
  const std::vector<std::string> values = {"0.01", "0.01", "0.06", "0.06", "0.12", "0.12"};
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const SweepJob& job = plan[i];
    SCOPED_TRACE(i);
    EXPECT_EQ(job.index, i);
    EXPECT_EQ(job.value, values[i]);
    EXPECT_EQ(job.replicate, int(i % 2));
    EXPECT_EQ(job.seed, 7u + i % 2);
    const std::string seed = std::to_string(job.seed);
    EXPECT_EQ(job.out_dir, (out / ("rolling_friction=" + values[i]) / ("seed" + seed)).string());
    EXPECT_EQ(job.log_path, (out / ("rolling_friction=" + values[i]) / ("seed" + seed) / "log.txt").string());
    EXPECT_THAT(job.overrides, ElementsAre("interactions[0].rolling_friction=" + values[i], "simulation.seed=" + seed,
                                           "simulation.duration=0.02"));
  }
  EXPECT_EQ(parameter_leaf("interactions[0].rolling_friction"), "rolling_friction");
  EXPECT_EQ(parameter_leaf("simulation.gravity[2]"), "gravity[2]");
  EXPECT_EQ(parameter_leaf("top"), "top");
}

TEST(SweepPlan, TheChildCommandIsRunQuietIntoTheJobFolder) {
  const SweepJob job = plan_sweep(spec_3x2("o"))[3];
  EXPECT_THAT(job_command("/bin/spudsim", "scene.yaml", job, 3),
              ElementsAre("/bin/spudsim", "run", "scene.yaml", "--quiet", "--out", job.out_dir, "--threads", "3",
                          "--set", "interactions[0].rolling_friction=0.06", "--set", "simulation.seed=8", "--set",
                          "simulation.duration=0.02"));
}

TEST(SweepPlan, TheCoresAreSharedBetweenTheRunsAtATimeAndTheirThreads) {
  EXPECT_EQ(threads_per_run(0, 0, 16), 1);  // a run per core
  EXPECT_EQ(threads_per_run(0, 4, 16), 4);
  EXPECT_EQ(threads_per_run(0, 3, 16), 5);   // whole threads: a core is left over
  EXPECT_EQ(threads_per_run(0, 32, 16), 1);  // more runs than cores: one thread each
  EXPECT_EQ(threads_per_run(2, 1, 16), 2);   // said: as said
  EXPECT_EQ(threads_per_run(0, 1, 0), 1);    // a machine that does not say its cores
}

TEST(SweepPlan, ARestartGoesToEveryChild) {
  SweepSpec spec = spec_3x2("o");
  spec.restart = "filled.bin";
  const SweepJob job = plan_sweep(spec)[3];
  EXPECT_THAT(job_command("/bin/spudsim", "scene.yaml", job),
              ElementsAre("/bin/spudsim", "run", "scene.yaml", "--quiet", "--out", job.out_dir, "--threads", "1",
                          "--restart", "filled.bin", "--set", "interactions[0].rolling_friction=0.06", "--set",
                          "simulation.seed=8", "--set", "simulation.duration=0.02"));
}

std::string plan_error(const SweepSpec& spec) {
  try {
    plan_sweep(spec);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

TEST(SweepPlan, BadInputsAreRefusedSayingWhich) {
  SweepSpec spec = spec_3x2("o");
  spec.values.clear();
  EXPECT_THAT(plan_error(spec), HasSubstr("no values for interactions[0].rolling_friction"));
  spec = spec_3x2("o");
  spec.values = {"0.1", ""};
  EXPECT_THAT(plan_error(spec), HasSubstr("empty value"));
  spec = spec_3x2("o");
  spec.values = {"0.1", "0.1"};
  EXPECT_THAT(plan_error(spec), HasSubstr("'0.1' is given twice"));
  spec = spec_3x2("o");
  spec.replicates = 0;
  EXPECT_THAT(plan_error(spec), HasSubstr("replicates must be >= 1, got 0"));
  spec = spec_3x2("o");
  spec.parameter = "simulation.seed";
  EXPECT_THAT(plan_error(spec), HasSubstr("simulation.seed"));
  spec = spec_3x2("o");
  spec.extra_overrides = {"simulation.seed=3"};
  EXPECT_THAT(plan_error(spec), HasSubstr("--first-seed"));
  spec = spec_3x2("o");
  spec.extra_overrides = {"interactions[0].rolling_friction=0.3"};
  EXPECT_THAT(plan_error(spec), HasSubstr("would overwrite the swept parameter"));
}

std::string validation_error(const SweepSpec& spec) {
  try {
    validate_sweep(spec);
  } catch (const SceneError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no SceneError";
  return "";
}

TEST(SweepValidation, EveryValueIsLoadedIntoTheSceneAndAnErrorNamesTheKey) {
  const fs::path dir = temp_dir();
  SweepSpec spec = spec_3x2(dir / "out");
  spec.scene = write_file(dir, "scene.yaml", kThreeBallsScene);
  EXPECT_NO_THROW(validate_sweep(spec));
  EXPECT_FALSE(fs::exists(dir / "out")) << "validation creates nothing";

  SweepSpec typo = spec;
  typo.parameter = "interactions[0].rolling_frictoin";
  EXPECT_THAT(validation_error(typo), HasSubstr("interactions[0].rolling_frictoin"));
  EXPECT_THAT(validation_error(typo), HasSubstr("unknown key"));

  SweepSpec no_pair = spec;
  no_pair.parameter = "interactions[3].rolling_friction";
  EXPECT_THAT(validation_error(no_pair), HasSubstr("interactions[3]"));

  SweepSpec negative = spec;  // the last value is out of range: found before any job runs
  negative.values = {"0.01", "-0.5"};
  const std::string message = validation_error(negative);
  EXPECT_THAT(message, HasSubstr("interactions[0].rolling_friction"));
  EXPECT_THAT(message, HasSubstr("-0.5"));

  SweepSpec missing = spec;
  missing.scene = (dir / "nope.yaml").string();
  EXPECT_THAT(validation_error(missing), HasSubstr(missing.scene));

  SweepSpec bad_extra = spec;
  bad_extra.extra_overrides = {"simulation.dtt=1e-5"};
  EXPECT_THAT(validation_error(bad_extra), HasSubstr("simulation.dtt"));
}

TEST(SweepGather, SummaryNumbersBecomeColumnsWithEmptyCellsAndFailedJobsListed) {
  const fs::path dir = temp_dir();
  SweepSpec spec;
  spec.scene = "scene.yaml";
  spec.parameter = "interactions[0].static_friction";
  spec.values = {"0.1", "0.5"};
  spec.replicates = 2;
  spec.out_dir = (dir / "sweep").string();
  const std::vector<SweepJob> plan = plan_sweep(spec);
  for (const SweepJob& job : plan) fs::create_directories(job.out_dir);
  // Numbers (integer, real, negative, exponent) are kept; strings, booleans, arrays, objects, null are not.
  write_file(plan[0].out_dir, "summary.json",
             R"({"frames": 3, "mean_speed": 0.25, "name": "x", "ok": true, "counts": [1, 2], "nested": {"a": 1},
                 "nothing": null})");
  write_file(plan[1].out_dir, "summary.json", R"({"mean_speed": -1.5e-3, "spacing_cv": 0.1})");
  // plan[2] failed before writing one; plan[3] left a torn file.
  write_file(plan[3].out_dir, "summary.json", R"({"frames": 2, "mean_)");

  std::vector<JobResult> results(4);
  results[0] = {JobStatus::kOk, 0, 0, 1.5, ""};
  results[1] = {JobStatus::kOk, 0, 0, 2.0, ""};
  results[2] = {JobStatus::kFailed, 1, 0, 0.25, ""};
  results[3] = {JobStatus::kInterrupted, 130, 0, 3.0, ""};
  const std::vector<SweepRecord> records = gather_sweep(spec, plan, results);
  ASSERT_EQ(records.size(), 4u);
  EXPECT_EQ(records[0].fields, (std::map<std::string, double>{{"frames", 3.0}, {"mean_speed", 0.25}}));
  EXPECT_FALSE(records[2].summary_found);
  EXPECT_TRUE(records[3].summary_found);
  EXPECT_THAT(records[3].summary_error, HasSubstr("not valid JSON"));
  EXPECT_THAT(field_names(records), ElementsAre("frames", "mean_speed", "spacing_cv"));

  const std::string csv = (dir / "sweep.csv").string();
  write_sweep_csv(csv, records);
  const auto folder = [&](int i) { return plan[i].out_dir + "," + plan[i].log_path; };
  EXPECT_THAT(read_lines(csv),
              ElementsAre("parameter,value,seed,replicate,status,exit_status,wall_seconds,folder,log,frames,mean_speed,"
                          "spacing_cv",
                          "interactions[0].static_friction,0.1,1,0,ok,0,1.5," + folder(0) + ",3,0.25,",
                          "interactions[0].static_friction,0.1,2,1,ok,0,2," + folder(1) + ",,-0.0015,0.1",
                          "interactions[0].static_friction,0.5,1,0,failed,1,0.25," + folder(2) + ",,,",
                          "interactions[0].static_friction,0.5,2,1,interrupted,130,3," + folder(3) + ",,,"));

  const std::string json_path = (dir / "sweep.json").string();
  write_sweep_json(json_path, spec, records);
  const nlohmann::json doc = nlohmann::json::parse(file_text(json_path));
  EXPECT_EQ(doc["parameter"], "interactions[0].static_friction");
  EXPECT_EQ(doc["fields"], nlohmann::json({"frames", "mean_speed", "spacing_cv"}));
  ASSERT_EQ(doc["jobs"].size(), 4u);
  EXPECT_EQ(doc["jobs"][0]["summary"], nlohmann::json({{"frames", 3}, {"mean_speed", 0.25}}));
  EXPECT_EQ(doc["jobs"][1]["seed"], 2);
  EXPECT_EQ(doc["jobs"][2]["status"], "failed");
  EXPECT_EQ(doc["jobs"][2]["exit_status"], 1);
  EXPECT_EQ(doc["jobs"][2]["log"], plan[2].log_path);
  EXPECT_TRUE(doc["jobs"][2]["summary"].empty());
  EXPECT_THAT(doc["jobs"][3]["summary_error"].get<std::string>(), HasSubstr("not valid JSON"));
}

TEST(SweepGather, ASummaryFieldNamedLikeAFixedColumnIsPrefixed) {
  SweepRecord r;
  r.parameter = "p";
  r.value = "1";
  r.fields = {{"seed", 4.0}};
  const std::string csv = (temp_dir() / "s.csv").string();
  write_sweep_csv(csv, {r});
  EXPECT_THAT(read_lines(csv)[0], HasSubstr(",log,summary.seed"));
}

TEST(SweepExecute, FailedJobsAreReportedWithTheirLogsAndDoNotStopTheOthers) {
  const fs::path dir = temp_dir();
  SweepSpec spec = spec_3x2(dir / "out");
  const std::vector<SweepJob> plan = plan_sweep(spec);
  SweepRunOptions options;
  options.executable = "/bin/false";
  std::vector<std::size_t> ended;
  options.on_end = [&](const SweepJob& job, const JobResult&, std::size_t n, std::size_t total) {
    EXPECT_EQ(total, 6u);
    EXPECT_EQ(n, ended.size() + 1);
    ended.push_back(job.index);
  };
  const std::vector<JobResult> results = execute_jobs(spec.scene, plan, 2, options);
  ASSERT_EQ(results.size(), 6u);
  EXPECT_EQ(ended.size(), 6u);
  for (std::size_t i = 0; i < plan.size(); ++i) {
    EXPECT_EQ(results[i].status, JobStatus::kFailed);
    EXPECT_EQ(results[i].exit_code, 1);
    EXPECT_TRUE(fs::exists(plan[i].log_path)) << plan[i].log_path;
  }

  options.executable = (dir / "no_such_program").string();
  options.on_end = nullptr;
  const std::vector<JobResult> missing = execute_jobs(spec.scene, plan, 2, options);
  EXPECT_EQ(missing[0].status, JobStatus::kFailed);
  EXPECT_THAT(missing[0].error, HasSubstr("cannot start"));
}

TEST(SweepExecute, AStopIsForwardedToTheRunningChildrenAndNoNewJobStarts) {
  const fs::path dir = temp_dir();
  // A child that, like `spudsim run`, ends with 128 + 2 on SIGINT; it would otherwise run 5 s.
  const std::string script = write_file(dir, "child.sh",
                                        "#!/bin/sh\ntrap 'echo stopped; exit 130' INT\n"
                                        "i=0; while [ $i -lt 50 ]; do sleep 0.1; i=$((i+1)); done\nexit 0\n");
  ::chmod(script.c_str(), 0755);
  SweepSpec spec = spec_3x2(dir / "out");
  const std::vector<SweepJob> plan = plan_sweep(spec);
  volatile std::sig_atomic_t stop = 0;
  SweepRunOptions options;
  options.executable = script;
  options.stop = &stop;
  std::size_t started = 0;
  options.on_start = [&](const SweepJob&) {
    if (++started == 2) stop = SIGINT;  // as if Ctrl-C came while the first two run
  };
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<JobResult> results = execute_jobs(spec.scene, plan, 2, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(seconds, 4.0);
  for (std::size_t i = 0; i < plan.size(); ++i) {
    SCOPED_TRACE(i);
    if (i < 2) {
      EXPECT_EQ(results[i].status, JobStatus::kInterrupted);
      EXPECT_EQ(results[i].exit_code, 130);
      EXPECT_THAT(file_text(plan[i].log_path), HasSubstr("stopped"));
    } else {
      EXPECT_EQ(results[i].status, JobStatus::kNotRun);
      EXPECT_FALSE(fs::exists(plan[i].out_dir));
    }
  }
}

// A job source (as an MPI rank's queue): the jobs start in the order it gives, none after it says no more,
// and the wait loop is polled while children run; a job it gives outside the plan is refused.
TEST(SweepExecute, JobsComeFromTheSourceInItsOrderAndTheLoopIsPolled) {
  const fs::path dir = temp_dir();
  const std::string script = write_file(dir, "child.sh", "#!/bin/sh\nsleep 0.1\nexit 0\n");
  ::chmod(script.c_str(), 0755);
  SweepSpec spec = spec_3x2(dir / "out");
  const std::vector<SweepJob> plan = plan_sweep(spec);
  SweepRunOptions options;
  options.executable = script;
  const std::vector<std::size_t> order{4, 1, 5};
  std::size_t given = 0, asked = 0, polls = 0;
  options.next_job = [&](std::size_t& job) {
    ++asked;
    if (given == order.size()) return false;
    job = order[given++];
    return true;
  };
  options.on_poll = [&] { ++polls; };
  std::vector<std::size_t> started;
  options.on_start = [&](const SweepJob& job) { started.push_back(job.index); };
  const std::vector<JobResult> results = execute_jobs(spec.scene, plan, 1, options);
  EXPECT_THAT(started, ElementsAre(4u, 1u, 5u));
  EXPECT_EQ(asked, 4u);  // asked once more, told no more, not asked again
  EXPECT_GE(polls, 3u);  // three children of 0.1 s at 20 ms a pass
  for (std::size_t i = 0; i < plan.size(); ++i)
    EXPECT_EQ(results[i].status, i == 1 || i == 4 || i == 5 ? JobStatus::kOk : JobStatus::kNotRun) << i;

  options.next_job = [](std::size_t& job) {
    job = 6;
    return true;
  };
  try {
    execute_jobs(spec.scene, plan, 1, options);
    ADD_FAILURE() << "a job outside the plan was started";
  } catch (const std::logic_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("next_job gave job 6 of a plan of 6"));
  }
}

// validate_sweep, then run_sweep with the real executable as the children.
SweepOutcome run_through_the_executable(const SweepSpec& spec) {
  EXPECT_NO_THROW(validate_sweep(spec));
  SweepRunOptions options;
  options.executable = SPUDSIM_EXECUTABLE;
  return run_sweep(spec, options);
}

TEST(SweepEndToEnd, TwoValuesTimesTwoSeedsRunInParallelThroughTheExecutable) {
  const fs::path dir = temp_dir();
  SweepSpec spec;
  spec.scene = write_file(dir, "tiny.yaml", kThreeBallsScene);
  spec.parameter = "interactions[0].rolling_friction";
  spec.values = {"0.01", "0.12"};
  spec.replicates = 2;
  spec.first_seed = 3;
  spec.out_dir = (dir / "sweep").string();
  spec.jobs = 2;
  const SweepOutcome outcome = run_through_the_executable(spec);
  ASSERT_EQ(outcome.records.size(), 4u);
  EXPECT_EQ(outcome.failed, 0u);
  EXPECT_FALSE(outcome.stopped);
  for (const SweepRecord& r : outcome.records) {
    SCOPED_TRACE(r.out_dir);
    EXPECT_EQ(r.result.status, JobStatus::kOk) << file_text(r.log_path);
    EXPECT_TRUE(fs::exists(fs::path(r.out_dir) / "results.h5"));
    EXPECT_TRUE(fs::exists(r.log_path));
  }
  EXPECT_TRUE(fs::exists(dir / "sweep" / "rolling_friction=0.12" / "seed4" / "results.h5"));
  // Each run got its own overrides: its log holds the child's scene report, which lists them.
  const std::string log = file_text(outcome.records[3].log_path);
  EXPECT_THAT(log, HasSubstr("--set interactions[0].rolling_friction=0.12"));
  EXPECT_THAT(log, HasSubstr("--set simulation.seed=4"));
  const std::vector<std::string> csv = read_lines(outcome.csv_path);
  ASSERT_EQ(csv.size(), 5u);
  EXPECT_THAT(csv[1], HasSubstr("interactions[0].rolling_friction,0.01,3,0,ok,0,"));
  EXPECT_THAT(csv[4], HasSubstr("interactions[0].rolling_friction,0.12,4,1,ok,0,"));
  EXPECT_TRUE(fs::exists(outcome.json_path));
}

// A checkpoint of the tiny scene at its end (0.01 s), written by a real run.
std::string tiny_checkpoint(const fs::path& dir, const std::string& scene) {
  const std::string out = (dir / "fill").string();
  const std::string command =
      std::string(SPUDSIM_EXECUTABLE) + " run '" + scene + "' --quiet --out '" + out + "' > /dev/null 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0);
  return out + "/checkpoint.bin";
}

std::string restart_error(const std::string& checkpoint, const std::string& scene,
                          const std::vector<std::string>& overrides, int replicates) {
  try {
    check_restart(checkpoint, load_scene(scene, overrides), "v=1", replicates);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SweepRestart, ACheckpointThatCannotServeTheRunsIsRefusedSayingWhy) {
  const fs::path dir = temp_dir();
  const std::string scene = write_file(dir, "tiny.yaml", kThreeBallsScene);
  const std::string checkpoint = tiny_checkpoint(dir, scene);
  const std::vector<std::string> longer = {"simulation.duration=0.02", "simulation.restart_jitter=0.01"};
  EXPECT_EQ(restart_error(checkpoint, scene, longer, 2), "(no error)");
  // Friction is not part of the checkpoint's state: a sweep over it restarts from one filled box.
  std::vector<std::string> friction = longer;
  friction.push_back("interactions[0].static_friction=0.5");
  EXPECT_EQ(restart_error(checkpoint, scene, friction, 2), "(no error)");
  std::vector<std::string> other_dt = longer;
  other_dt.push_back("simulation.dt=5e-5");
  EXPECT_THAT(restart_error(checkpoint, scene, other_dt, 2), HasSubstr("run v=1: the checkpoint is of another state"));
  EXPECT_THAT(restart_error(checkpoint, scene, {"simulation.restart_jitter=0.01"}, 2),
              HasSubstr("simulation.duration 0.010000 s does not go past the checkpoint's time 0.010000 s"));
  EXPECT_THAT(restart_error(checkpoint, scene, {"simulation.duration=0.02"}, 2),
              HasSubstr("add --set simulation.restart_jitter=0.01"));
  EXPECT_EQ(restart_error(checkpoint, scene, {"simulation.duration=0.02"}, 1), "(no error)");  // one run needs no kick
  EXPECT_THAT(restart_error((dir / "none.bin").string(), scene, longer, 2), HasSubstr((dir / "none.bin").string()));
}

TEST(SweepRestart, ReplicatesContinueFromTheCheckpointEachWithItsOwnKick) {
  const fs::path dir = temp_dir();
  SweepSpec spec;
  spec.scene = write_file(dir, "tiny.yaml", kThreeBallsScene);
  spec.restart = tiny_checkpoint(dir, spec.scene);
  spec.parameter = "interactions[0].rolling_friction";
  spec.values = {"0.05"};
  spec.replicates = 2;
  spec.extra_overrides = {"simulation.duration=0.02", "simulation.restart_jitter=0.05"};
  spec.out_dir = (dir / "sweep").string();
  spec.jobs = 2;
  const SweepOutcome outcome = run_through_the_executable(spec);
  ASSERT_EQ(outcome.records.size(), 2u);
  for (const SweepRecord& r : outcome.records) {
    ASSERT_EQ(r.result.status, JobStatus::kOk) << file_text(r.log_path);
    EXPECT_THAT(file_text(r.log_path), HasSubstr("restart"));
  }
  // Different kicks: the two runs end in different states.
  EXPECT_NE(file_text(outcome.records[0].out_dir + "/checkpoint.bin"),
            file_text(outcome.records[1].out_dir + "/checkpoint.bin"));
}

}  // namespace
}  // namespace spudsim
