// The bench's secondary measurements (drop spacings, zone velocity) against the simulation
// (experiments/diagnosis/secondary_measures.h): Welch's and the prediction-interval t against hand
// computations, spacing indices classified at the simulated theoretical spacing, what is not tested and why,
// the false-alarm rate at alpha, and the simulated run's spacings and zone velocity read from its results file.
#include "experiments/diagnosis/secondary_measures.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <random>

#include <unistd.h>

#include "experiments/diagnosis/measurements_file.h"
#include "experiments/diagnosis/simulated_run.h"
#include "experiments/diagnosis/synthetic_bench.h"
#include "io/hdf5_handle.h"

namespace spudsim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

RunCounts zone_run(double mean) {
  RunCounts r;
  r.totals = {0, 10, 0};
  r.zone_velocity = ZoneVelocity{mean, 0.01};
  return r;
}

std::vector<RunCounts> zone_runs(const std::vector<double>& means) {
  std::vector<RunCounts> out;
  for (const double m : means) out.push_back(zone_run(m));
  return out;
}

TEST(DiagnosisSecondaryMeasures, WelchTAgainstAHandComputation) {
  // bench 1, 2, 3 (mean 2, variance 1); simulation 2, 3, 4, 5 (mean 3.5, variance 5/3):
  //   se^2 = 1/3 + (5/3)/4 = 0.75, t = -1.5 / sqrt(0.75) = -sqrt(3),
  //   df = 0.75^2 / ((1/3)^2 / 2 + (5/12)^2 / 3) = 4.959184,
  //   two-sided p = 0.144293 (the t density integrated numerically beyond sqrt(3)).
  const auto c = compare_secondary_measures(zone_runs({1, 2, 3}), zone_runs({2, 3, 4, 5}));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].quantity, "zone speed (m/s)");
  EXPECT_EQ(c[0].method, "Welch");
  EXPECT_EQ(c[0].bench_runs, 3);
  EXPECT_EQ(c[0].simulated_runs, 4);
  EXPECT_NEAR(c[0].statistic, -std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(c[0].df, 4.959184, 1e-6);
  EXPECT_NEAR(c[0].p_value, 0.144293, 1e-5);
  EXPECT_DOUBLE_EQ(c[0].p_holm, c[0].p_value);
  EXPECT_FALSE(c[0].significant);
}

TEST(DiagnosisSecondaryMeasures, OneBenchRunIsTestedAgainstThePredictionInterval) {
  // bench 4; simulation 1, 2, 3 (mean 2, s = 1): t = 2 / sqrt(1 + 1/3) = sqrt(3) on 2 df, and for 2 df the
  // two-sided p is 1 - |t| / sqrt(t^2 + 2) = 1 - sqrt(3/5) = 0.225403.
  const auto c = compare_secondary_measures(zone_runs({4}), zone_runs({1, 2, 3}));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].method, "prediction interval (one bench run)");
  EXPECT_NEAR(c[0].statistic, std::sqrt(3.0), 1e-12);
  EXPECT_EQ(c[0].df, 2.0);
  EXPECT_NEAR(c[0].p_value, 1.0 - std::sqrt(0.6), 1e-9);
}

TEST(DiagnosisSecondaryMeasures, WhatCannotBeTestedSaysWhy) {
  EXPECT_EQ(compare_secondary_measures(zone_runs({1, 2}), zone_runs({3}))[0].method,
            "not tested: fewer than 2 simulated runs have it");
  const auto flat = compare_secondary_measures(zone_runs({2}), zone_runs({3, 3, 3}));
  EXPECT_FALSE(flat[0].tested);
  EXPECT_EQ(flat[0].method, "not tested: no run-to-run spread in either group");
  // No quantity on the bench: nothing to compare.
  RunCounts plain;
  plain.totals = {1, 9, 0};
  EXPECT_TRUE(compare_secondary_measures({plain}, zone_runs({1, 2})).empty());
  // Spacings on the bench but no theoretical spacing on the simulated runs: one row says so.
  RunCounts spaced = plain;
  spaced.spacings = {0.25, 0.25, 0.5};
  const auto c = compare_secondary_measures({spaced}, {plain, plain});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].quantity, "spacing indices");
  EXPECT_THAT(c[0].method, HasSubstr("no theoretical spacing"));
}

