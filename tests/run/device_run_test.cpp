// The metering device in motion: one seed followed through the four stages by the sensors, the device
// section's errors, and determinism of a short device run.
#include <cmath>
#include <cstring>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/device_results.h"
#include "io/scene.h"
#include "io/scene_error.h"
#include "run/simulation.h"
#include "test_support.h"

namespace spudsim {
namespace {

// The default device (metering_device.h) with the static parts built in memory would need the mesh
// files; the committed ones are used, by absolute path.
std::string device_scene(const std::string& device_extra = "", const std::string& fill = "") {
  const std::string models = std::string(SPUDSIM_SOURCE_DIR) + "/models/device/";
  return "materials: {builtin: paper_table4}\n"
         "templates:\n"
         "  potato:\n"
         "    material: potato\n"
         "    unit: mm\n"
         "    spheres: [[-24, -5.5, 0, 21], [-12, -5.5, 0, 28], [0, -5.5, 0, 31.5], [12, -5.5, 0, 28], [24, -5.5, 0, "
         "21],\n"
         "              [-24, 5.5, 0, 21], [-12, 5.5, 0, 28], [0, 5.5, 0, 31.5], [12, 5.5, 0, 28], [24, 5.5, 0, 21]]\n"
         "parts:\n"
         "  - {name: seed_box, material: steel, mesh: {file: " +
         models +
         "seed_box.obj, unit: mm}}\n"
         "  - {name: chain_rack, material: steel, mesh: {file: " +
         models +
         "chain_rack.obj, unit: mm}}\n"
         "  - {name: seed_separator, material: steel, mesh: {file: " +
         models +
         "seed_separator.obj, unit: mm}}\n"
         "  - {name: carrying_box, material: steel, mesh: {file: " +
         models +
         "carrying_box.obj, unit: mm}}\n"

         "device:\n"
         "  spoons: {material: plastic, mesh: {file: " +
         models + "spoon_assembly.obj, unit: mm}}\n" + device_extra + fill +
         "simulation: {dt: 1.11e-4, duration: 2.0, output_interval: 0.1, seed: 3}\n";
}

// A seed laid along the large spoon of assembly 2 low on the rising run rides over sprocket I, slides
// into the small spoon on the top run, drops onto the back of assembly 1 at sprocket II, rides down the
// carrying box and leaves through the outlet: the stage table must show 1, 1, 1, 1 for that passage.
TEST(DeviceRun, OneSeedPassesEveryStage) {
  const std::string path = write_file(temp_dir(), "device.yaml", device_scene());
  Scene scene = load_scene(path);
  ASSERT_TRUE(scene.device.has_value());
  const MeteringDevice& device = *scene.device;
  const Pose spoon = device.spoon_motions[2]->pose_at(0.0);
  ASSERT_LT(spoon.position.z(), 0.6);  // below the collecting count, so its passage is recorded
  ClumpInit seed;
  seed.pose.position = spoon.to_world(Vec3(0.045, 0.0, 0.08));  // over the hollow, 80 mm out
  seed.pose.orientation = spoon.orientation * Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY()));  // along it
  scene.particles.push_back(seed);
  Simulation sim = Simulation::from_scene(scene);
  while (sim.world().time() < 2.6) sim.step();
  const MeteringSensors& sensors = *sim.sensors();
  ASSERT_EQ(sensors.deliveries().size(), 1u);
  EXPECT_EQ(sim.world().particles().size(), 0u);  // the outlet removed it
  const Delivery& d = sensors.deliveries()[0];
  ASSERT_GE(d.passage, 0);
  const PassageRecord& r = sensors.passages()[d.passage];
  EXPECT_EQ(r.assembly, 2);
  EXPECT_EQ(r.held[0], 1);
  EXPECT_EQ(r.held[1], 1);
  EXPECT_EQ(r.held[2], 1);
  EXPECT_EQ(r.held[3], 1);
  // Every other passage recorded held nothing.
  for (const PassageRecord& other : sensors.passages())
    if (&other != &r) {
      EXPECT_EQ(other.held[0], 0);
    }
  // It lands behind the outlet's position in the ground frame, the machine having moved on.
  EXPECT_GT(d.landing_time, d.time);
  EXPECT_GT(d.ground_x, device.forward_speed() * d.time - 0.5);
  // Its impacts: against the spoons and boxes only (it is alone), none harder than a fall from the top
  // of the device (sprocket II at 0.86 m, 1 m taken) at the chain speed on top.
  const std::vector<ImpactTotals> impacts = sim.impacts().totals();
  ASSERT_EQ(impacts.size(), 1u);
  EXPECT_GE(impacts[0].part_impacts, 2);
  EXPECT_EQ(impacts[0].part_impacts, impacts[0].impacts);
  const double mass = sim.world().model().templates[0].mass;
  EXPECT_GT(impacts[0].max_energy, 0.0);
  EXPECT_LT(impacts[0].max_energy, mass * (9.81 * 1.0 + 0.5 * 0.6 * 0.6));

