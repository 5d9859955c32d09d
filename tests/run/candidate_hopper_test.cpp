// scenes/paper/candidate_hopper.yaml, the #17 candidate with hopper sides and the 30 mm end plate
// (docs/device.md, "Where the misses arose"): it loads with the current keys, its seed box has the
// hopper's plates beside the spoons' lane, and its fill puts all 310 potatoes inside the box, none
// reaching the outlet while it fills.
#include <cmath>

#include <gtest/gtest.h>

#include "io/scene.h"
#include "run/simulation.h"

namespace spudsim {
namespace {

const std::string kCandidate = std::string(SPUDSIM_SOURCE_DIR) + "/scenes/paper/candidate_hopper.yaml";

std::size_t seed_box_triangles(const Scene& scene) {
  for (const KinematicPart& p : scene.model.parts)
    if (p.name == "seed_box") return p.mesh.triangles.size();
  return 0;
}

TEST(CandidateHopper, TheSeedBoxHasHopperSidesAndTheSpoonsThe30mmPlate) {
  const Scene scene = load_scene(kCandidate);
  ASSERT_TRUE(scene.device.has_value());
  EXPECT_DOUBLE_EQ(scene.device->spec.spoons.dims.end_plate_lip, 0.030);
  const Scene flat = load_scene(kCandidate, {"device.layout.hopper_side_slope_deg=0"});
  // Two plates, each a grid over the guard's arc and one over the floor, and a closing triangle.
  const std::size_t n = 8;  // DeviceLayoutDims::cells
  EXPECT_EQ(seed_box_triangles(scene), seed_box_triangles(flat) + 2 * (2 * 3 * n * n + 2 * n * n + 1));
}

TEST(CandidateHopper, TheFillStaysInTheBox) {
  const Scene scene = load_scene(kCandidate, {"simulation.duration=0.45"});
  Simulation sim = Simulation::from_scene(scene);
  while (sim.world().time() < 0.45) sim.step();
  ASSERT_NE(sim.sensors(), nullptr);
  int outside = 0;
  for (const Vec3& x : sim.world().particles().position)
    outside += !(x.x() > -0.85 && std::abs(x.y()) < 0.17 && x.z() > 0.2 && x.z() < 1.45);
  EXPECT_EQ(sim.filled()[0], 310);
  EXPECT_EQ(outside, 0);
  EXPECT_EQ(sim.sensors()->deliveries().size(), 0u) << "potatoes reached the outlet during the fill";
}

}  // namespace
}  // namespace spudsim
