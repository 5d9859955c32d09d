// Spacing indices (device/spacing_indices.h, ISO 7256-1 / Kachman & Smith 1995) on synthetic rows.
#include "device/spacing_indices.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace spudsim {
namespace {

// x_ref = 0.25 m: positions in multiples of 1/8 m are exact in binary, so spacings land exactly on the
// class boundaries where a test needs them to.
constexpr double kRef = 0.25;

TEST(SpacingIndicesTest, PerfectlySpacedRow) {
  // Ten seeds 0.25 m apart, given out of order: every spacing is exactly x_ref.
  const SpacingIndices s = spacing_indices({1.0, 0.0, 2.25, 0.5, 0.25, 1.75, 1.25, 0.75, 2.0, 1.5}, kRef);
  EXPECT_EQ(s.seeds, 10);
  EXPECT_EQ(s.spacings, 9);
  EXPECT_EQ(s.miss_index, 0.0);
  EXPECT_EQ(s.multiple_index, 0.0);
  EXPECT_EQ(s.quality_of_feed, 1.0);
  EXPECT_EQ(s.precision, 0.0);
  EXPECT_EQ(s.mean_single_spacing, kRef);
}

TEST(SpacingIndicesTest, RowWithAMissingSeedAndADouble) {
  // Seeds every 0.25 m from 0 to 2 m, the one at 0.75 m missing and a second seed at 1.30 m beside 1.25:
  //   positions 0, 0.25, 0.5, 1.0, 1.25, 1.30, 1.5, 1.75, 2.0 -> 8 spacings
  //   0.25, 0.25, 0.50 (> 1.5 x_ref = 0.375: miss), 0.25, 0.05 (<= 0.5 x_ref = 0.125: multiple), 0.20,
  //   0.25, 0.25
  //   D = 1/8, M = 1/8, A = 6/8
  //   singles 0.25 x 5 and 0.20: mean 1.45 / 6 = 0.241667; deviations +1/120 (x5), -1/24;
  //   s^2 = (5/14400 + 25/14400) / 5 = 1/2400, s = 0.0204124, C = s / 0.25 = 1/sqrt(150) = 0.0816497
  const SpacingIndices s = spacing_indices({0.0, 0.25, 0.5, 1.0, 1.25, 1.30, 1.5, 1.75, 2.0}, kRef);
  EXPECT_EQ(s.spacings, 8);
  EXPECT_EQ(s.miss_spacings, 1);
  EXPECT_EQ(s.multiple_spacings, 1);
  EXPECT_EQ(s.single_spacings, 6);
  EXPECT_DOUBLE_EQ(s.miss_index, 0.125);
  EXPECT_DOUBLE_EQ(s.multiple_index, 0.125);
  EXPECT_DOUBLE_EQ(s.quality_of_feed, 0.75);
  EXPECT_NEAR(s.quality_of_feed, 1.0 - s.miss_index - s.multiple_index, 1e-15);
  EXPECT_NEAR(s.mean_single_spacing, 1.45 / 6.0, 1e-12);
  EXPECT_NEAR(s.precision, 1.0 / std::sqrt(150.0), 1e-12);
}

TEST(SpacingIndicesTest, BoundariesFollowKachmanAndSmith) {
  // A spacing of exactly 0.5 x_ref is a multiple; exactly 1.5 x_ref is still a single.
  //   positions 0, 0.125, 0.5, 0.75 -> spacings 0.125 (multiple), 0.375 (single), 0.25 (single)
  //   singles 0.375, 0.25: mean 0.3125, s = 0.125 / sqrt 2 = 0.0883883, C = 0.353553
  const SpacingIndices s = spacing_indices({0.0, 0.125, 0.5, 0.75}, kRef);
  EXPECT_EQ(s.multiple_spacings, 1);
  EXPECT_EQ(s.miss_spacings, 0);
  EXPECT_EQ(s.single_spacings, 2);
  EXPECT_NEAR(s.precision, 0.125 / std::sqrt(2.0) / kRef, 1e-14);
  // Just above 1.5 x_ref is a miss.
  const SpacingIndices m = spacing_indices({0.0, 0.376}, kRef);
  EXPECT_EQ(m.miss_index, 1.0);
  EXPECT_EQ(m.quality_of_feed, 0.0);
}

TEST(SpacingIndicesTest, PrecisionUndefinedWithFewerThanTwoSingles) {
  const SpacingIndices one = spacing_indices({0.0, 0.25}, kRef);
  EXPECT_EQ(one.quality_of_feed, 1.0);
  EXPECT_EQ(one.mean_single_spacing, 0.25);
  EXPECT_TRUE(std::isnan(one.precision));
  const SpacingIndices none = spacing_indices({0.0, 0.01, 1.0}, kRef);  // a multiple and a miss
  EXPECT_EQ(none.single_spacings, 0);
  EXPECT_TRUE(std::isnan(none.mean_single_spacing));
  EXPECT_TRUE(std::isnan(none.precision));
}

TEST(SpacingIndicesTest, RejectsBadInput) {
  EXPECT_THROW(spacing_indices({}, kRef), std::invalid_argument);
  EXPECT_THROW(spacing_indices({1.0}, kRef), std::invalid_argument);
  EXPECT_THROW(spacing_indices({0.0, 0.25}, 0.0), std::invalid_argument);
  EXPECT_THROW(spacing_indices({0.0, 0.25}, -0.25), std::invalid_argument);
  EXPECT_THROW(spacing_indices({0.0, std::nan("")}, kRef), std::invalid_argument);
  try {
    spacing_indices({1.0}, kRef);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at least 2"), std::string::npos) << e.what();
  }
}

TEST(SpacingIndicesTest, FromSpacingsAsABenchMeasuresThem) {
  // The row of RowWithAMissingSeedAndADouble given as its 8 spacings (in row order): the same indices.
  const SpacingIndices s = spacing_indices_of_spacings({0.25, 0.25, 0.5, 0.25, 0.05, 0.20, 0.25, 0.25}, kRef);
  EXPECT_EQ(s.seeds, 9);
  EXPECT_EQ(s.spacings, 8);
  EXPECT_EQ(s.miss_spacings, 1);
  EXPECT_EQ(s.multiple_spacings, 1);
  EXPECT_DOUBLE_EQ(s.quality_of_feed, 0.75);
  EXPECT_NEAR(s.precision, 1.0 / std::sqrt(150.0), 1e-12);
  // Two seeds landing together: a spacing of 0 is a multiple, not an error.
  EXPECT_EQ(spacing_indices_of_spacings({0.0, 0.25}, kRef).multiple_spacings, 1);
  EXPECT_THROW(spacing_indices_of_spacings({}, kRef), std::invalid_argument);
  EXPECT_THROW(spacing_indices_of_spacings({0.25}, std::nan("")), std::invalid_argument);
  try {
    spacing_indices_of_spacings({0.25, -0.1}, kRef);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("spacing 1 must be finite and >= 0 m, got -0.1"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace spudsim