  // summary.json carries the same: one seed picked, every other counted spoon empty.
  const std::string summary = (temp_dir() / "summary.json").string();
  const ImpactReport report = sim.impacts().report();
  write_summary_json(summary, scene, sensors, RunTotals{}, &report);
  std::ifstream in(summary);
  const nlohmann::json j = nlohmann::json::parse(in);
  const int collected = j["stage_totals"]["collecting"]["passages"].get<int>();
  ASSERT_GT(collected, 1);
  EXPECT_EQ(j["stage_totals"]["collecting"]["seeds"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["missing_per_32_after_collecting"].get<double>(), 32.0 * (collected - 1) / collected);
  EXPECT_EQ(j["deliveries"].get<int>(), 1);
  EXPECT_EQ(j["strays"].get<int>(), 0);  // it was delivered from its spoon
  EXPECT_EQ(j["impacts"]["potatoes_hit"].get<int>(), 1);
  EXPECT_DOUBLE_EQ(j["impacts"]["max_energy_J"].get<double>(), impacts[0].max_energy);
  EXPECT_DOUBLE_EQ(j["impacts"]["part_energy_share"].get<double>(), 1.0);
  // 2.6 s is less than a chain lap of complete passages: no rate, the reason instead, as a warning too.
  const std::string too_few = "not enough passages: " + std::to_string(j["complete_passages"].get<int>()) +
                              " complete, fewer than one chain lap (12); D, M1 and their intervals need at least "
                              "one (run longer: simulation.duration)";
  EXPECT_LT(j["complete_passages"].get<int>(), 12);
  EXPECT_FALSE(j.contains("D"));
  EXPECT_FALSE(j.contains("D_interval"));
  EXPECT_EQ(j["rates"].get<std::string>(), too_few);
  ASSERT_EQ(j["warnings"].size(), 1u);
  EXPECT_EQ(j["warnings"][0].get<std::string>(), too_few);
}

// The same seed, the run restarted after its spoon passed the collecting count: the restarted sensors have
// no record of that passage, but the seed still rides in the spoon's carrying cell, so its delivery is
// credited to a passage that began before the sensors (kPassageBeforeSensors), not counted as a stray; no
// recorded passage gets it. Restarts of the device (the quick start's) used to report such seeds as strays.
TEST(DeviceRun, ASeedCarriedByAPassageBegunBeforeARestartIsNoStray) {
  const std::string dir = temp_dir().string();
  const std::string path = write_file(dir, "device.yaml", device_scene());
  Scene scene = load_scene(path);
  const MeteringDevice& device = *scene.device;
  const Pose spoon = device.spoon_motions[2]->pose_at(0.0);
  ClumpInit seed;
  seed.pose.position = spoon.to_world(Vec3(0.045, 0.0, 0.08));
  seed.pose.orientation = spoon.orientation * Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY()));
  scene.particles.push_back(seed);
  Simulation first = Simulation::from_scene(scene);
  while (first.world().time() < 1.2) first.step();
  ASSERT_EQ(first.sensors()->deliveries().size(), 0u);
  ASSERT_FALSE(first.sensors()->passages().empty());
  EXPECT_EQ(first.sensors()->passages()[0].held[0], 1);  // picked before the restart
  first.write_checkpoint(dir + "/mid.bin");

  Simulation second = Simulation::from_checkpoint(scene, dir + "/mid.bin");
  while (second.world().time() < 2.6) second.step();
  const MeteringSensors& sensors = *second.sensors();
  ASSERT_EQ(sensors.deliveries().size(), 1u);
  EXPECT_EQ(sensors.deliveries()[0].passage, kPassageBeforeSensors);
  for (const PassageRecord& r : sensors.passages()) EXPECT_LE(r.held[3], 0);
  const std::string summary = dir + "/summary.json";
  write_summary_json(summary, scene, sensors, RunTotals{}, nullptr);
  std::ifstream in(summary);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["strays"].get<int>(), 0);
  EXPECT_EQ(j["deliveries_before_sensors"].get<int>(), 1);
  // Every complete passage that delivered nothing is booked to exactly one stage.
  int misses = 0, booked = 0;
  for (const auto& s : j["seeds_per_passage"]) misses += s.get<int>() == 0 ? 1 : 0;
  for (const char* stage : {"collecting", "bridging", "carrying", "throwing"})
    booked += j["misses_by_stage"][stage].get<int>();
  EXPECT_EQ(booked, misses);
}

