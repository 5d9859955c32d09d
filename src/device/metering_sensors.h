#pragma once
// The metering device's sensors (paper Fig 1d-f, plus the stage table): read the World after each step,
// never change it, except that seeds leaving through the outlet are handed back for removal (a sink).
//
//   population activity  mean speed and angular speed of the potatoes inside a box of the seed box, sampled
//                        every sample_interval (paper Figs 11, 16)
//   potato number        seeds in each large spoon as it leaves the bed (stage I below; Figs 13, 17)
//   clearing             potatoes entering a box where cleared seeds fall back into the seed box, counted
//                        per sample interval (Figs 15, 18)
//   outlet               every seed that falls below the outlet plane: its time, state, the spoon passage
//                        it belongs to, and where it lands on the ground (the machine moving forward)
//   stage table          for every spoon passage (one assembly, one lap), the seeds it holds after
//                        I collecting (large-spoon pocket, at the top of the rising run),
//                        II bridging and clearing (small-spoon pocket, at the end of the top run),
//                        III carrying (the cell between it and the assembly ahead, mid falling run),
//                        IV throwing (seeds of that passage delivered at the outlet).
//   part loads           force and torque on every part at each sample, and the chain's drive torque
//                        (power the spoons give the potatoes / drive sprocket rate).
// A stage's count is taken when the assembly's rear joint passes a chain coordinate (StageCoordinates).
// Passages whose collecting count fell before the run (or restart) began are not recorded.
#include <cstdint>
#include <vector>

#include "core/world.h"
#include "device/metering_device.h"

namespace spudsim {

struct Box3 {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();  // m
  bool contains(const Vec3& p) const { return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all(); }
};

// Chain coordinates (m, chain_path.h) where an assembly's rear joint triggers each stage count; they must
// increase along the lap: collect < bridge < carry < complete <= collect + chain length.
struct StageCoordinates {
  double collect = 0.0;   // top of the rising run (the spoon has left the bed)
  double bridge = 0.0;    // end of the top run (extra seeds have fallen back)
  double carry = 0.0;     // middle of the falling run
  double complete = 0.0;  // past the outlet: the passage's deliveries are all in
};

struct SensorSpec {
  StageCoordinates stages;
  // Pockets in the assembly's link frame (x travel, z outward): a potato whose centre of mass is inside
  // is held. carry_pocket spans the gap to the assembly ahead, where a seed rides on its back.
  Box3 large_pocket, small_pocket, carry_pocket;
  // A potato counts as held only if it also moves with the assembly: its speed relative to the spoon's
  // material point at its centre is below this (m/s). Where the bed reaches the top of the rising run, the
  // pocket box also holds bed potatoes at rest while the spoon passes them at the chain speed; counting
  // those made an empty spoon read 1 or 2 "picked" seeds that then "vanished" in bridging (a traced
  // baseline passage, docs/device.md). Half the paper's chain speed; <= 0 turns the check off. It applies
  // to the collecting and bridging counts; the carrying count, inside the carrying box, takes every
  // potato in its cell (2026-12-25: a seed bouncing there at the count had become a stray).
  double held_relative_speed = 0.3;
  Box3 activity_zone;  // world, m
  // World box inside the settled bed: mass of the potatoes whose centre is inside / its volume, each
  // sample (bulk density; paper 631.88 kg/m^3). Counting by centres is unbiased for a box many potatoes
  // wide; this one is about 5 x 3 x 3 potatoes.
  Box3 bulk_density_zone;
  Box3 clearing_zone;            // world, m
  Box3 bounds;                   // world, m: a potato leaving it (other than through the outlet) is removed as lost
  double outlet_z = 0.0;         // m: a potato whose centre falls below this plane has left the device
  double ground_z = 0.0;         // m: the ground, for landing positions
  double sample_interval = 0.2;  // s, of the activity, clearing and load series (paper: ~99 samples in 20 s)
};

// Whether a potato at `position` with `velocity` moves with the spoon whose motion is `twist`, to within
// spec.held_relative_speed (always, when that is 0): the test that a pocket's potato is held.
bool moves_with_spoon(const SensorSpec& spec, const Twist& twist, const Vec3& position, const Vec3& velocity);

// Sensible defaults for the default layout (device_geometry.h): stage coordinates at the ends of the top
// run and so on, pockets from the spoon dimensions, zones from the seed box.
SensorSpec default_sensor_spec(const MeteringDevice& device, const DeviceLayoutDims& layout);

struct PassageRecord {
  int assembly = 0;
  std::int64_t lap = 0;            // laps of the chain since t = 0 (may be negative for a chain phase)
  double collect_time = 0.0;       // s
  int held[4] = {-1, -1, -1, -1};  // seeds after stages I..IV; -1: not (yet) counted
  bool complete = false;           // stage IV is final
};

// Where the misses arose. For each complete passage that delivered no seed: the first of stages I-III
// whose count was 0 (the spoon came out of the bed empty, lost its seed over sprocket I and the top run,
// or had none in its carrying cell), or throwing when the carrying cell held a seed that did not reach the
// outlet with this passage (it rode on round sprocket III, or landed in another passage's count). A count
// not taken (-1, a passage begun before a restart) passes the miss on to the next stage.
struct MissesByStage {
  int collecting = 0, bridging = 0, carrying = 0, throwing = 0;
};
MissesByStage misses_by_stage(const std::vector<PassageRecord>& passages);

// Delivery::passage of a seed carried in the cell of a passage that began before the sensors did (its
// spoon was past the collecting count at t = 0 or at a restart, so the passage has no record): it came in
// a spoon, so it is no stray, but no passage's count includes it.
constexpr int kPassageBeforeSensors = -2;

struct Delivery {
  std::uint64_t id = 0;
  // Index into passages(); -1: not seen in any carrying cell (a stray); kPassageBeforeSensors: carried by a
  // passage that began before the sensors.
  int passage = -1;
  double time = 0.0;                                      // s, when it crossed the outlet plane
  Vec3 position = Vec3::Zero(), velocity = Vec3::Zero();  // at the crossing, machine frame
  double landing_time = 0.0;                              // s, when it reaches the ground (ballistic from the crossing)
  double ground_x = 0.0;                                  // m, where, along the row in the ground's frame
};

struct ActivitySample {
  double time = 0.0;
  int count = 0;
  double mean_speed = 0.0, mean_angular_speed = 0.0;  // m/s, rad/s
  double bulk_density = 0.0;                          // kg/m^3, in bulk_density_zone
};
struct ClearingSample {
  double time = 0.0;
  int entries = 0;
};  // entries since the previous sample
struct LoadSample {
  double time = 0.0;
  std::vector<Vec3> force, torque;  // N, N m: per part (Model::parts order), torque about its position
  double drive_torque = 0.0;        // N m on the drive sprocket
  double drive_power = 0.0;         // W the spoons give the potatoes
};

class MeteringSensors {
 public:
  MeteringSensors(const MeteringDevice& device, const SensorSpec& spec, const World& world);

