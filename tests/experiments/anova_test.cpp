// One-way ANOVA (experiments/anova.h): a hand-computed table, unequal groups, the paper's Table 6 row,
// and the errors.
#include "experiments/anova.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace spudsim {
namespace {

TEST(AnovaTest, HandComputedTable) {
  // Groups {2,4,6}, {5,7,9}, {8,10,12}: means 4, 7, 10; grand mean 7; N = 9, k = 3.
  //   SS_between = 3 (4-7)^2 + 3 (7-7)^2 + 3 (10-7)^2 = 27 + 0 + 27 = 54,  df 2, MS 27
  //   SS_within  = (4+0+4) + (4+0+4) + (4+0+4) = 24,                        df 6, MS 4
  //   SS_total   = 25+9+1 + 4+0+4 + 1+9+25 = 78,                            df 8
  //   F = 27 / 4 = 6.75;  eta^2 = 54 / 78 = 0.692308
  //   with d1 = 2: p = (d2 / (d2 + 2F))^(d2/2) = (6 / 19.5)^3 = 0.0291306,
  //                F crit = (d2/2) (alpha^(-2/d2) - 1) = 3 (0.05^(-1/3) - 1) = 5.143253
  const OneWayAnova a = one_way_anova({{2, 4, 6}, {5, 7, 9}, {8, 10, 12}});
  EXPECT_NEAR(a.between.ss, 54.0, 1e-12);
  EXPECT_EQ(a.between.df, 2);
  EXPECT_NEAR(a.between.ms, 27.0, 1e-12);
  EXPECT_NEAR(a.within.ss, 24.0, 1e-12);
  EXPECT_EQ(a.within.df, 6);
  EXPECT_NEAR(a.within.ms, 4.0, 1e-12);
  EXPECT_NEAR(a.total.ss, 78.0, 1e-12);
  EXPECT_EQ(a.total.df, 8);
  EXPECT_NEAR(a.f, 6.75, 1e-12);
  EXPECT_NEAR(a.p_value, std::pow(6.0 / 19.5, 3.0), 1e-14);
  EXPECT_NEAR(a.p_value, 0.0291306, 5e-8);
  EXPECT_NEAR(a.f_crit, 5.143253, 5e-7);
  EXPECT_EQ(a.alpha, 0.05);
  EXPECT_TRUE(a.significant);
  EXPECT_NEAR(a.eta_squared, 54.0 / 78.0, 1e-14);
  // At alpha = 0.01 the same data are not significant.
  const OneWayAnova strict = one_way_anova({{2, 4, 6}, {5, 7, 9}, {8, 10, 12}}, 0.01);
  EXPECT_FALSE(strict.significant);
  EXPECT_GT(strict.f_crit, a.f);
}

TEST(AnovaTest, UnequalGroupsAndTwoGroupsIsAtTest) {
  // {1,3}: mean 2; {2,4,6,8}: mean 5; grand mean 24/6 = 4.
  //   SS_between = 2 (2-4)^2 + 4 (5-4)^2 = 12, df 1;  SS_within = (1+1) + (9+1+1+9) = 22, df 4
  //   F = 12 / 5.5 = 2.181818 = t^2 of the pooled two-sample t test; p = P(|t_4| > sqrt F) = 0.213706
  const OneWayAnova a = one_way_anova({{1, 3}, {2, 4, 6, 8}});
  EXPECT_NEAR(a.between.ss, 12.0, 1e-12);
  EXPECT_NEAR(a.within.ss, 22.0, 1e-12);
  EXPECT_NEAR(a.total.ss, 34.0, 1e-12);
  EXPECT_EQ(a.between.df, 1);
  EXPECT_EQ(a.within.df, 4);
  EXPECT_NEAR(a.f, 12.0 / 5.5, 1e-12);
  EXPECT_NEAR(a.p_value, 0.21370636293028805, 1e-13);  // mpmath
  EXPECT_NEAR(a.f_crit, 7.708647422176791, 1e-11);     // = t_(0.975, 4)^2
  EXPECT_FALSE(a.significant);
  EXPECT_NEAR(a.eta_squared, 12.0 / 34.0, 1e-14);
}

TEST(AnovaTest, PaperTable6RollingFrictionAngularVelocity) {
  const OneWayAnova a = anova_table(35.28917, 2, 52.38676, 294);
  EXPECT_NEAR(a.between.ms, 17.64458, 5e-6);
  EXPECT_NEAR(a.within.ms, 0.178186, 5e-7);
  EXPECT_NEAR(a.total.ss, 87.67592, 2e-5);  // printed 87.67592, from the unrounded rows (sum here 87.67593)
  EXPECT_EQ(a.total.df, 296);
  EXPECT_NEAR(a.f, 99.02326, 5e-6);
  EXPECT_NEAR(std::log10(a.p_value), std::log10(1.32e-33), 0.002);
  EXPECT_NEAR(a.f_crit, 3.026466, 5e-7);
  EXPECT_TRUE(a.significant);
  EXPECT_NEAR(a.eta_squared, 35.28917 / 87.67593, 1e-6);
}

TEST(AnovaTest, DegenerateSpreads) {
  // No spread within groups: F infinite, p 0. No spread at all: F and p undefined, never significant.
  const OneWayAnova separated = one_way_anova({{1, 1}, {2, 2}});
  EXPECT_TRUE(std::isinf(separated.f));
  EXPECT_EQ(separated.p_value, 0.0);
  EXPECT_EQ(separated.eta_squared, 1.0);
  const OneWayAnova flat = one_way_anova({{3, 3}, {3, 3, 3}});
  EXPECT_TRUE(std::isnan(flat.f));
  EXPECT_TRUE(std::isnan(flat.p_value));
  EXPECT_TRUE(std::isnan(flat.eta_squared));
  EXPECT_FALSE(flat.significant);
}

TEST(AnovaTest, RejectsBadGroups) {
  EXPECT_THROW(one_way_anova({}), std::invalid_argument);
  EXPECT_THROW(one_way_anova({{1, 2, 3}}), std::invalid_argument);           // fewer than 2 groups
  EXPECT_THROW(one_way_anova({{1, 2}, {}, {3, 4}}), std::invalid_argument);  // an empty group
  EXPECT_THROW(one_way_anova({{1}, {2}}), std::invalid_argument);            // no df within groups
  EXPECT_THROW(one_way_anova({{1, 2}, {3, std::nan("")}}), std::invalid_argument);
  EXPECT_THROW(one_way_anova({{1, 2}, {3, 4}}, 1.0), std::invalid_argument);
  EXPECT_THROW(anova_table(1.0, 0, 2.0, 10), std::invalid_argument);
  EXPECT_THROW(anova_table(-1.0, 2, 2.0, 10), std::invalid_argument);
  try {
    one_way_anova({{1, 2}, {}, {3, 4}});
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("group 1 has no samples"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace spudsim
