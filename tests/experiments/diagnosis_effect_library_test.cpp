// The effect library's scene overrides (experiments/diagnosis/effect_library.h): shape-mix variation
// moves the paper's 238:233:29 mix towards more irregular tubers by the stated share, and a scene it cannot
// apply to is named with what it needs.
#include "experiments/diagnosis/effect_library.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numeric>

#include "io/scene.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;

const std::string kBaseline = std::string(SPUDSIM_SOURCE_DIR) + "/scenes/paper/baseline.yaml";

std::string error_of(const std::string& effect, double m, const Scene& scene) {
  try {
    library_effect(effect).overrides(m, scene);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(DiagnosisEffectLibrary, ShapeMixAddsItsShareToTheRarestShape) {
  const Scene base = load_scene(kBaseline);
  const std::vector<std::string> overrides = library_effect("shape_mix").overrides(0.1, base);
  const Scene with = load_scene(kBaseline, overrides);
  const FillSpec& fill = with.fills.front();
  ASSERT_EQ(fill.mix_weights.size(), 3u);
  const double total = std::accumulate(fill.mix_weights.begin(), fill.mix_weights.end(), 0.0);
  // 238:233:29 of 500 -> irregular 0.058 + 0.1; round and oval keep their ratio in the remaining 0.842.
  const double kept = (1.0 - 0.058 - 0.1) / (1.0 - 0.058);
  for (std::size_t k = 0; k < 3; ++k) {
    const std::string& name = with.model.templates[std::size_t(fill.mix_templates[k])].name;
    const double share = fill.mix_weights[k] / total;
    if (name == "potato_round")
      EXPECT_NEAR(share, 0.476 * kept, 1e-12);
    else if (name == "potato_oval")
      EXPECT_NEAR(share, 0.466 * kept, 1e-12);
    else if (name == "potato_irregular")
      EXPECT_NEAR(share, 0.158, 1e-12);
    else
      ADD_FAILURE() << "unexpected template " << name;
  }
  EXPECT_THAT(error_of("shape_mix", 0.95, base),
              HasSubstr("the rarest template (potato_irregular, share 0.058) would reach a share of 1"));
}

TEST(DiagnosisEffectLibrary, ShapeMixNeedsAFillThatMixesTemplates) {
  const std::string scene = std::string(SPUDSIM_SOURCE_DIR) + "/scenes/default.yaml";  // placed potatoes, no fill
  EXPECT_THAT(error_of("shape_mix", 0.1, load_scene(scene)),
              HasSubstr(scene + ": shape_mix needs fill[0] to mix two or more templates"));
}

}  // namespace
}  // namespace spudsim
