// `device.build_parts`: the static parts of the metering device built from `device.layout` at load, so one
// scene file (and --set) describes a device variant; and the warning when layout keys would change nothing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>

#include "io/mesh_loader.h"
#include "io/scene.h"
#include "io/scene_error.h"
#include "test_support.h"

namespace spudsim {
namespace {

using ::testing::HasSubstr;

// The paper's baseline without its four mesh-file static parts, its relative paths made absolute.
std::string baseline_without_static_parts() {
  std::string text = file_text(std::string(SPUDSIM_SOURCE_DIR) + "/scenes/paper/baseline.yaml");
  for (const char* part : {"seed_box", "chain_rack", "seed_separator", "carrying_box"})
    text = std::regex_replace(text, std::regex("  - \\{name: " + std::string(part) + ",[^\n]*\n"), "");
  text = std::regex_replace(text, std::regex("\nparts:\n"), "\n");
  return std::regex_replace(text, std::regex("\\.\\./\\.\\./models/"), std::string(SPUDSIM_SOURCE_DIR) + "/models/");
}

const KinematicPart& part_named(const Scene& s, const std::string& name) {
  for (const KinematicPart& p : s.model.parts)
    if (p.name == name) return p;
  throw std::runtime_error("no part " + name);
}

// The lowest z of the rear wall's vertices between the side walls (0.30 m apart, which reach lower):
// where the floor meets the rear wall.
double rear_floor_height(const TriangleMesh& box, double box_rear) {
  double z = 1e9;
  for (const Vec3& v : box.vertices)
    if (std::abs(v.x() - box_rear) < 1e-9 && std::abs(v.y()) < 0.15 - 1e-6) z = std::min(z, v.z());
  return z;
}

const std::vector<std::string> kBuildAll = {
    "device.build_parts={material: steel, parts: [seed_box, chain_rack, seed_separator, carrying_box]}"};

TEST(SceneBuiltParts, AtTheDefaultsTheBuiltPartsAreTheGeneratedMeshes) {
  const std::string path = write_file(temp_dir(), "device.yaml", baseline_without_static_parts());
  const Scene built = load_scene(path, kBuildAll);
  const Scene shipped = load_scene(std::string(SPUDSIM_SOURCE_DIR) + "/scenes/paper/baseline.yaml");
  for (const char* name : {"seed_box", "chain_rack", "seed_separator", "carrying_box"}) {
    SCOPED_TRACE(name);
    const TriangleMesh& a = part_named(built, name).mesh;
    const TriangleMesh& b = part_named(shipped, name).mesh;
    EXPECT_EQ(a.triangles.size(), b.triangles.size());
    const Bounds ba = bounding_box(a), bb = bounding_box(b);
    // The OBJ files hold mm with 4 decimals and assimp reads floats: 1e-6 m.
    EXPECT_LT((ba.lo - bb.lo).norm(), 1e-6);
    EXPECT_LT((ba.hi - bb.hi).norm(), 1e-6);
  }
  EXPECT_TRUE(built.warnings.empty());
}

TEST(SceneBuiltParts, TheLayoutKeysMoveTheBuiltGeometry) {
  const std::string path = write_file(temp_dir(), "device.yaml", baseline_without_static_parts());
  std::vector<std::string> steep = kBuildAll;
  steep.push_back("device.layout={floor_slope_deg: 35, box_rear: -0.70}");
  const Scene at_15 = load_scene(path, kBuildAll);
  const Scene at_35 = load_scene(path, steep);
  const double z15 = rear_floor_height(part_named(at_15, "seed_box").mesh, -0.85);
  const double z35 = rear_floor_height(part_named(at_35, "seed_box").mesh, -0.70);
  // The floor rises towards the rear wall: at 35 deg over a shorter box it meets the wall higher than at
  // 15 deg over the full length (by some 0.2 m: tan 35 x 0.7 m against tan 15 x 0.85 m, less the guard).
  EXPECT_GT(z35 - z15, 0.15) << z15 << " " << z35;
  EXPECT_LT(z35 - z15, 0.35) << z15 << " " << z35;
}

// close_outlet_sides: two plates beside the carrying box's width, from the guard's front edge forward,
// below sprocket III's centre; the spoons' lane (the carrying box's width) stays open.
TEST(SceneBuiltParts, ClosingTheOutletSidesAddsTwoPlatesBesideTheLane) {
  const std::string path = write_file(temp_dir(), "device.yaml", baseline_without_static_parts());
  std::vector<std::string> closed = kBuildAll;
  closed.push_back("device.layout={close_outlet_sides: true}");
  const Scene open = load_scene(path, kBuildAll);
  const TriangleMesh& open_box = part_named(open, "seed_box").mesh;
  const Scene s = load_scene(path, closed);
  const TriangleMesh& closed_box = part_named(s, "seed_box").mesh;
  const int cells = DeviceLayoutDims{}.cells;
  ASSERT_EQ(closed_box.triangles.size(), open_box.triangles.size() + std::size_t(4 * cells * cells));
  const double c3_z = s.device->path->sprockets()[0].centre.y();
  for (std::size_t v = open_box.vertices.size(); v < closed_box.vertices.size(); ++v) {
    const Vec3& p = closed_box.vertices[v];
    EXPECT_GE(std::abs(p.y()), 0.5 * DeviceLayoutDims{}.carrying_width - 1e-12);
    EXPECT_LT(p.z(), c3_z);
    EXPECT_GT(p.x(), 0.0);  // ahead of sprocket III: the guard's front edge and beyond
  }
  try {
    load_scene(path, {kBuildAll[0], "device.layout={close_outlet_sides: true, outlet_side_slope_deg: 85}"});
    FAIL() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_THAT(e.what(), HasSubstr("device.layout.outlet_side_slope_deg"));
  }
}

// The scoop rack's cheeks are read from device.spoons.dimensions when the spoons are built (no mesh file).
TEST(SceneBuiltParts, ScoopRackCheeksAreReadWithTheirRanges) {
  std::string text = baseline_without_static_parts();
  text = std::regex_replace(text, std::regex("    mesh: \\{file: [^\n]*spoon_assembly.obj[^\n]*\n"),
                            "    dimensions: {rack_cheek_reach: 0.03, rack_cheek_gap: 0.012}\n");
  const std::string path = write_file(temp_dir(), "device.yaml", text);
  const Scene s = load_scene(path, kBuildAll);
  EXPECT_DOUBLE_EQ(s.device->spec.spoons.dims.rack_cheek_reach, 0.03);
  EXPECT_DOUBLE_EQ(bounding_box(part_named(s, "spoon_00").mesh).hi.y(), 0.0295 + 0.012);
  try {
    load_scene(path, {kBuildAll[0], "device.spoons.dimensions.rack_cheek_reach=0.6"});
    FAIL() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_THAT(e.what(), HasSubstr("device.spoons.dimensions.rack_cheek_reach"));
  }
}

// Height of the highest triangle of `mesh` straight below (x, y) and under z_max; -1e9 if none.
double surface_below(const TriangleMesh& mesh, double x, double y, double z_max) {
  double best = -1e9;
  for (const auto& t : mesh.triangles) {
    const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const Vec3 e1 = b - a, e2 = c - a;
    const double det = e1.x() * e2.y() - e1.y() * e2.x();
    if (std::abs(det) < 1e-14) continue;
    const double u = ((x - a.x()) * e2.y() - (y - a.y()) * e2.x()) / det;
    const double v = (e1.x() * (y - a.y()) - e1.y() * (x - a.x())) / det;
    if (u < 0 || v < 0 || u + v > 1) continue;
    const double z = a.z() + u * e1.z() + v * e2.z();
    if (z < z_max) best = std::max(best, z);
  }
  return best;
}

// Whether the segment a-b crosses a triangle of `mesh` (Moller-Trumbore).
bool segment_hits(const TriangleMesh& mesh, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  for (const auto& t : mesh.triangles) {
    const Vec3 &p0 = mesh.vertices[t[0]], e1 = mesh.vertices[t[1]] - p0, e2 = mesh.vertices[t[2]] - p0;
    const Vec3 h = d.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-14) continue;
    const Vec3 s = a - p0;
    const double u = s.dot(h) / det;
    const Vec3 q = s.cross(e1);
    const double v = d.dot(q) / det, w = e2.dot(q) / det;
    if (u >= 0 && v >= 0 && u + v <= 1 && w >= 0 && w <= 1) return true;
  }
  return false;
}

// The hopper sides: two plates rising outward from the lane's edges over the floor and the guard, so a
// potato beside the spoons' lane rests on a slope towards it, not on a flat floor. The lane itself keeps
// the floor's height.
TEST(SceneBuiltParts, HopperSidesRiseFromTheLaneToTheSideWalls) {
  const std::string path = write_file(temp_dir(), "device.yaml", baseline_without_static_parts());
  std::vector<std::string> hopper = kBuildAll;
  hopper.push_back("device.layout={hopper_side_slope_deg: 40, hopper_lane_width: 0.11}");
  const Scene flat_box = load_scene(path, kBuildAll);
  const TriangleMesh& flat = part_named(flat_box, "seed_box").mesh;
  const Scene s = load_scene(path, hopper);
  const TriangleMesh& box = part_named(s, "seed_box").mesh;
  const double x = -0.5, top = 2.0;  // over the floor, halfway to the rear wall
  const double floor = surface_below(flat, x, 0.0, top);
  EXPECT_NEAR(surface_below(box, x, 0.0, top), floor, 1e-9);   // the lane is the floor
  EXPECT_NEAR(surface_below(box, x, 0.05, top), floor, 1e-9);  // inside the 0.11 m lane
  for (double y : {0.08, 0.12, -0.14}) {                       // over the plates
    SCOPED_TRACE(y);
    EXPECT_NEAR(surface_below(box, x, y, top) - floor, (std::abs(y) - 0.055) * std::tan(40.0 * M_PI / 180.0), 1e-9);
  }
  // Under sprocket III, on the guard, the same rise beside the lane.
  const double c3_x = s.device->path->sprockets()[0].centre.x();
  const double guard = surface_below(flat, c3_x, 0.0, 0.15);
  EXPECT_NEAR(surface_below(box, c3_x, 0.12, 0.5) - guard, 0.065 * std::tan(40.0 * M_PI / 180.0), 2e-3);
  for (const char* bad : {"device.layout={hopper_side_slope_deg: 80}",
                          "device.layout={hopper_side_slope_deg: 30, hopper_lane_width: 0.4}"}) {
    SCOPED_TRACE(bad);
    try {
      load_scene(path, {kBuildAll[0], bad});
      FAIL() << "no SceneError";
    } catch (const SceneError& e) {
      EXPECT_THAT(e.what(), HasSubstr("hopper"));
    }
  }
}

// The scene's keys reach the built racks: a top rack as wide as top_rack_width, guides whose mouth stands
// guide_entry_flare further out; a negative value is refused with the key named.
TEST(SceneBuiltParts, TopRackAndGuidesLeadInComeFromTheLayoutKeys) {
  const std::string path = write_file(temp_dir(), "device.yaml", baseline_without_static_parts());
  const std::vector<std::string> keys = {
      "device.build_parts={material: steel, parts: [seed_box, chain_rack, seed_separator, carrying_box, "
      "spoon_guides]}",
      "device.layout={top_rack_width: 0.08, guide_entry_length: 0.1, guide_entry_flare: 0.02}"};
  const Scene plain = load_scene(path, kBuildAll), s = load_scene(path, keys);
  const TriangleMesh &racks = part_named(plain, "chain_rack").mesh, &with_top = part_named(s, "chain_rack").mesh;
  ASSERT_GT(with_top.vertices.size(), racks.vertices.size());
  double top_half = 0.0;
  for (std::size_t k = racks.vertices.size(); k < with_top.vertices.size(); ++k)
    top_half = std::max(top_half, std::abs(with_top.vertices[k].y()));
  EXPECT_NEAR(top_half, 0.04, 1e-12);
  double mouth = 0.0;
  for (const Vec3& v : part_named(s, "spoon_guides").mesh.vertices) mouth = std::max(mouth, std::abs(v.y()));
  EXPECT_NEAR(mouth, 0.0295 + 0.012 + 0.02, 1e-12);
  for (const std::string key : {"top_rack_width", "guide_entry_flare"}) {
    SCOPED_TRACE(key);
    try {
      load_scene(path, {kBuildAll[0], "device.layout={" + key + ": -0.01}"});
      FAIL() << "no SceneError";
    } catch (const SceneError& e) {
      EXPECT_THAT(e.what(), HasSubstr(key));
    }
  }
}

// The decks beside the carrying box's mouth rise outward from its side walls at carrying_lead_in_deg, so a
// potato overhanging a spoon is steered into the mouth; the mouth itself is unchanged.
TEST(SceneBuiltParts, CarryingBoxDecksRiseOutwardFromItsMouth) {
  const std::string path = write_file(temp_dir(), "device.yaml", baseline_without_static_parts());
  std::vector<std::string> lead_in = kBuildAll;
  lead_in.push_back("device.layout={carrying_lead_in_deg: 40}");
  const Scene plain = load_scene(path, kBuildAll), s = load_scene(path, lead_in);
  const TriangleMesh& flat = part_named(plain, "carrying_box").mesh;
  const TriangleMesh& box = part_named(s, "carrying_box").mesh;
  const double x = 0.33, top = 2.0;  // over the decks, between the falling rack and the front wall
  const double deck = surface_below(flat, x, 0.10, top);
  ASSERT_GT(deck, 0.0);  // the flat deck (it follows the falling run's outward normal, so it tilts in x)
  for (double y : {0.07, 0.10, -0.14}) {
    SCOPED_TRACE(y);
    EXPECT_NEAR(surface_below(box, x, y, top) - deck, (std::abs(y) - 0.055) * std::tan(40.0 * M_PI / 180.0), 1e-9);
  }
  EXPECT_NEAR(surface_below(box, x, 0.0, top), surface_below(flat, x, 0.0, top), 1e-12);  // the mouth
  // Beside the falling rack, under the decks' rear edges and over the separator's front edge, a flat deck
  // leaves a 0.05 m slot (no potato passes); a rising deck would leave one a potato fits through, so it is
  // closed: a line through it, from inside the loop to the space beside the carrying box, is cut.
  const double z = s.device->path->sprockets()[2].centre.y() - 0.025;
  const Vec3 inside(0.20, 0.10, z), beside(0.30, 0.10, z);
  EXPECT_FALSE(segment_hits(flat, inside, beside));
  EXPECT_TRUE(segment_hits(box, inside, beside));
  try {
    load_scene(path, {kBuildAll[0], "device.layout={carrying_lead_in_deg: 80}"});
    FAIL() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_THAT(e.what(), HasSubstr("carrying_lead_in_deg"));
  }
}

// The bulk density zone lies in the bed: its bottom 0.03-0.06 m over the highest floor under it (the
// zone it replaced, z 0.30-0.50, reached under a 15 deg floor and lay mostly under a 35 deg one).
TEST(SceneBuiltParts, TheBulkDensityZoneLiesOverTheFloorAtAnySlope) {
  const std::string path = write_file(temp_dir(), "device.yaml", baseline_without_static_parts());
  for (const char* layout : {"device.layout={floor_slope_deg: 15}", "device.layout={floor_slope_deg: 35}",
                             "device.layout={floor_slope_deg: 25, box_top: 1.4}"}) {
    SCOPED_TRACE(layout);
    const Scene s = load_scene(path, {kBuildAll[0], layout});
    const Box3& zone = s.sensors.bulk_density_zone;
    const TriangleMesh& box = part_named(s, "seed_box").mesh;
    double highest = -1e9;
    for (const double x : {zone.lo.x(), zone.hi.x()})
      for (const double y : {zone.lo.y(), zone.hi.y()})
        highest = std::max(highest, surface_below(box, x, y, zone.lo.z()));
    EXPECT_GT(zone.lo.z() - highest, 0.03);
    EXPECT_LT(zone.lo.z() - highest, 0.06);
    EXPECT_NEAR(zone.hi.z() - zone.lo.z(), 0.20, 1e-12);
  }
}

TEST(SceneBuiltParts, LayoutKeysWithMeshFilePartsWarnThatTheyMoveOnlyTheSensors) {
  const std::string path = std::string(SPUDSIM_SOURCE_DIR) + "/scenes/paper/baseline.yaml";
  const Scene s = load_scene(path, {"device.layout={floor_slope_deg: 35}"});
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_THAT(s.warnings[0], HasSubstr("device.layout: sets the sensor zones only: the seed box, racks, separator "
                                       "and carrying box are the scene's parts: meshes, not built from these "
                                       "dimensions. Add device.build_parts to build them from device.layout"));
  EXPECT_TRUE(load_scene(path).warnings.empty());
}

TEST(SceneBuiltParts, AClashWithAMeshPartAndAnUnknownPartAreErrors) {
  const std::string baseline = std::string(SPUDSIM_SOURCE_DIR) + "/scenes/paper/baseline.yaml";
  try {
    load_scene(baseline, {"device.build_parts={material: steel, parts: [seed_box]}"});
    FAIL() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_THAT(e.what(), HasSubstr("device.build_parts.parts[0]: a part named 'seed_box' exists already"));
  }
  try {
    load_scene(baseline, {"device.build_parts={material: steel, parts: [hopper]}"});
    FAIL() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_THAT(e.what(), HasSubstr("device.build_parts.parts[0]: "));
    EXPECT_THAT(e.what(), HasSubstr("seed_box"));
  }
}

}  // namespace
}  // namespace spudsim
