// The sweep's ANOVA of the activity zone (experiments/sweep_anova.h): results.h5 files made by hand for
// 3 levels x 2 replicates with known values, checked against a hand-computed table; the start-time filter;
// one replicate; a failed level; results without /device.
#include "experiments/sweep_anova.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/hdf5_handle.h"
#include "test_support.h"

namespace spudsim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// dir/results.h5 with /device/activity/{time, count, mean_speed, mean_angular_speed}.
void write_activity(const fs::path& dir, const std::vector<double>& time, const std::vector<std::int32_t>& count,
                    const std::vector<double>& speed, const std::vector<double>& angular) {
  fs::create_directories(dir);
  silence_hdf5_errors();
  const std::string path = (dir / "results.h5").string();
  const H5Id file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, "create " + path);
  const H5Id device = create_group(file.get(), "device");
  const H5Id a = create_group(device.get(), "activity");
  const hsize_t n = time.size();
  write_doubles(a.get(), "time", time.data(), {n}, "s");
  write_int32s(a.get(), "count", count.data(), {n}, "-");
  write_doubles(a.get(), "mean_speed", speed.data(), {n}, "m/s");
  write_doubles(a.get(), "mean_angular_speed", angular.data(), {n}, "rad/s");
}

// Every run samples at 0.5, 1.0, 1.5 and 2.0 s. The 0.5 s sample (9 m/s) falls before the default start
// time and the 2.0 s one has an empty zone (count 0, 100 m/s), so with start 1.0 each run keeps {a, b}.
// The angular speeds are twice the speeds.
void write_run(const fs::path& dir, double a, double b) {
  write_activity(dir, {0.5, 1.0, 1.5, 2.0}, {5, 3, 3, 0}, {9.0, a, b, 100.0}, {18.0, 2 * a, 2 * b, 200.0});
}

SweepRecord record(const std::string& value, std::uint64_t seed, const fs::path& dir,
                   JobStatus status = JobStatus::kOk) {
  SweepRecord r;
  r.parameter = "interactions[0].rolling_friction";
  r.value = value;
  r.seed = seed;
  r.replicate = int(seed) - 1;
  r.result.status = status;
  r.result.exit_code = status == JobStatus::kOk ? 0 : 1;
  r.out_dir = dir.string();
  return r;
}

// Levels 0.01: runs {1, 3}, {2, 4}; 0.06: {4, 6}, {5, 7}; 0.12: {7, 9}, {8, 10} (m/s, kept samples).
std::vector<SweepRecord> three_by_two(const fs::path& root, int replicates = 2) {
  const std::vector<std::string> values = {"0.01", "0.06", "0.12"};
  std::vector<SweepRecord> records;
  for (int level = 0; level < 3; ++level)
    for (int r = 0; r < replicates; ++r) {
      const fs::path dir = root / ("rolling_friction=" + values[level]) / ("seed" + std::to_string(r + 1));
      const double a = 1.0 + 3.0 * level + r;
      write_run(dir, a, a + 2.0);
      records.push_back(record(values[level], std::uint64_t(r + 1), dir));
    }
  return records;
}

void expect_row(const AnovaRow& row, double ss, int df, double ms) {
  EXPECT_NEAR(row.ss, ss, 1e-12 * std::max(1.0, ss));
  EXPECT_EQ(row.df, df);
  EXPECT_NEAR(row.ms, ms, 1e-12 * std::max(1.0, ms));
}

