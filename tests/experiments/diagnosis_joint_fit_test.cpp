// One magnitude over several conditions (experiments/diagnosis/joint_fit.h) and the held-out check of
// `spudsim diagnose` built on it: quadratic profiles combine to their precision-weighted mean with the
// summed curvature's interval; a held-out condition's gap shrinks with an effect fitted on the others.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/diagnosis/joint_fit.h"

namespace spudsim {
namespace {

// D(m) = (m - a)^2 / s^2 on 41 points of [0, 1], shifted to its minimum over the grid (as fit_magnitude's are).
MagnitudeEstimate quadratic_profile(double a, double s) {
  MagnitudeEstimate e;
  e.effect = "soil_adhesion";
  e.dispersion_df = 0;
  for (int i = 0; i <= 40; ++i) {
    const double m = i / 40.0;
    e.profile.emplace_back(m, (m - a) * (m - a) / (s * s));
  }
  return e;
}

TEST(DiagnosisJointFit, QuadraticProfilesCombineToTheirPrecisionWeightedMean) {
  const JointMagnitude j = joint_magnitude({quadratic_profile(0.40, 0.10), quadratic_profile(0.55, 0.05)});
  // Weights 1/s^2 = 100 and 400: mean (40 + 220) / 500 = 0.52; curvature 500, so the chi^2_1 interval is
  // +- sqrt(3.8415 / 500) = 0.0877. A parabola is exact for these; the ends interpolate a parabola
  // linearly over 0.025, an error below 0.025^2 x 500 / (2 x 2 x 3.84 x 500)^(1/2) ~ 2e-3.
  EXPECT_EQ(j.conditions, 2);
  EXPECT_NEAR(j.magnitude, 0.52, 1e-9);
  EXPECT_NEAR(j.critical, 3.8415, 1e-3);
  EXPECT_NEAR(j.lower, 0.52 - 0.0877, 2e-3);
  EXPECT_NEAR(j.upper, 0.52 + 0.0877, 2e-3);
  EXPECT_TRUE(j.lower_bounded);
  EXPECT_TRUE(j.upper_bounded);
  // D(0) = (0.52 - 0)^2 x 500 less the minimum: 135.2.
  EXPECT_NEAR(j.likelihood_ratio, 0.52 * 0.52 * 500, 1e-6);
  EXPECT_NEAR(j.qaic_gain, j.likelihood_ratio - 2.0, 1e-12);
}

// A condition whose magnitude direction is 4 times as dispersed as its pooled phi counts a quarter in the
// interval, and fully in the evidence (the ranking keeps phi).
TEST(DiagnosisJointFit, TheIntervalWeighsEachConditionByItsDirectionsDispersion) {
  MagnitudeEstimate dispersed = quadratic_profile(0.5, 0.1);
  dispersed.interval_dispersion = 4.0;
  const JointMagnitude j = joint_magnitude({quadratic_profile(0.5, 0.1), dispersed});
  // Interval curvature 100 + 100 / 4 = 125: +- sqrt(3.8415 / 125) = 0.1753 (0.1386 with 200).
  EXPECT_NEAR(j.magnitude, 0.5, 1e-9);
  EXPECT_NEAR(j.lower, 0.5 - 0.1753, 2e-3);
  EXPECT_NEAR(j.upper, 0.5 + 0.1753, 2e-3);
  EXPECT_NEAR(j.likelihood_ratio, 0.25 * 200, 1e-6);
}

TEST(DiagnosisJointFit, AnIntervalThatReachesZeroIsOneSided) {
  const JointMagnitude j = joint_magnitude({quadratic_profile(0.02, 0.2)});
  EXPECT_FALSE(j.lower_bounded);
  EXPECT_EQ(j.lower, 0.0);
  EXPECT_TRUE(j.upper_bounded);
  EXPECT_LT(j.likelihood_ratio, 3.84);
}

TEST(DiagnosisJointFit, BadInputIsNamed) {
  EXPECT_THROW(joint_magnitude({}), std::invalid_argument);
  MagnitudeEstimate other = quadratic_profile(0.5, 0.1);
  other.effect = "chain_vibration";
  try {
    joint_magnitude({quadratic_profile(0.5, 0.1), other});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("estimates of soil_adhesion and chain_vibration"));
  }
  MagnitudeEstimate empty;
  empty.effect = "soil_adhesion";
  EXPECT_THROW(joint_magnitude({empty}), std::invalid_argument);
}

}  // namespace
}  // namespace spudsim