// A potato at rest in the large spoon's pocket box as the spoon passes the collecting count (a bed potato
// beside an empty spoon, where the bed reaches the top of the rising run) is not picked: only potatoes that
// move with the spoon are held. With the check off (held_relative_speed 0) the same potato counts.
TEST(DeviceRun, APotatoAtRestBesideThePassingSpoonIsNotPicked) {
  for (const bool check : {true, false}) {
    const std::string extra = check ? "" : "  sensors: {held_relative_speed: 0}\n";
    const std::string text = device_scene() + "";
    std::string scene_text = text;
    scene_text.replace(scene_text.find("  spoons:"), 0, extra);
    scene_text.replace(scene_text.find("seed: 3}"), 8, "seed: 3, gravity: [0, 0, 0]}");
    Scene scene = load_scene(write_file(temp_dir(), "device_rest.yaml", scene_text));
    const MeteringDevice& device = *scene.device;
    // When assembly 2's rear joint reaches the collecting count, and where its pocket is then: 158 mm
    // out and 60 mm ahead, its 63 mm thickness along the spoon, so the spoon's 120 mm end plate passes
    // 6 mm below it and never touches it.
    double t_count = 0.0;
    while (device.spoon_motions[2]->trailing_joint_at(t_count) < scene.sensors.stages.collect) t_count += 1e-4;
    ClumpInit bed_potato;
    const Pose spoon = device.spoon_motions[2]->pose_at(t_count);
    bed_potato.pose.position = spoon.to_world(Vec3(0.06, 0.0, 0.158));
    bed_potato.pose.orientation = spoon.orientation;  // the template's thin z axis along the spoon
    ASSERT_TRUE(scene.sensors.large_pocket.contains(Vec3(0.06, 0.0, 0.158)));
    scene.particles.push_back(bed_potato);
    Simulation sim = Simulation::from_scene(scene);
    while (sim.world().time() < t_count + 0.01) sim.step();
    int picked = -1;
    for (const PassageRecord& r : sim.sensors()->passages())
      if (r.assembly == 2) picked = r.held[0];
    EXPECT_LT(sim.world().particles().velocity[0].norm(), 1e-9);  // untouched: it was at rest throughout
    EXPECT_EQ(picked, check ? 0 : 1) << (check ? "with" : "without") << " the co-moving check";
  }
}

