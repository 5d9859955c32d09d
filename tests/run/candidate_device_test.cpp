// The #17 candidate devices. scenes/paper/candidate_leaning_run.yaml (docs/device.md, "Screening, second
// round"): it loads with the current keys, builds its parts, and its fill puts all 310 potatoes over the
// 35 deg floor and inside the box. At that slope a box-shaped fill region without fill.over_parts put
// about 50 under the floor, which fell out of the machine within 0.2 s as strays.
// scenes/paper/candidate_hopper.yaml ("Where the misses arose"): the same with hopper sides and the 30 mm
// end plate; its seed box has the hopper's plates and its fill stays in the box too.
#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "io/scene.h"
#include "run/simulation.h"

namespace spudsim {
namespace {

const std::string kCandidate = std::string(SPUDSIM_SOURCE_DIR) + "/scenes/paper/candidate_leaning_run.yaml";
const std::string kHopper = std::string(SPUDSIM_SOURCE_DIR) + "/scenes/paper/candidate_hopper.yaml";

void expect_fill_stays_in_the_box(const std::vector<std::string>& overrides, bool expect_all_in,
                                  const std::string& path = kCandidate) {
  std::vector<std::string> all = overrides;
  all.push_back("simulation.duration=0.45");
  const Scene scene = load_scene(path, all);
  Simulation sim = Simulation::from_scene(scene);
  while (sim.world().time() < 0.45) sim.step();
  ASSERT_NE(sim.sensors(), nullptr);
  int outside = 0;
  for (const Vec3& x : sim.world().particles().position)
    outside += !(x.x() > -0.85 && std::abs(x.y()) < 0.17 && x.z() > 0.25 && x.z() < 1.45);
  const int lost = int(sim.sensors()->deliveries().size());
  if (expect_all_in) {
    EXPECT_EQ(sim.filled()[0], 310);
    EXPECT_EQ(outside, 0);
    EXPECT_EQ(lost, 0) << "potatoes reached the outlet during the fill";
  } else {
    EXPECT_GT(outside + lost, 20) << "without over_parts the region's part under the floor fills too";
  }
}

TEST(CandidateDevice, TheFillStaysOverTheFloorAndInTheBox) { expect_fill_stays_in_the_box({}, true); }

TEST(CandidateDevice, WithoutOverPartsTheFillFallsUnderTheFloor) {
  expect_fill_stays_in_the_box({"fill[0].over_parts=false"}, false);
}

const TriangleMesh& part_mesh(const Scene& scene, const std::string& name) {
  for (const KinematicPart& p : scene.model.parts)
    if (p.name == name) return p.mesh;
  throw std::runtime_error("no part " + name);
}

std::size_t seed_box_triangles(const Scene& scene) { return part_mesh(scene, "seed_box").triangles.size(); }

TEST(CandidateHopper, TheSeedBoxHasHopperSidesAndTheSpoonsThe30mmPlate) {
  const Scene scene = load_scene(kHopper);
  ASSERT_TRUE(scene.device.has_value());
  EXPECT_DOUBLE_EQ(scene.device->spec.spoons.dims.end_plate_lip, 0.030);
  const Scene flat = load_scene(kHopper, {"device.layout.hopper_side_slope_deg=0"});
  // Two plates, each a grid over the guard's arc and one over the floor, and a closing triangle.
  const std::size_t n = 8;  // DeviceLayoutDims::cells
  EXPECT_EQ(seed_box_triangles(scene), seed_box_triangles(flat) + 2 * (2 * 3 * n * n + 2 * n * n + 1));
}

// Sprocket I of 30 teeth (the closing cell over it) and decks rising at 45 deg beside the carrying box's
// mouth (docs/device.md, "The closing cell over sprocket I").
TEST(CandidateHopper, SprocketIHas30TeethAndTheCarryingBoxALeadIn) {
  const Scene scene = load_scene(kHopper);
  ASSERT_TRUE(scene.device.has_value());
  const auto& sprockets = scene.device->path->sprockets();
  ASSERT_EQ(sprockets.size(), 3u);
  EXPECT_EQ(sprockets[1].name, "I");
  EXPECT_EQ(sprockets[1].teeth, 30);
  EXPECT_EQ(sprockets[2].teeth, 24);
  // The decks and the plates that close the slot under their rear edges (docs/device.md): two plates of
  // (cells + 1)^2 vertices more than with flat decks.
  const Scene flat = load_scene(kHopper, {"device.layout.carrying_lead_in_deg=0"});
  const std::size_t n = 8;  // DeviceLayoutDims::cells
  EXPECT_EQ(part_mesh(scene, "carrying_box").vertices.size(),
            part_mesh(flat, "carrying_box").vertices.size() + 2 * (n + 1) * (n + 1));
}

TEST(CandidateHopper, TheFillStaysInTheBox) { expect_fill_stays_in_the_box({}, true, kHopper); }

}  // namespace
}  // namespace spudsim