TEST(SweepAnovaTest, PooledAndReplicateTablesMatchHandComputation) {
  const SweepAnovaReport report = analyse_sweep_activity(three_by_two(temp_dir()));
  EXPECT_FALSE(report.nothing_to_analyse);
  EXPECT_EQ(report.values, (std::vector<std::string>{"0.01", "0.06", "0.12"}));
  EXPECT_TRUE(report.skipped_values.empty());
  EXPECT_TRUE(report.notes.empty());
  ASSERT_EQ(report.runs.size(), 6u);
  EXPECT_EQ(report.runs[0].samples, 2u);
  EXPECT_DOUBLE_EQ(report.runs[0].mean_speed, 2.0);

  // Pooled time samples: 0.01 {1,3,2,4} mean 2.5; 0.06 {4,6,5,7} mean 5.5; 0.12 {7,9,8,10} mean 8.5;
  // grand mean 5.5, N = 12, k = 3.
  //   SS_between = 4 (3^2 + 0 + 3^2) = 72,                df 2, MS 36
  //   SS_within  = 3 (1.5^2 + 0.5^2 + 0.5^2 + 1.5^2) = 15, df 9, MS 15/9
  //   SS_total   = 87,                                     df 11
  //   F = 36 / (15/9) = 21.6; with d1 = 2: p = (d2 / (d2 + 2F))^(d2/2) = (9 / 52.2)^4.5,
  //   F crit = (d2/2) (alpha^(-2/d2) - 1) = 4.5 (0.05^(-2/9) - 1)
  const QuantityAnova& v = report.velocity;
  EXPECT_EQ(v.name, "velocity");
  EXPECT_EQ(v.units, "m/s");
  ASSERT_TRUE(v.pooled.anova.has_value()) << v.pooled.note;
  const OneWayAnova& p = *v.pooled.anova;
  expect_row(p.between, 72.0, 2, 36.0);
  expect_row(p.within, 15.0, 9, 15.0 / 9.0);
  expect_row(p.total, 87.0, 11, 87.0 / 11.0);
  EXPECT_NEAR(p.f, 21.6, 1e-12);
  EXPECT_NEAR(p.p_value, std::pow(9.0 / 52.2, 4.5), 1e-14);
  EXPECT_NEAR(p.f_crit, 4.5 * (std::pow(0.05, -2.0 / 9.0) - 1.0), 1e-9);
  ASSERT_EQ(v.pooled.levels.size(), 3u);
  EXPECT_EQ(v.pooled.levels[1].n, 4u);
  EXPECT_EQ(v.pooled.levels[1].runs, 2u);
  EXPECT_DOUBLE_EQ(v.pooled.levels[1].mean, 5.5);
  EXPECT_NEAR(v.pooled.levels[1].sd, std::sqrt(5.0 / 3.0), 1e-14);  // SS 5 over n - 1 = 3
  EXPECT_TRUE(std::isnan(v.lag1_autocorrelation));                  // two samples per run: undefined

  // Run means as observations: 0.01 {2, 3}, 0.06 {5, 6}, 0.12 {8, 9}; grand mean 5.5, N = 6.
  //   SS_between = 2 (3^2 + 0 + 3^2) = 36,  df 2, MS 18
  //   SS_within  = 3 (0.5^2 + 0.5^2) = 1.5, df 3, MS 0.5
  //   SS_total   = 37.5, df 5;  F = 36;  eta^2 = 36 / 37.5 = 0.96
  //   p = (3 / (3 + 72))^1.5 = 0.04^1.5 = 0.008;  F crit = 1.5 (0.05^(-2/3) - 1)
  ASSERT_TRUE(v.replicate.anova.has_value()) << v.replicate.note;
  const OneWayAnova& r = *v.replicate.anova;
  expect_row(r.between, 36.0, 2, 18.0);
  expect_row(r.within, 1.5, 3, 0.5);
  expect_row(r.total, 37.5, 5, 7.5);
  EXPECT_NEAR(r.f, 36.0, 1e-12);
  EXPECT_NEAR(r.p_value, 0.008, 1e-15);
  EXPECT_NEAR(r.f_crit, 1.5 * (std::pow(0.05, -2.0 / 3.0) - 1.0), 1e-9);
  EXPECT_NEAR(r.eta_squared, 0.96, 1e-14);
  EXPECT_TRUE(r.significant);
  EXPECT_DOUBLE_EQ(v.replicate.levels[2].mean, 8.5);
  EXPECT_NEAR(v.replicate.levels[2].sd, std::sqrt(0.5), 1e-14);

  // Angular speeds are twice the speeds: every SS x 4, the same F and p.
  const QuantityAnova& w = report.angular_velocity;
  EXPECT_EQ(w.units, "rad/s");
  ASSERT_TRUE(w.pooled.anova && w.replicate.anova);
  expect_row(w.pooled.anova->between, 288.0, 2, 144.0);
  expect_row(w.pooled.anova->within, 60.0, 9, 60.0 / 9.0);
  EXPECT_NEAR(w.pooled.anova->f, 21.6, 1e-12);
  expect_row(w.replicate.anova->between, 144.0, 2, 72.0);
  EXPECT_NEAR(w.replicate.anova->f, 36.0, 1e-12);
}

