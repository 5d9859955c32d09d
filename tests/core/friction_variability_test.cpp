// Per-potato friction variability (core/friction_variability.h), an effect of the gap diagnosis' library:
// its draws are a deterministic, truncated standard normal; a pulled sphere slides at its own factor
// times the pair's SF; the scene keys are checked and leave the state hash alone.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/friction_variability.h"
#include "experiments/calibration/slide_onset.h"
#include "io/scene.h"
#include "run/runner.h"
#include "test_support.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;

TEST(FrictionVariability, DrawsAreATruncatedStandardNormalOfIdSeedAndStream) {
  EXPECT_EQ(variability_normal(5, 1, 1), variability_normal(5, 1, 1));
  EXPECT_NE(variability_normal(5, 1, 1), variability_normal(6, 1, 1));
  EXPECT_NE(variability_normal(5, 1, 1), variability_normal(5, 2, 1));
  EXPECT_NE(variability_normal(5, 1, 1), variability_normal(5, 1, 2));
  const int n = 20000;
  double sum = 0.0, sum2 = 0.0, cross = 0.0;
  for (int i = 0; i < n; ++i) {
    const double z = variability_normal(std::uint64_t(i), 3, 1), w = variability_normal(std::uint64_t(i), 3, 2);
    ASSERT_LE(std::abs(z), 2.0);
    sum += z;
    sum2 += z * z;
    cross += z * w;
  }
  // A standard normal cut at +-2 has mean 0 and variance 1 - 4 phi(2) / (2 Phi(2) - 1) = 0.7737; the
  // standard error of the mean of 20000 is 0.0062, of the variance about 0.007: bounds of 4 of them.
  EXPECT_NEAR(sum / n, 0.0, 0.025);
  EXPECT_NEAR(sum2 / n, 0.7737, 0.03);
  EXPECT_NEAR(cross / n, 0.0, 0.025);  // the two streams are independent
}

TEST(FrictionVariability, FactorsAreOneWhenOffAndNeverNegative) {
  const std::vector<std::uint64_t> ids = {0, 1, 2, 3, 4, 5, 6, 7};
  const FrictionFactors off = friction_factors({}, ids);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    EXPECT_EQ(off.static_factor[i], 1.0);
    EXPECT_EQ(off.rolling_factor[i], 1.0);
  }
  FrictionVariability v;
  v.static_cv = 0.5;
  v.seed = 9;
  const FrictionFactors on = friction_factors(v, ids);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    EXPECT_GE(on.static_factor[i], 0.0);
    EXPECT_DOUBLE_EQ(on.static_factor[i], 1.0 + 0.5 * variability_normal(ids[i], 9, 1));
    EXPECT_EQ(on.rolling_factor[i], 1.0);
  }
}

// One sphere on a steel plate pulled at its contact (test_support.h), the pair's SF 0.4, `seed` and the
// friction variability as given.
std::string varied_scene(std::uint64_t seed, const std::string& variability) {
  return pulled_sphere_scene(
      0.4, 0.05, "at_height: 0.0", 3.0,
      ", seed: " + std::to_string(seed) + (variability.empty() ? "" : ", friction_variability: " + variability));
}

TEST(FrictionVariability, APulledSphereSlidesAtItsOwnFactorTimesThePairsFriction) {
  for (const std::uint64_t seed : {1u, 2u}) {
    const auto dir = temp_dir();
    const Scene scene = load_scene(write_file(dir, "s.yaml", varied_scene(seed, "{static_cv: 0.2}")));
    const double factor = 1.0 + 0.2 * variability_normal(0, seed, 1);
    RunOptions options;
    options.out_dir = (dir / "out").string();
    options.on_message = [](const std::string&) {};
    SlideSettings s;
    s.load = scene.model.loads.at(0);
    const SlideOnset onset = slide_onset(run_scene(scene, options).results_path, s);
    ASSERT_TRUE(onset.moved);
    // As tests/core/external_load_test.cpp: Eq 17 reads the SF plus the 1 mm bias 0.0372, within -0.006/+0.003.
    EXPECT_GT(onset.friction, 0.4 * factor + 0.0372 - 0.006) << "seed " << seed << " factor " << factor;
    EXPECT_LT(onset.friction, 0.4 * factor + 0.0372 + 0.003) << "seed " << seed << " factor " << factor;
  }
}

TEST(FrictionVariability, SceneKeysAreCheckedAndLeaveTheStateHash) {
  const SceneFailure big = scene_error_of(varied_scene(1, "{static_cv: 0.7}"));
  expect_names(big, 12, "simulation.friction_variability.static_cv", "expected a coefficient of variation in [0, 0.5]");
  const SceneFailure unknown = scene_error_of(varied_scene(1, "{sliding_cv: 0.1}"));
  EXPECT_THAT(unknown.message, HasSubstr("unknown key 'sliding_cv'"));
  const auto dir = temp_dir();
  const Scene plain = load_scene(write_file(dir, "a.yaml", varied_scene(1, "")));
  const Scene varied = load_scene(write_file(dir, "b.yaml", varied_scene(1, "{static_cv: 0.1, rolling_cv: 0.3}")));
  EXPECT_EQ(plain.state_hash, varied.state_hash);  // a filled checkpoint serves runs with and without it
  EXPECT_NE(plain.hash, varied.hash);
  EXPECT_FALSE(plain.model.friction_variability.enabled());
  EXPECT_EQ(varied.model.friction_variability.rolling_cv, 0.3);
  EXPECT_EQ(varied.model.friction_variability.seed, 1u);
}

}  // namespace
}  // namespace spudsim