// Inside the carrying box a seed may bounce on the back of the assembly ahead: one did at the carrying count
// of a 20 s run of scenes/paper/candidate_hopper.yaml (seed 8), so the co-moving test left it out, its
// passage read as a miss at carrying and its delivery as a stray. There is no bed in the carrying box to
// mistake for seeds, so the carrying count takes every potato in the cell, moving with the spoon or not.
// Here a potato at rest (no gravity) lies in assembly 2's cell as it passes a carrying count set just ahead.
TEST(DeviceRun, APotatoInTheCarryingCellIsCarriedWhetherOrNotItMovesWithTheSpoon) {
  const Scene probe = load_scene(write_file(temp_dir(), "device_probe.yaml", device_scene()));
  const double j0 = probe.device->spoon_motions[2]->trailing_joint_at(0.0);
  std::ostringstream stages;
  stages.precision(17);
  stages << "  sensors: {stages: {collect: " << j0 + 0.001 << ", bridge: " << j0 + 0.002 << ", carry: " << j0 + 0.004
         << ", complete: " << j0 + 1.0 << "}}\n";
  std::string text = device_scene(stages.str());
  text.replace(text.find("seed: 3}"), 8, "seed: 3, gravity: [0, 0, 0]}");
  Scene scene = load_scene(write_file(temp_dir(), "device_cell.yaml", text));
  const Pose spoon = scene.device->spoon_motions[2]->pose_at(0.0);
  const Vec3 in_cell(0.076, 0.0, 0.10);  // clear of both assemblies: thin axis along the chain
  ASSERT_TRUE(scene.sensors.carry_pocket.contains(in_cell));
  ClumpInit potato;
  potato.pose.position = spoon.to_world(in_cell);
  potato.pose.orientation = spoon.orientation * Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY()));
  scene.particles.push_back(potato);
  Simulation sim = Simulation::from_scene(scene);
  while (sim.world().time() < 0.02) sim.step();
  EXPECT_LT(sim.world().particles().velocity[0].norm(), 1e-9);  // at rest throughout: the spoon moves past it
  int carried = -1;
  for (const PassageRecord& r : sim.sensors()->passages())
    if (r.assembly == 2) carried = r.held[2];
  EXPECT_EQ(carried, 1);
}

TEST(DeviceRun, SpoonCountThatDoesNotFitTheChainNamesTheKey) {
  const SceneFailure f =
      scene_error_of(device_scene().replace(device_scene().find("spoons: {"), 9, "spoons: {count: 13, "));
  EXPECT_THAT(f.message, testing::HasSubstr("device.spoons"));
  EXPECT_THAT(f.message, testing::HasSubstr("13 spoon assemblies every 6 links need a chain of 78 links; it has 72"));
}

TEST(DeviceRun, UnknownDeviceKeyAndBadChainAreNamed) {
  const SceneFailure unknown = scene_error_of(device_scene("  chain: {sped: 0.6}\n"));
  EXPECT_THAT(unknown.message, testing::HasSubstr("device.chain"));
  EXPECT_THAT(unknown.message, testing::HasSubstr("sped"));
  const SceneFailure drive = scene_error_of(device_scene("  chain: {drive: IV}\n"));
  EXPECT_THAT(drive.message, testing::HasSubstr("device.chain"));
  EXPECT_THAT(drive.message, testing::HasSubstr("the drive sprocket 'IV' is not a sprocket"));
  const SceneFailure stages = scene_error_of(device_scene("  sensors: {stages: {collect: 1.0, bridge: 0.5}}\n"));
  EXPECT_THAT(stages.message, testing::HasSubstr("device.sensors"));
  EXPECT_THAT(stages.message, testing::HasSubstr("collect < bridge < carry < complete"));
}

TEST(DeviceRun, ChainVibrationIsReadAndChecked) {
  const Scene shaken = load_scene(
      write_file(temp_dir(), "device.yaml", device_scene("  chain: {vibration: {amplitude: 0.002, frequency: 30}}\n")));
  ASSERT_TRUE(shaken.device.has_value());
  const Scene still = load_scene(write_file(temp_dir(), "still.yaml", device_scene()));
  // At t = 1/120 s the phase is pi/2: every spoon stands 2 mm out along its normal.
  const double t = 1.0 / 120.0;
  const Pose a = shaken.device->spoon_motions[3]->pose_at(t), b = still.device->spoon_motions[3]->pose_at(t);
  EXPECT_NEAR((a.position - b.position - 0.002 * (b.orientation * Vec3::UnitZ())).norm(), 0.0, 1e-12);
  const SceneFailure big = scene_error_of(device_scene("  chain: {vibration: {amplitude: 0.02, frequency: 30}}\n"));
  EXPECT_THAT(big.message, testing::HasSubstr("device.chain.vibration.amplitude"));
  EXPECT_THAT(big.message, testing::HasSubstr("expected an amplitude in [0, 0.01] m"));
  const SceneFailure missing = scene_error_of(device_scene("  chain: {vibration: {amplitude: 0.002}}\n"));
  EXPECT_THAT(missing.message, testing::HasSubstr("missing required key 'frequency'"));
}

