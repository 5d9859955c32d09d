// Gap diagnosis data (experiments/diagnosis/stage_data.h): outlet categories, span tables with their caps,
// the consistency checks, and the stand-in model's rates and correlation (stand_in_model.h).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "experiments/diagnosis/quasi_multinomial.h"
#include "experiments/diagnosis/stage_data.h"
#include "experiments/diagnosis/stand_in_model.h"
#include "stats/statistics.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;

RunCounts run_of(const std::vector<std::array<int, 4>>& rows) {
  RunCounts r;
  for (const auto& h : rows) r.passages.push_back(PassageCounts{h});
  return r;
}

TEST(DiagnosisStageDataTest, OutletCountsAndRates) {
  const RunCounts r = run_of({{1, 1, 1, 1}, {2, 2, 2, 2}, {3, 1, 1, 0}, {5, 4, 3, 3}, {0, 0, 0, 0}});
  const OutletCounts c = outlet_counts(r);
  EXPECT_EQ(c.missing, 2);
  EXPECT_EQ(c.single, 1);
  EXPECT_EQ(c.multiple, 2);
  const OutletRates rates = outlet_rates(c);
  EXPECT_DOUBLE_EQ(rates.missing, 0.4);
  EXPECT_DOUBLE_EQ(rates.single, 0.2);
  RunCounts totals;
  totals.totals = {4, 155, 1};
  EXPECT_EQ(outlet_counts(totals).total(), 160);
}

TEST(DiagnosisStageDataTest, SpanTablesCapTheCounts) {
  const RunCounts r = run_of({{1, 1, 1, 1}, {2, 2, 2, 2}, {3, 1, 1, 0}, {5, 4, 3, 3}, {2, 1, -1, 1}});
  const CountTable first = span_table(r, kStart, 0);
  ASSERT_EQ(first.rows, 1);
  ASSERT_EQ(first.cols, 4);
  EXPECT_EQ(first(0, 1), 1);
  EXPECT_EQ(first(0, 2), 2);
  EXPECT_EQ(first(0, 3), 2);  // 3 and 5 are both "3+"
  const CountTable bridge = span_table(r, 0, 1);
  EXPECT_EQ(bridge(3, 1), 1);  // 3 -> 1
  EXPECT_EQ(bridge(3, 3), 1);  // 5 -> 4 is 3+ -> 3+
  EXPECT_EQ(bridge(2, 1), 1);
  const CountTable carry = span_table(r, 1, 2);
  EXPECT_EQ(carry.total(), 4);  // the -1 passage is skipped
  const CountTable outlet = span_table(r, 2, 3);
  ASSERT_EQ(outlet.cols, 3);
  EXPECT_EQ(outlet(3, 2), 1);  // 3+ -> 2+ (multiple)
  EXPECT_EQ(outlet(1, 0), 1);
  EXPECT_TRUE(span_cell_possible(1, 2, 2, 1));
  EXPECT_FALSE(span_cell_possible(1, 2, 1, 2));
  EXPECT_TRUE(span_cell_possible(kStart, 0, 0, 3));
  EXPECT_EQ(span_name(0, 3), "II bridging - IV throwing");
}

TEST(DiagnosisStageDataTest, ChecksNameThePassageAndStage) {
  EXPECT_EQ(check_run(run_of({{2, 1, 1, 1}})), "");
  EXPECT_THAT(check_run(run_of({{1, 1, 1, 1}, {1, 2, 1, 1}})),
              HasSubstr("passage 1: II bridging holds 2 seeds, more than the 1 after I collecting"));
  EXPECT_THAT(check_run(run_of({{2, -1, 2, 3}})),
              HasSubstr("IV throwing holds 3 seeds, more than the 2 after III carrying"));
  EXPECT_THAT(check_run(run_of({{-2, 1, 1, 1}})), HasSubstr("negative"));
  const std::vector<RunCounts> runs = {run_of({{2, -1, 1, 1}}), run_of({{2, 1, 1, 1}})};
  EXPECT_EQ(observed_stages(runs), (std::vector<int>{0, 2, 3}));
}

TEST(DiagnosisStageDataTest, StandInIsDeterministicConsistentAndOverdispersed) {
  const StandInParams p;
  const auto a = simulate_stand_in_runs(p, {}, 20, 300, 7);
  const auto b = simulate_stand_in_runs(p, {}, 20, 300, 7);
  ASSERT_EQ(a.size(), 20u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(check_run(a[i]), "");
    for (std::size_t j = 0; j < a[i].passages.size(); ++j) ASSERT_EQ(a[i].passages[j].held, b[i].passages[j].held);
  }
  const OutletRates r = outlet_rates(sum_outlet_counts(a));
  // Rates like the paper's simulation (D 98.17 %, M1 1.83 %): M1 near 2 %, multiples under 3 %.
  EXPECT_GT(r.missing, 0.012);
  EXPECT_LT(r.missing, 0.035);
  EXPECT_LT(r.multiple, 0.03);
  EXPECT_GT(r.single, 0.94);
  // Correlated spoons: the between-run dispersion of the stage I table is well above 1 (6000 spoons, 57 df:
  // a phi of 1 would exceed 1.45 with probability < 0.1 %).
  std::vector<CountTable> t;
  for (const RunCounts& run : a) t.push_back(span_table(run, kStart, 0));
  EXPECT_GT(between_run_dispersion(t).phi(), 1.45);
  // Each effect moves its own stage: soil adhesion raises the multiples after II, not the stage I table.
  const auto soil = simulate_stand_in_runs(p, {{StandInEffect::soil_adhesion, 0.5}}, 20, 300, 7);
  EXPECT_EQ(span_table(soil[3], kStart, 0).n, span_table(a[3], kStart, 0).n);
  EXPECT_GT(outlet_rates(sum_outlet_counts(soil)).multiple, 2.0 * r.multiple);
}

