// Impact verification cases (src/verify/impact_cases.cpp): each states its analytic source, the
// contact-law conventions it uses and its tolerance; here every one must pass.
#include <gtest/gtest.h>

#include "test_support.h"
#include "verify/impact_cases.h"

namespace spudsim {
namespace {

TEST(ImpactVerification, NormalImpactMatchesHertzWithin1Percent) { expect_all_pass(normal_impact_cases()); }
TEST(ImpactVerification, RestitutionEqualsInputWithin1Percent) { expect_all_pass(restitution_cases()); }
TEST(ImpactVerification, GrossSlidingObliqueImpactMatchesWaltonWithin1Percent) {
  expect_all_pass(oblique_walton_cases());
}
TEST(ImpactVerification, ObliqueImpactMatchesLiggghtsWithin2Percent) {
  const CaseResults r = oblique_liggghts_cases();
  EXPECT_EQ(r.size(), 17u * 3u);  // 5..85 degrees in steps of 5
  expect_all_pass(r);
}

TEST(ImpactVerification, ClippingAttractiveForceRaisesLowRestitution) {
  // Documented convention effect: clipping Fn >= 0 turns e = 0.15 into about 0.29.
  ImpactSetup s;
  s.restitution = 0.15;
  s.options.clip_attractive_normal = true;
  const ImpactRecord r = simulate_wall_impact(s);
  EXPECT_NEAR(r.vn_out / -r.vn_in, 0.29, 0.02);
}

}  // namespace
}  // namespace spudsim