TEST(DiagnosisSecondaryMeasures, SpacingIndicesAreClassifiedAtTheSimulatedTheoreticalSpacing) {
  // x_ref 0.25 m. Bench runs: 1 miss in 4 spacings, and 0 in 4 -> miss index 0.25 and 0 (mean 0.125).
  // Simulated runs: 1 multiple in 4, none in 4, 2 in 4 -> multiple index mean 0.25; no misses.
  auto run = [](std::vector<double> spacings, bool simulated) {
    RunCounts r;
    r.totals = {0, 10, 0};
    r.spacings = std::move(spacings);
    if (simulated) r.theoretical_spacing = 0.25;
    return r;
  };
  const std::vector<RunCounts> bench{run({0.25, 0.5, 0.25, 0.25}, false), run({0.25, 0.25, 0.26, 0.24}, false)};
  const std::vector<RunCounts> sim{run({0.1, 0.25, 0.25, 0.25}, true), run({0.25, 0.25, 0.25, 0.25}, true),
                                   run({0.1, 0.1, 0.25, 0.25}, true)};
  const auto c = compare_secondary_measures(bench, sim);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0].quantity, "miss index");
  EXPECT_DOUBLE_EQ(c[0].bench_mean, 0.125);
  EXPECT_DOUBLE_EQ(c[0].simulated_mean, 0.0);
  EXPECT_EQ(c[1].quantity, "multiple index");
  EXPECT_DOUBLE_EQ(c[1].bench_mean, 0.0);
  EXPECT_DOUBLE_EQ(c[1].simulated_mean, 0.25);
  EXPECT_EQ(c[2].quantity, "quality of feed index");
  EXPECT_DOUBLE_EQ(c[2].bench_mean, 0.875);
  EXPECT_EQ(c[3].quantity, "precision");
  // Holm over the tested quantities: each adjusted p is at least its raw p.
  for (const MeasureComparison& q : c) EXPECT_TRUE(!q.tested || q.p_holm >= q.p_value) << q.quantity;
}

TEST(DiagnosisSecondaryMeasures, FalseAlarmsStayNearAlpha) {
  // Bench 3 runs and simulation 4, both N(0.12, 0.01^2) run means: Welch's t should reject about alpha.
  std::mt19937_64 rng(11);
  std::normal_distribution<double> z(0.12, 0.01);
  const int n = 2000;
  int alarms = 0;
  for (int i = 0; i < n; ++i) {
    const auto c =
        compare_secondary_measures(zone_runs({z(rng), z(rng), z(rng)}), zone_runs({z(rng), z(rng), z(rng), z(rng)}));
    alarms += c[0].significant;
  }
  std::printf("[ measured ] Welch false alarms at 0.05, 3 vs 4 runs: %d / %d = %.3f\n", alarms, n, double(alarms) / n);
  // Welch's test is slightly conservative at these sizes; the 99 % binomial band about 0.05 for 2000 is +-0.0126.
  EXPECT_LE(double(alarms) / n, 0.05 + 0.0126);
  EXPECT_GE(double(alarms) / n, 0.03);
}

TEST(DiagnosisSecondaryMeasures, ASimulatedRunCarriesItsSpacingsAndZoneVelocity) {
  const fs::path dir = fs::temp_directory_path() / ("spudsim-secondary-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "results.h5").string();
  {
    const H5Id file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, "create " + path);
    const H5Id device = create_group(file.get(), "device");
    write_attribute(device.get(), "theoretical_spacing", 0.25);
    const H5Id passages = create_group(device.get(), "passages");
    const std::int32_t held[] = {1, 1, 1, 1, 2, 2, 1, 1};
    const std::int32_t complete[] = {1, 1};
    write_int32s(passages.get(), "held", held, {2, 4}, "-");
    write_int32s(passages.get(), "complete", complete, {2}, "-");
    const H5Id deliveries = create_group(device.get(), "deliveries");
    const double ground[] = {1.0, 0.5, 0.75};  // out of order: spacings 0.25, 0.25
    write_doubles(deliveries.get(), "ground_x", ground, {3}, "m");
    const H5Id activity = create_group(device.get(), "activity");
    // t = 0.5 (filling) and the sample with nobody in the zone are left out: mean of 0.2 and 0.4.
    const double time[] = {0.5, 1.0, 1.5, 2.0};
    const std::int32_t count[] = {5, 4, 0, 6};
    const double speed[] = {9.0, 0.2, 7.0, 0.4};
    write_doubles(activity.get(), "time", time, {4}, "s");
    write_int32s(activity.get(), "count", count, {4}, "-");
    write_doubles(activity.get(), "mean_speed", speed, {4}, "m/s");
  }
  const RunCounts run = read_simulated_run(path).run;
  EXPECT_THAT(run.spacings, ::testing::ElementsAre(0.25, 0.25));
  ASSERT_TRUE(run.theoretical_spacing.has_value());
  EXPECT_EQ(*run.theoretical_spacing, 0.25);
  ASSERT_TRUE(run.zone_velocity.has_value());
  EXPECT_NEAR(run.zone_velocity->mean, 0.3, 1e-12);
  EXPECT_NEAR(run.zone_velocity->sd, std::sqrt(0.02), 1e-12);
  // The synthetic bench file carries them and reads back.
  Measurements m;
  ConditionData c;
  c.name = "base";
  c.chain_speed = 0.6;
  c.runs = {run};
  m.conditions = {c};
  const Measurements back = parse_measurements(measurements_yaml(m, true, "note"), "bench.yaml");
  const RunCounts& r = back.conditions[0].runs[0];
  EXPECT_THAT(r.spacings, ::testing::ElementsAre(0.25, 0.25));
  ASSERT_TRUE(r.zone_velocity.has_value());
  EXPECT_NEAR(r.zone_velocity->mean, 0.3, 1e-12);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace spudsim