TEST(DiagnosisStageDataTest, ChiSquareFunctions) {
  EXPECT_NEAR(chi_square_survival(3.841458820694124, 1.0), 0.05, 1e-12);
  EXPECT_NEAR(chi_square_survival(5.991464547107979, 2.0), 0.05, 1e-12);
  EXPECT_NEAR(chi_square_survival(30.0, 7.0), 9.4959725081e-5, 1e-14);  // Simpson's rule on the density
  EXPECT_NEAR(noncentral_chi_square_survival(3.841458820694124, 1.0, 0.0), 0.05, 1e-12);
  // (z_0.975 + z_0.8)^2 = 7.8489: a 1-df chi^2 test at 0.05 has power 0.8 at this noncentrality.
  EXPECT_NEAR(noncentrality_for_power(3.841458820694124, 1.0, 0.8), 7.848879, 1e-4);
  // The 2-df value from Cohen's tables (lambda = 9.64 for alpha 0.05, power 0.8).
  EXPECT_NEAR(noncentrality_for_power(5.991464547107979, 2.0, 0.8), 9.635, 0.01);
  // Noncentral F: lambda = 0 is the central F; as df2 grows it tends to the chi^2 (d1 F -> chi^2_d1).
  EXPECT_NEAR(noncentral_f_survival(f_critical(0.05, 2, 16), 2, 16, 0.0), 0.05, 1e-12);
  EXPECT_NEAR(noncentral_f_survival(5.991464547107979 / 2, 2, 1e6, 9.635),
              noncentral_chi_square_survival(5.991464547107979, 2, 9.635), 1e-4);
  EXPECT_GT(noncentrality_for_power(f_critical(0.05, 2, 16), 2, 0.8, 16), 9.635 * 1.1);  // estimating phi costs power
}

CountTable one_row(std::vector<double> counts) {
  CountTable t(1, int(counts.size()));
  for (std::size_t c = 0; c < counts.size(); ++c) t(0, int(c)) = counts[c];
  return t;
}

TEST(DiagnosisStageDataTest, RaoScottSpreadOfTheDesignEffects) {
  // Two categories: one design effect, no spread.
  EXPECT_EQ(rao_scott_spread({one_row({10, 90}), one_row({20, 80})}, {one_row({15, 85}), one_row({30, 70})}), 0.0);
  // Three categories, the bench's runs alike and the simulation's differing along one contrast only
  // (residuals (-5, 5, 0) and (5, -5, 0) about their pooled 55 : 45 : 100): the between-run covariance has
  // rank 1, so the design effects are (delta, 0) and a^2 = delta^2 / (2 (delta / 2)^2) - 1 = 1, whatever delta.
  EXPECT_NEAR(rao_scott_spread({one_row({50, 50, 100}), one_row({50, 50, 100})},
                               {one_row({50, 50, 100}), one_row({60, 40, 100})}),
              1.0, 1e-12);
  // No group with two runs: nothing to estimate.
  EXPECT_EQ(rao_scott_spread({one_row({50, 50, 100})}, {one_row({60, 40, 100})}), 0.0);
  // The second order widens the F test's df: the same statistic, p from (df1, df2) / (1 + a^2).
  const QuasiTest first = quasi_test(12.0, 2, 1.5, 10), second = quasi_test(12.0, 2, 1.5, 10, 1.0);
  EXPECT_EQ(second.statistic, first.statistic);
  EXPECT_DOUBLE_EQ(second.df1_effective, 1.0);
  EXPECT_DOUBLE_EQ(second.df2_effective, 5.0);
  EXPECT_NEAR(second.p_value, f_survival(4.0, 1.0, 5.0), 1e-14);
  EXPECT_GT(second.p_value, first.p_value);
}

TEST(DiagnosisStageDataTest, TheStageISpanTestKeepsItsSizeWithUnequalOverdispersion) {
  // The stand-in's collecting table: empty spoons follow the run's bed and are far more overdispersed than
  // singles (a^2 about 0.8). Over 2000 base-model datasets (bench 4 x 250, simulation 8 x 250) the
  // first-order test alarmed 0.090 of the time at 0.05 and the second order 0.051 (the first 600 alone: 0.068,
  // so all 2000 are run, 0.5 s). Bound: the upper end of the 99 % binomial band about 0.05 (0.0626).
  const StandInParams p;
  const int n = 2000;
  int alarms = 0;
  double spread = 0.0;
  for (int i = 0; i < n; ++i) {
    const SpanTestResult s = test_span(simulate_stand_in_runs(p, {}, 4, 250, 500000 + i),
                                       simulate_stand_in_runs(p, {}, 8, 250, 300000 + i), kStart, 0, 1.0);
    alarms += s.p_value < 0.05;
    spread += s.spread / n;
  }
  std::printf("[ measured ] stage I span alone, base model: false alarms %d / %d = %.3f, mean a^2 %.2f\n", alarms, n,
              double(alarms) / n, spread);
  EXPECT_LE(double(alarms) / n, 0.05 + 2.576 * std::sqrt(0.05 * 0.95 / n));
  EXPECT_GT(spread, 0.5);
}

}  // namespace
}  // namespace spudsim
