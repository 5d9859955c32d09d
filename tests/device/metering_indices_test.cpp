// Metering indices (device/metering_indices.h): paper Eqs 20-21 on hand-made runs, the replicate-run
// t interval, the pooled Wilson interval, and the moving-block bootstrap.
#include "device/metering_indices.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace spudsim {
namespace {

// A run of `spoons` passages with the given numbers of misses and multiples (2 seeds) first, then singles.
std::vector<int> make_run(int spoons, int misses, int multiples) {
  std::vector<int> run(std::size_t(spoons), 1);
  for (int i = 0; i < misses; ++i) run[std::size_t(i)] = 0;
  for (int i = 0; i < multiples; ++i) run[std::size_t(misses + i)] = 2;
  return run;
}

TEST(MeteringIndicesTest, RatesOfOneRun) {
  // passages:    1  1  0  2  1  3  1  0  1  1  -> n = 10, n1 = 6 singles, n2 = 2 misses, 2 multiples
  const RunRates r = run_rates({1, 1, 0, 2, 1, 3, 1, 0, 1, 1});
  EXPECT_EQ(r.counts.spoons, 10);
  EXPECT_EQ(r.counts.singles, 6);
  EXPECT_EQ(r.counts.misses, 2);
  EXPECT_EQ(r.counts.multiples, 2);
  EXPECT_DOUBLE_EQ(r.single_rate, 60.0);    // D = 6 / 10 x 100 (Eq 20)
  EXPECT_DOUBLE_EQ(r.missing_rate, 20.0);   // M1 = 2 / 10 x 100 (Eq 21)
  EXPECT_DOUBLE_EQ(r.multiple_rate, 20.0);  // 100 - 60 - 20
  EXPECT_NEAR(r.single_rate + r.missing_rate + r.multiple_rate, 100.0, 1e-12);
}

TEST(MeteringIndicesTest, RejectsBadRuns) {
  EXPECT_THROW(run_rates({}), std::invalid_argument);
  EXPECT_THROW(run_rates({1, -1}), std::invalid_argument);
  EXPECT_THROW(summarize_runs({}), std::invalid_argument);
  EXPECT_THROW(summarize_runs({{1, 1}, {}}), std::invalid_argument);
  EXPECT_THROW(summarize_runs({{1, 1}}, 1.0), std::invalid_argument);
}

TEST(MeteringIndicesTest, ReplicateRunInterval) {
  // Three runs of 20 passages:
  //   run 1: 18 singles, 1 miss, 1 multiple -> D 90, M1  5, multiple 5
  //   run 2: 16 singles, 3 misses, 1 multiple -> D 80, M1 15, multiple 5
  //   run 3: 17 singles, 2 misses, 1 multiple -> D 85, M1 10, multiple 5
  // D: mean 85, sd sqrt((25 + 25 + 0) / 2) = 5, half width t_(0.975, 2) 5 / sqrt 3 = 4.302653 x 2.886751
  //    = 12.420689 -> [72.579311, 97.420689]. M1: mean 10, sd 5, the same half width. Multiple: sd 0.
  const ReplicateSummary s = summarize_runs({make_run(20, 1, 1), make_run(20, 3, 1), make_run(20, 2, 1)});
  EXPECT_EQ(s.runs, 3);
  EXPECT_TRUE(s.replicate_interval_defined);
  EXPECT_TRUE(s.note.empty());
  ASSERT_EQ(s.per_run.size(), 3u);
  EXPECT_DOUBLE_EQ(s.per_run[1].single_rate, 80.0);
  EXPECT_NEAR(s.single.mean, 85.0, 1e-12);
  EXPECT_NEAR(s.single.sd, 5.0, 1e-12);
  ASSERT_TRUE(s.single.replicate_interval.has_value());
  EXPECT_NEAR(s.single.replicate_interval->lower, 85.0 - 12.420688558751655, 1e-9);
  EXPECT_NEAR(s.single.replicate_interval->upper, 85.0 + 12.420688558751655, 1e-9);
  EXPECT_NEAR(s.missing.mean, 10.0, 1e-12);
  ASSERT_TRUE(s.missing.replicate_interval.has_value());
  EXPECT_NEAR(s.missing.replicate_interval->lower, 10.0 - 12.420688558751655, 1e-9);
  EXPECT_NEAR(s.multiple.mean, 5.0, 1e-12);
  EXPECT_NEAR(s.multiple.sd, 0.0, 1e-12);
  ASSERT_TRUE(s.multiple.replicate_interval.has_value());
  EXPECT_NEAR(s.multiple.replicate_interval->upper, 5.0, 1e-12);
  // Pooled: 51 singles of 60 spoons = 85 %; Wilson (independent spoons), mpmath: [73.885411, 91.902559].
  EXPECT_EQ(s.pooled.spoons, 60);
  EXPECT_EQ(s.pooled.singles, 51);
  EXPECT_NEAR(s.single.pooled_rate, 85.0, 1e-12);
  EXPECT_NEAR(s.single.pooled_wilson_independent_spoons.lower, 73.88541093022145, 1e-9);
  EXPECT_NEAR(s.single.pooled_wilson_independent_spoons.upper, 91.90255941983226, 1e-9);
}

TEST(MeteringIndicesTest, WilsonIntervalByHand) {
  // 90 singles of 100 independent spoons, z = 1.959964, z^2/n = 0.0384146:
  //   centre = (0.9 + 0.0192073) / 1.0384146 = 0.885202
  //   half   = 1.959964 sqrt(0.9 x 0.1 / 100 + 0.0384146 / 400) / 1.0384146 = 0.059568
  //   -> [82.5634, 94.4771] %
  const ReplicateSummary s = summarize_runs({make_run(100, 4, 6)});
  EXPECT_NEAR(s.single.pooled_rate, 90.0, 1e-12);
  EXPECT_NEAR(s.single.pooled_wilson_independent_spoons.lower, 82.5634, 5e-5);
  EXPECT_NEAR(s.single.pooled_wilson_independent_spoons.upper, 94.4771, 5e-5);
  EXPECT_NEAR(s.single.pooled_wilson_independent_spoons.lower, 82.56343384950865, 1e-9);  // mpmath
  // A 99 % interval is wider.
  const ReplicateSummary wide = summarize_runs({make_run(100, 4, 6)}, 0.99);
  EXPECT_LT(wide.single.pooled_wilson_independent_spoons.lower, s.single.pooled_wilson_independent_spoons.lower);
}

TEST(MeteringIndicesTest, OneRunHasNoReplicateInterval) {
  const ReplicateSummary s = summarize_runs({make_run(32, 1, 2)});
  EXPECT_EQ(s.runs, 1);
  EXPECT_FALSE(s.replicate_interval_defined);
  EXPECT_FALSE(s.single.replicate_interval.has_value());
  EXPECT_FALSE(s.missing.replicate_interval.has_value());
  EXPECT_FALSE(s.multiple.replicate_interval.has_value());
  EXPECT_TRUE(std::isnan(s.single.sd));
  EXPECT_NE(s.note.find("one run"), std::string::npos) << s.note;
  EXPECT_NEAR(s.single.mean, 100.0 * 29.0 / 32.0, 1e-12);
}

TEST(MeteringIndicesTest, MeanOverRunsWeighsRunsEqually) {
  // Run 1: 10 singles (D 100); run 2: 15 singles of 30 (D 50). Mean over runs 75; pooled 25 / 40 = 62.5.
  const ReplicateSummary s = summarize_runs({make_run(10, 0, 0), make_run(30, 15, 0)});
  EXPECT_NEAR(s.single.mean, 75.0, 1e-12);
  EXPECT_NEAR(s.single.pooled_rate, 62.5, 1e-12);
}

// A run whose misses come in bursts of 10 passages (a correlated run): 400 passages, 4 bursts.
std::vector<int> bursty_run() {
  std::vector<int> run(400, 1);
  for (int burst : {30, 130, 250, 330})
    for (int i = 0; i < 10; ++i) run[std::size_t(burst + i)] = 0;
  run[77] = 2;
  run[201] = 3;
  return run;
}

TEST(MeteringIndicesTest, BlockBootstrapIsReproducibleBySeed) {
  const std::vector<int> run = bursty_run();
  BlockBootstrapOptions o;
  o.block_length = 20;
  o.resamples = 1000;
  o.seed = 42;
  const BlockBootstrapResult a = block_bootstrap_interval(run, o);
  const BlockBootstrapResult b = block_bootstrap_interval(run, o);
  EXPECT_EQ(a.single.lower, b.single.lower);  // bit-identical
  EXPECT_EQ(a.single.upper, b.single.upper);
  EXPECT_EQ(a.missing.lower, b.missing.lower);
  EXPECT_EQ(a.missing.upper, b.missing.upper);
  EXPECT_EQ(a.multiple.upper, b.multiple.upper);
  o.seed = 43;
  const BlockBootstrapResult c = block_bootstrap_interval(run, o);
  EXPECT_TRUE(a.single.lower != c.single.lower || a.single.upper != c.single.upper ||
              a.missing.lower != c.missing.lower || a.missing.upper != c.missing.upper);
  // The estimate is the run's own rates: D = 358 / 400 = 89.5 %, M1 = 40 / 400 = 10 %.
  EXPECT_NEAR(a.estimate.single_rate, 89.5, 1e-12);
  EXPECT_NEAR(a.estimate.missing_rate, 10.0, 1e-12);
  EXPECT_LT(a.single.lower, 89.5);
  EXPECT_GT(a.single.upper, 89.5);
  EXPECT_EQ(a.block_length, 20);
  EXPECT_EQ(a.resamples, 1000);
  EXPECT_EQ(a.seed, 42u);
}

TEST(MeteringIndicesTest, BlockBootstrapLimits) {
  const std::vector<int> run = bursty_run();
  // One block of the whole run: every replicate is the run itself.
  BlockBootstrapOptions whole;
  whole.block_length = int(run.size());
  whole.resamples = 50;
  const BlockBootstrapResult w = block_bootstrap_interval(run, whole);
  EXPECT_DOUBLE_EQ(w.single.lower, 89.5);
  EXPECT_DOUBLE_EQ(w.single.upper, 89.5);
  // A run of singles only: [100, 100].
  BlockBootstrapOptions o;
  o.block_length = 5;
  o.resamples = 200;
  const BlockBootstrapResult all = block_bootstrap_interval(std::vector<int>(60, 1), o);
  EXPECT_EQ(all.single.lower, 100.0);
  EXPECT_EQ(all.single.upper, 100.0);
  EXPECT_EQ(all.missing.upper, 0.0);
  // Bad options.
  o.block_length = 0;
  EXPECT_THROW(block_bootstrap_interval(run, o), std::invalid_argument);
  o.block_length = 401;
  EXPECT_THROW(block_bootstrap_interval(run, o), std::invalid_argument);
  o.block_length = 10;
  o.resamples = 0;
  EXPECT_THROW(block_bootstrap_interval(run, o), std::invalid_argument);
  o.resamples = 10;
  o.confidence = 0.0;
  EXPECT_THROW(block_bootstrap_interval(run, o), std::invalid_argument);
  EXPECT_THROW(block_bootstrap_interval({}, BlockBootstrapOptions{}), std::invalid_argument);
}

TEST(MeteringIndicesTest, BlockBootstrapWidensForCorrelatedSpoons) {
  // Independent spoons, p = 0.9, n = 2000: block length 1 reproduces the binomial interval,
  // half width about 1.96 sqrt(0.9 x 0.1 / 2000) = 1.31 %.
  std::mt19937_64 rng(7);
  std::vector<int> iid(2000);
  for (int& s : iid) s = (rng() % 10 == 0) ? 0 : 1;
  const double d = run_rates(iid).single_rate;
  const double binomial_half = 1.959964 * std::sqrt(d / 100.0 * (1.0 - d / 100.0) / 2000.0) * 100.0;
  BlockBootstrapOptions o;
  o.block_length = 1;
  o.resamples = 4000;
  const BlockBootstrapResult b = block_bootstrap_interval(iid, o);
  EXPECT_NEAR(0.5 * (b.single.upper - b.single.lower), binomial_half, 0.15 * binomial_half);
  // Misses in bursts of 10: blocks of 40 see the bursts, single passages do not; the interval widens.
  const std::vector<int> run = bursty_run();
  o.block_length = 1;
  const BlockBootstrapResult short_blocks = block_bootstrap_interval(run, o);
  o.block_length = 40;
  const BlockBootstrapResult long_blocks = block_bootstrap_interval(run, o);
  EXPECT_GT(long_blocks.missing.upper - long_blocks.missing.lower,
            1.5 * (short_blocks.missing.upper - short_blocks.missing.lower));
}

}  // namespace
}  // namespace spudsim