  // Reads the world after a step. Returns the clumps to remove (delivered or lost), in index order.
  std::vector<int> observe(const World& world);

  const std::vector<PassageRecord>& passages() const { return passages_; }
  const std::vector<Delivery>& deliveries() const { return deliveries_; }
  const std::vector<ActivitySample>& activity() const { return activity_; }
  const std::vector<ClearingSample>& clearing() const { return clearing_; }
  const std::vector<LoadSample>& loads() const { return loads_; }
  int lost() const { return lost_; }
  const SensorSpec& spec() const { return spec_; }
  const MeteringDevice& device() const { return device_; }

  // Seeds delivered per complete passage, in passage order: the input of the metering indices.
  std::vector<int> delivered_per_passage() const;

 private:
  void check_stages(const World& world, double previous, double now);
  // Potatoes whose centre is in `pocket` (the assembly's link frame) and, with co_moving_only, that move
  // with it (SensorSpec::held_relative_speed); their ids are appended to `ids` when given. The carrying
  // count takes them all: at its point, mid falling run inside the carrying box, there is no bed to
  // mistake for seeds, and a seed bouncing on the back of the assembly ahead is still carried.
  int count_in(const World& world, int assembly, const Box3& pocket, std::vector<std::uint64_t>* ids,
               bool co_moving_only = true) const;
  // Books `ids` as carried by `passage` (an index, or kPassageBeforeSensors) for their deliveries.
  void mark_carried(const std::vector<std::uint64_t>& ids, int passage);
  void sample(const World& world);

  MeteringDevice device_;
  SensorSpec spec_;
  double previous_time_ = 0.0;
  double next_sample_ = 0.0;
  std::vector<PassageRecord> passages_;
  std::vector<std::vector<int>> passage_of_lap_;  // [assembly] -> lap offset -> passage (-1: none)
  std::int64_t first_lap_ = 0;
  std::vector<std::int64_t> start_lap_;  // [assembly] -> the lap whose collecting count it passed before the sensors
  std::vector<int> carried_by_;          // id -> passage whose carrying cell held it (-1, kPassageBeforeSensors)
  std::vector<char> in_clearing_;        // id -> inside the clearing zone at the last step
  int clearing_entries_ = 0;
  std::vector<Delivery> deliveries_;
  std::vector<ActivitySample> activity_;
  std::vector<ClearingSample> clearing_;
  std::vector<LoadSample> loads_;
  int lost_ = 0;
};

}  // namespace spudsim
