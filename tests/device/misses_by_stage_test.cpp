// misses_by_stage: each complete passage that delivered nothing is booked to the first stage whose count
// was 0, or to throwing when its carrying cell held a seed.
#include <gtest/gtest.h>

#include "device/metering_sensors.h"

namespace spudsim {
namespace {

PassageRecord passage(int collected, int bridged, int carried, int thrown, bool complete = true) {
  PassageRecord r;
  r.held[0] = collected;
  r.held[1] = bridged;
  r.held[2] = carried;
  r.held[3] = thrown;
  r.complete = complete;
  return r;
}

TEST(MissesByStage, EachMissIsBookedToTheFirstEmptyStage) {
  const std::vector<PassageRecord> passages = {
      passage(2, 1, 1, 1),         // a single: no miss
      passage(0, 0, 0, 0),         // empty out of the bed
      passage(3, 0, 0, 0),         // lost over sprocket I and the top run
      passage(2, 1, 0, 0),         // nothing in the carrying cell
      passage(2, 1, 1, 0),         // carried, not delivered: throwing
      passage(1, 1, 2, 2),         // a multiple: no miss
      passage(-1, -1, 1, 0),       // begun before a restart: its first counts were not taken
      passage(-1, 0, 0, 0),        // the same, lost at bridging
      passage(2, 1, 1, 0, false),  // not complete: not counted
  };
  const MissesByStage m = misses_by_stage(passages);
  EXPECT_EQ(m.collecting, 1);
  EXPECT_EQ(m.bridging, 2);
  EXPECT_EQ(m.carrying, 1);
  EXPECT_EQ(m.throwing, 2);
}

}  // namespace
}  // namespace spudsim
