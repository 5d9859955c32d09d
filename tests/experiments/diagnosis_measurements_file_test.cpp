// The measurements file of a gap diagnosis (experiments/diagnosis/measurements_file.h): a valid file with
// every key, and every kind of error naming the file, the line, the key path and what was expected.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "experiments/diagnosis/measurements_file.h"
#include "io/scene_error.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;

const std::string kFile = "bench/measured.yaml";

struct Failure {
  std::string message;
  int line = -1;
};

Failure failure_of(const std::string& text) {
  try {
    parse_measurements(text, kFile);
  } catch (const SceneError& e) {
    return {e.what(), e.line()};
  }
  ADD_FAILURE() << "no SceneError for:\n" << text;
  return {};
}

void expect_names(const Failure& f, int line, const std::string& key, const std::string& expectation) {
  EXPECT_THAT(f.message, HasSubstr(kFile));
  EXPECT_THAT(f.message, HasSubstr("line " + std::to_string(line) + ":"));
  EXPECT_EQ(f.line, line);
  EXPECT_THAT(f.message, HasSubstr(key));
  EXPECT_THAT(f.message, HasSubstr(expectation));
}

const std::string kHead =
    "conditions:\n"            // 1
    "  - name: speed_0.3\n"    // 2
    "    chain_speed: 0.3\n";  // 3

TEST(DiagnosisMeasurementsFileTest, ReadsEveryKey) {
  const Measurements m = parse_measurements(kHead +
                                                "    forward_speed: 0.5\n"
                                                "    fill_level: 400\n"
                                                "    lot: with_soil\n"
                                                "    runs:\n"
                                                "      - outlet: [1, 1, 0, 2, 1]\n"
                                                "        stages:\n"
                                                "          collecting: [1, 2, 1, 2, 1]\n"
                                                "          bridging: [1, 2, 1, 2, 1]\n"
                                                "          carrying: [-1, 2, 0, 2, 1]\n"
                                                "        spacings: [0.21, 0.19]\n"
                                                "        zone_velocity: {mean: 0.12, sd: 0.03}\n"
                                                "      - counts: {missing: 4, single: 155, multiple: 1}\n"
                                                "  - name: speed_0.5\n"
                                                "    chain_speed: 0.5\n"
                                                "    runs:\n"
                                                "      - outlet: [1, 1]\n",
                                            kFile);
  ASSERT_EQ(m.conditions.size(), 2u);
  const ConditionData& c = m.conditions[0];
  EXPECT_EQ(c.name, "speed_0.3");
  EXPECT_DOUBLE_EQ(c.chain_speed, 0.3);
  EXPECT_DOUBLE_EQ(*c.forward_speed, 0.5);
  EXPECT_DOUBLE_EQ(*c.fill_level, 400);
  EXPECT_EQ(c.lot, PotatoLot::with_soil);
  ASSERT_EQ(c.runs.size(), 2u);
  ASSERT_EQ(c.runs[0].passages.size(), 5u);
  EXPECT_EQ(c.runs[0].passages[3].held, (std::array<int, 4>{2, 2, 2, 2}));
  EXPECT_EQ(c.runs[0].passages[0].held, (std::array<int, 4>{1, 1, -1, 1}));
  EXPECT_EQ(c.runs[0].spacings.size(), 2u);
  EXPECT_DOUBLE_EQ(c.runs[0].zone_velocity->sd, 0.03);
  EXPECT_EQ(outlet_counts(c.runs[1]).total(), 160);
  EXPECT_FALSE(m.conditions[1].forward_speed.has_value());
  EXPECT_EQ(m.conditions[1].lot, PotatoLot::unspecified);
}

TEST(DiagnosisMeasurementsFileTest, MissingChainSpeed) {
  const Failure f = failure_of("conditions:\n  - name: a\n    runs:\n      - outlet: [1]\n");
  expect_names(f, 2, "conditions[0].chain_speed", "missing required key 'chain_speed'");
}

TEST(DiagnosisMeasurementsFileTest, NonPositiveChainSpeed) {
  const Failure f = failure_of("conditions:\n  - name: a\n    chain_speed: 0\n    runs:\n      - outlet: [1]\n");
  expect_names(f, 3, "conditions[0].chain_speed", "expected a number > 0");
}

TEST(DiagnosisMeasurementsFileTest, UnknownKey) {
  const Failure f = failure_of(kHead + "    runs:\n      - outlet: [1]\n        outlett: [1]\n");  // line 6
  expect_names(f, 6, "conditions[0].runs[0].outlett", "unknown key 'outlett'; expected outlet, stages,");
}