TEST(SweepAnovaTest, StartTimeFilter) {
  const std::vector<SweepRecord> records = three_by_two(temp_dir());
  // From 0 s the 0.5 s sample (9 m/s, zone not empty) is kept too: 3 samples per run, 6 per level.
  SweepAnovaOptions from_zero;
  from_zero.start_time = 0.0;
  const SweepAnovaReport all = analyse_sweep_activity(records, from_zero);
  EXPECT_EQ(all.runs[0].samples, 3u);
  EXPECT_DOUBLE_EQ(all.runs[0].mean_speed, (9.0 + 1.0 + 3.0) / 3.0);
  EXPECT_EQ(all.velocity.pooled.levels[0].n, 6u);
  EXPECT_EQ(all.velocity.pooled.anova->within.df, 18 - 3);
  // From 1.2 s only the 1.5 s sample is left (the 2.0 s one has an empty zone): 0.01 pools {3, 4}.
  SweepAnovaOptions late;
  late.start_time = 1.2;
  const SweepAnovaReport one = analyse_sweep_activity(records, late);
  EXPECT_EQ(one.runs[0].samples, 1u);
  EXPECT_EQ(one.velocity.pooled.levels[0].n, 2u);
  EXPECT_DOUBLE_EQ(one.velocity.pooled.levels[0].mean, 3.5);
  EXPECT_DOUBLE_EQ(one.velocity.replicate.levels[0].mean, 3.5);  // each run's mean is its one sample
  // From 2.5 s nothing is left: every run is left out, every level skipped, no ANOVA.
  SweepAnovaOptions after_end;
  after_end.start_time = 2.5;
  const SweepAnovaReport none = analyse_sweep_activity(records, after_end);
  EXPECT_TRUE(none.runs.empty());
  EXPECT_EQ(none.skipped_values.size(), 3u);
  EXPECT_FALSE(none.velocity.pooled.anova.has_value());
  EXPECT_THAT(none.velocity.pooled.note, HasSubstr("needs at least 2 levels"));
  EXPECT_THAT(none.notes.front(), HasSubstr("no activity samples with time >= 2.5 s"));
}

TEST(SweepAnovaTest, OneReplicateSaysTheReplicateAnovaIsNotPossible) {
  const fs::path root = temp_dir();
  const SweepAnovaReport report = analyse_sweep_activity(three_by_two(root, 1));
  // The pooled table still exists: N = 6 samples in 3 levels.
  ASSERT_TRUE(report.velocity.pooled.anova.has_value());
  EXPECT_EQ(report.velocity.pooled.anova->within.df, 3);
  EXPECT_FALSE(report.velocity.replicate.anova.has_value());
  EXPECT_THAT(report.velocity.replicate.note, HasSubstr("needs at least 2 runs (seeds) per level"));
  EXPECT_THAT(report.velocity.replicate.note, HasSubstr("0.01 has 1"));
  EXPECT_THAT(report.velocity.replicate.note, HasSubstr("--replicates 2"));

  SweepSpec spec;
  spec.parameter = "interactions[0].rolling_friction";
  spec.out_dir = root.string();
  const AnovaReportPaths paths = write_sweep_anova(spec, three_by_two(root, 1));
  std::ifstream md(paths.markdown);
  std::stringstream text;
  text << md.rdbuf();
  EXPECT_THAT(text.str(), HasSubstr("The replicate ANOVA is not possible"));
  EXPECT_THAT(text.str(), HasSubstr("| Between groups |"));
  EXPECT_THAT(text.str(), HasSubstr("autocorrelated"));
}

