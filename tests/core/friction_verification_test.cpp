// Friction and rolling-resistance verification (src/verify/friction_cases.cpp).
#include <gtest/gtest.h>

#include "test_support.h"
#include "verify/friction_cases.h"

namespace spudsim {
namespace {

TEST(FrictionVerification, TripodRestsBelowFrictionAngleAndSlidesAbove) { expect_all_pass(static_friction_cases()); }
TEST(FrictionVerification, RollingResistanceDeceleratesHoldsAndReleases) {
  expect_all_pass(rolling_resistance_cases());
}

TEST(FrictionVerification, SphereWithoutRollingFrictionRollsDownAnySlope) {
  // Contrast with the 4 degree rest case: the hold is the rolling resistance, not friction.
  const SlopeRecord r = sphere_on_slope(4.0, 0.0, 0.0, 0.5);
  EXPECT_GT(r.displacement, 0.05);
}

}  // namespace
}  // namespace spudsim
