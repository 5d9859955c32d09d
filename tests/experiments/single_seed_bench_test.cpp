// The single-seed bench (experiments/calibration/single_seed_bench.h) on the shipped devices: the
// baseline carries every lone seed to the outlet; the #17 candidate, whose rising run leans 34 deg back,
// keeps a lone seed with its 60 mm end plate (99 of 100, docs/device.md) and flings it off round
// sprocket I with the baseline's 30 mm plate (1 of 100 kept). Twelve spoons each: with a retention near
// 0.99 (or 0.01), 11 or more (3 or fewer) of 12 fail with a chance under 1 %.
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "experiments/calibration/single_seed_bench.h"
#include "test_support.h"

namespace spudsim {
namespace {

const std::string kPaper = std::string(SPUDSIM_SOURCE_DIR) + "/scenes/paper/";

SingleSeedBenchResult bench(const std::string& scene, const std::vector<std::string>& overrides = {}) {
  SingleSeedBenchOptions o;
  o.spoons = 12;
  return run_single_seed_bench(load_scene(kPaper + scene, overrides), o);
}

TEST(SingleSeedBench, TheBaselineDeliversEveryLoneSeed) {
  const SingleSeedBenchResult r = bench("baseline.yaml");
  EXPECT_TRUE(r.blow_up.empty()) << r.blow_up;
  EXPECT_EQ(r.seeds, 12);
  ASSERT_GE(r.passages, 10);  // the last seeds' passages may end with the run
  EXPECT_GE(r.single, r.passages - 1);
  EXPECT_EQ(r.multiple, 0);          // one seed a spoon: a passage cannot deliver two
  EXPECT_EQ(r.held[0], r.passages);  // every seed was on its spoon at the collecting count
}

TEST(SingleSeedBench, TheLeaningRunFlingsALoneSeedOverAShortEndPlateRoundSprocketI) {
  const SingleSeedBenchResult r = bench("candidate_leaning_run.yaml", {"device.spoons.dimensions.end_plate_lip=0.03"});
  ASSERT_GE(r.passages, 10);
  EXPECT_LE(r.single, 3);
  EXPECT_GE(r.held[0], r.passages - 1);  // held at the collecting count, lost after it
  int near_sprocket_i = 0;
  for (const auto& [where, n] : r.lost_where)
    if (where.rfind("round I ", 0) == 0 || where.rfind("run I-II 0.", 0) == 0) near_sprocket_i += n;
  EXPECT_GE(near_sprocket_i, r.seeds - r.delivered - 1) << "lost elsewhere than round sprocket I";
}

TEST(SingleSeedBench, TheCandidatesTallerEndPlateKeepsTheSeed) {
  const SingleSeedBenchResult r = bench("candidate_leaning_run.yaml");
  ASSERT_GE(r.passages, 10);
  EXPECT_GE(r.single, r.passages - 1);
}

TEST(SingleSeedBench, ASceneWithoutADeviceIsRefusedByName) {
  const std::string path = write_file(temp_dir(), "box.yaml",
                                      "materials: {builtin: paper_table4}\n"
                                      "templates: {ball: {material: potato, spheres: [[0, 0, 0, 0.03]]}}\n"
                                      "simulation: {dt: 1.0e-5, duration: 0.01, output_interval: 0.01}\n");
  try {
    run_single_seed_bench(load_scene(path), {});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("box.yaml: the single-seed bench needs a device: section"));
  }
}

TEST(SingleSeedBench, WhereOnChainNamesTheSprocketOrTheRun) {
  const Scene scene = load_scene(kPaper + "baseline.yaml");
  const ChainPath& path = *scene.device->path;
  EXPECT_EQ(where_on_chain(path, path.wrap_start("I")), "round I 0 deg");
  EXPECT_EQ(where_on_chain(path, path.wrap_start("I") + path.wrap_length("I") + 0.10), "run I-II 0.10 m");
  const double rising = path.wrap_start("I") - 0.05;
  EXPECT_THAT(where_on_chain(path, rising), testing::StartsWith("run III-I "));
  EXPECT_EQ(where_on_chain(path, rising + path.length()), where_on_chain(path, rising));  // modulo the loop
}

}  // namespace
}  // namespace spudsim