TEST(SweepAnovaTest, FailedLevelIsSkippedAndTheReportFilesHoldTheNumbers) {
  const fs::path root = temp_dir();
  std::vector<SweepRecord> records = three_by_two(root);
  records[4].result.status = JobStatus::kFailed;  // both runs of 0.12
  records[5].result.status = JobStatus::kFailed;
  records[1].out_dir = (root / "missing").string();  // finished, but its results file is gone
  SweepSpec spec;
  spec.parameter = records[0].parameter;
  spec.out_dir = root.string();
  const AnovaReportPaths paths = write_sweep_anova(spec, records);
  EXPECT_EQ(paths.markdown, (root / "anova.md").string());
  EXPECT_EQ(paths.json, (root / "anova.json").string());

  std::ifstream in(paths.json);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["skipped_values"], nlohmann::json::array({"0.12"}));
  EXPECT_EQ(j["runs"].size(), 3u);
  const std::string notes = j["notes"].dump();
  EXPECT_THAT(notes, HasSubstr("rolling_friction=0.12 seed 1: failed, left out"));
  EXPECT_THAT(notes, HasSubstr("rolling_friction=0.12: no run gave samples"));
  EXPECT_THAT(notes, HasSubstr("missing/results.h5: no such file"));
  // 0.01 has one run left (seed 1), so no replicate ANOVA; pooled over 0.01 {1, 3} and 0.06 {4, 6, 5, 7}:
  //   means 2 and 5.5, grand mean 26/6 = 13/3;
  //   SS_between = 2 (2 - 13/3)^2 + 4 (5.5 - 13/3)^2 = 98/9 + 49/9 = 49/3,  df 1
  //   SS_within  = (1 + 1) + (2.25 + 0.25 + 0.25 + 2.25) = 7,             df 4
  //   F = (49/3) / (7/4) = 28/3
  EXPECT_TRUE(j["velocity"]["replicate"]["anova"].is_null());
  const nlohmann::json& pooled = j["velocity"]["pooled"]["anova"];
  EXPECT_NEAR(pooled["between"]["ss"].get<double>(), 49.0 / 3.0, 1e-12);
  EXPECT_EQ(pooled["within"]["df"].get<int>(), 4);
  EXPECT_NEAR(pooled["f"].get<double>(), 28.0 / 3.0, 1e-12);
  EXPECT_TRUE(j["velocity"]["pooled"]["levels"][0]["sd"].is_number());
}

TEST(SweepAnovaTest, ResultsWithoutDeviceLeaveNothingToAnalyse) {
  const fs::path root = temp_dir();
  std::vector<SweepRecord> records;
  for (const std::string value : {"0.1", "0.5"}) {
    const fs::path dir = root / value;
    fs::create_directories(dir);
    const std::string path = (dir / "results.h5").string();
    const H5Id file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, "create");
    create_group(file.get(), "frames");
    records.push_back(record(value, 1, dir));
  }
  SweepSpec spec;
  spec.parameter = records[0].parameter;
  spec.out_dir = root.string();
  const SweepAnovaReport report = analyse_sweep_activity(records);
  EXPECT_TRUE(report.nothing_to_analyse);
  EXPECT_TRUE(report.runs.empty());
  const AnovaReportPaths paths = write_sweep_anova(spec, records);  // not an error
  std::ifstream md(paths.markdown);
  std::stringstream text;
  text << md.rdbuf();
  EXPECT_THAT(text.str(), HasSubstr("Nothing to analyse"));
  EXPECT_THAT(text.str(), HasSubstr("no /device group"));
  std::ifstream in(paths.json);
  EXPECT_TRUE(nlohmann::json::parse(in)["nothing_to_analyse"].get<bool>());
}

TEST(SweepAnovaTest, BadOptionsThrow) {
  SweepAnovaOptions o;
  o.alpha = 1.5;
  EXPECT_THROW(analyse_sweep_activity({}, o), std::invalid_argument);
  o.alpha = 0.05;
  o.start_time = std::nan("");
  EXPECT_THROW(analyse_sweep_activity({}, o), std::invalid_argument);
}

}  // namespace
}  // namespace spudsim