TEST(DiagnosisMeasurementsFileTest, RunWithoutOutletOrCounts) {
  const Failure f = failure_of(kHead + "    runs:\n      - spacings: [0.2]\n");  // line 5
  expect_names(f, 5, "conditions[0].runs[0]", "missing required key 'outlet'");
}

TEST(DiagnosisMeasurementsFileTest, NegativeOutletCount) {
  const Failure f = failure_of(kHead + "    runs:\n      - outlet: [1, -1, 1]\n");  // line 5
  expect_names(f, 5, "conditions[0].runs[0].outlet[1]", "expected seeds delivered (a count >= 0), got -1");
}

TEST(DiagnosisMeasurementsFileTest, NegativeTotal) {
  const Failure f = failure_of(kHead +
                               "    runs:\n      - counts:\n          missing: 3\n          single: -4\n"
                               "          multiple: 0\n");  // single on line 7
  expect_names(f, 7, "conditions[0].runs[0].counts.single", "expected a count >= 0, got -4");
}

TEST(DiagnosisMeasurementsFileTest, StageListOfTheWrongLength) {
  const Failure f = failure_of(kHead +
                               "    runs:\n      - outlet: [1, 1, 1]\n        stages:\n"
                               "          collecting: [1, 1]\n");  // line 7
  expect_names(f, 7, "conditions[0].runs[0].stages.collecting", "expected 3 counts (one per spoon of 'outlet'), got 2");
}

TEST(DiagnosisMeasurementsFileTest, CountThatIncreasesNamesSpoonAndStage) {
  const Failure f = failure_of(kHead +
                               "    runs:\n      - outlet: [1, 1, 1, 1]\n        stages:\n"
                               "          collecting: [1, 2, 1, 2]\n"  // line 7
                               "          carrying:\n"                 // line 8
                               "            - 1\n            - 1\n"    // lines 9, 10
                               "            - 1\n            - 3\n");  // lines 11, 12
  expect_names(f, 12, "conditions[0].runs[0].stages.carrying[3]",
               "spoon 3 holds 3 seeds after III carrying, more than the 2 after I collecting");
}

TEST(DiagnosisMeasurementsFileTest, OutletAboveTheLastStage) {
  const Failure f = failure_of(kHead +
                               "    runs:\n      - outlet: [1, 2]\n        stages:\n"
                               "          bridging: [1, 1]\n");
  expect_names(f, 5, "conditions[0].runs[0].outlet[1]",
               "spoon 1 holds 2 seeds after IV throwing, more than the 1 after II bridging");
}

TEST(DiagnosisMeasurementsFileTest, NoRuns) {
  const Failure f = failure_of(kHead + "    runs: []\n");
  expect_names(f, 4, "conditions[0].runs", "expected at least one run");
}

TEST(DiagnosisMeasurementsFileTest, NoConditions) {
  const Failure f = failure_of("conditions: []\n");
  expect_names(f, 1, "conditions", "expected at least one condition");
}

TEST(DiagnosisMeasurementsFileTest, DuplicateConditionName) {
  const Failure f = failure_of(kHead +
                               "    runs:\n      - outlet: [1]\n  - name: speed_0.3\n    chain_speed: 0.5\n"
                               "    runs:\n      - outlet: [1]\n");  // name on line 6
  expect_names(f, 6, "conditions[1].name", "duplicate condition name 'speed_0.3'");
}

TEST(DiagnosisMeasurementsFileTest, BothOutletAndCounts) {
  const Failure f =
      failure_of(kHead + "    runs:\n      - outlet: [1]\n        counts: {missing: 0, single: 1, multiple: 0}\n");
  expect_names(f, 6, "conditions[0].runs[0].counts", "give either 'outlet'");
}

TEST(DiagnosisMeasurementsFileTest, BadLot) {
  const Failure f = failure_of(kHead + "    lot: muddy\n    runs:\n      - outlet: [1]\n");
  expect_names(f, 4, "conditions[0].lot", "expected washed or with_soil, got 'muddy'");
}

TEST(DiagnosisMeasurementsFileTest, UnreadableFile) {
  try {
    read_measurements("/nonexistent/measured.yaml");
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("/nonexistent/measured.yaml"));
    EXPECT_THAT(std::string(e.what()), HasSubstr("cannot open"));
  }
}

}  // namespace
}  // namespace spudsim