TEST(DeviceRun, MissingSpoonMeshIsNamed) {
  std::string text = device_scene();
  const std::string from = "spoon_assembly.obj";
  text.replace(text.find(from), from.size(), "no_such_spoon.obj");
  const SceneFailure f = scene_error_of(text);
  EXPECT_THAT(f.message, testing::HasSubstr("device.spoons.mesh.file"));
  EXPECT_THAT(f.message, testing::HasSubstr("no_such_spoon.obj"));
}

// A checkpoint of a device run whose outlet has removed clumps restores the fill counters, so the
// restarted run neither re-inserts the removed clumps nor drifts: it continues bit for bit.
TEST(DeviceRun, RestartAfterTheSinkRemovedFilledClumpsContinuesBitForBit) {
  const std::string fill =
      "fill:\n"
      "  - {template: potato, count: 30, region: {lo: [-0.6, -0.12, 0.45], hi: [-0.25, 0.12, 0.75]}, every: 0.1, "
      "until: 1.0}\n"
      // Three clumps inserted below the outlet plane: the sink removes them the next step.
      "  - {template: potato, count: 3, region: {lo: [0.3, -0.2, -0.6], hi: [0.6, 0.2, -0.4]}, every: 0.05, until: "
      "1.0}\n";
  const std::string dir = temp_dir().string();
  const std::string path = write_file(dir, "device.yaml", device_scene("", fill));
  const Scene scene = load_scene(path);
  const int steps = int(std::lround(0.5 / scene.model.dt)), half = steps / 2;
  Simulation straight = Simulation::from_scene(scene);
  for (int i = 0; i < steps; ++i) straight.step();
  EXPECT_EQ(straight.filled()[1], 3);  // inserted once, removed, never inserted again
  EXPECT_EQ(straight.sensors()->deliveries().size(), 3u);

  Simulation first = Simulation::from_scene(scene);
  for (int i = 0; i < half; ++i) first.step();
  first.write_checkpoint(dir + "/half.bin");
  Simulation second = Simulation::from_checkpoint(scene, dir + "/half.bin");
  EXPECT_EQ(second.filled(), first.filled());
  for (int i = half; i < steps; ++i) second.step();
  const ParticleState &a = straight.world().particles(), &b = second.world().particles();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(std::memcmp(a.position.data(), b.position.data(), a.size() * sizeof(Vec3)), 0);
  EXPECT_EQ(std::memcmp(a.angular_momentum.data(), b.angular_momentum.data(), a.size() * sizeof(Vec3)), 0);
}

// simulation.restart_jitter makes replicates from one checkpoint: the same seed gives the same run, another
// seed another one; without jitter a restart is exact (the test above).
TEST(DeviceRun, RestartJitterGivesSeededReplicates) {
  const std::string fill =
      "fill:\n"
      "  - {template: potato, count: 20, region: {lo: [-0.6, -0.12, 0.45], hi: [-0.25, 0.12, 0.75]}}\n";
  const std::string dir = temp_dir().string();
  const std::string path = write_file(dir, "device.yaml", device_scene("", fill));
  const Scene base = load_scene(path);
  Simulation first = Simulation::from_scene(base);
  for (int i = 0; i < 500; ++i) first.step();
  first.write_checkpoint(dir + "/filled.bin");
  auto replicate = [&](int seed) {
    const Scene scene = load_scene(path, {"simulation.restart_jitter=0.01", "simulation.seed=" + std::to_string(seed)});
    Simulation sim = Simulation::from_checkpoint(scene, dir + "/filled.bin");
    for (int i = 0; i < 200; ++i) sim.step();
    return sim.world().particles().position;
  };
  const std::vector<Vec3> a = replicate(1), b = replicate(1), c = replicate(2);
  ASSERT_GE(a.size(), 10u);  // one pass places what fits (13 here)
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)), 0);
  double differs = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) differs = std::max(differs, (a[i] - c[i]).norm());
  EXPECT_GT(differs, 1e-5);  // m: 200 steps of a 0.01 m/s kick move a clump about 0.2 mm
}

}  // namespace
}  // namespace spudsim
