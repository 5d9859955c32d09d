// The default cross-bridge device: the paper's spoon dimensions, a 72-link chain carrying 12 assemblies
// 152.4 mm apart, moving parts that never touch the static ones, and no gap a potato can fall through.
#include <cmath>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/sphere_triangle.h"
#include "device/metering_device.h"

namespace spudsim {
namespace {

double min_distance(const Vec3& p, const TriangleMesh& mesh) {
  double best = 1e300;
  for (const auto& t : mesh.triangles) {
    const Vec3 q = closest_point_on_triangle(p, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]).point;
    best = std::min(best, (q - p).norm());
  }
  return best;
}

// The closest any spoon vertex (every third, from `first_vertex` on) comes to `statics` over one spoon
// period in `samples` steps: every assembly visits every place another one does in that time, so this
// covers the lap.
double closest_approach(const MeteringDevice& device, const Model& model, const TriangleMesh& statics, int samples,
                        std::size_t first_vertex = 0) {
  const TriangleMesh& spoon = model.parts[device.spoon_parts[0]].mesh;
  const double period = device.spacing() / device.spec.chain.speed;
  double closest = 1e300;
  for (int step = 0; step < samples; ++step)
    for (const auto& motion : device.spoon_motions) {
      const Pose pose = motion->pose_at(period * step / samples);
      for (std::size_t v = first_vertex; v < spoon.vertices.size(); v += 3)
        closest = std::min(closest, min_distance(pose.to_world(spoon.vertices[v]), statics));
    }
  return closest;
}

// The default device (metering_device.h): its chain and spoons, and the static meshes for a layout.
struct DefaultDevice {
  Model model;
  DeviceSpec spec;
  MeteringDevice device = add_metering_device(spec, model);
  DeviceMeshes meshes(const DeviceLayoutDims& dims) const {
    return device_meshes(*device.path, spec.spoons.dims, dims, "III", "I", "II");
  }
};

TEST(SpoonAssembly, HasThePapersDimensions) {
  const SpoonAssemblyDims d;
  const TriangleMesh mesh = spoon_assembly_mesh(d);
  // Small spoon: the mesh begins with the cup's (resolution + 1) x (rings + 1) grid (device_geometry.cpp).
  const int cup_vertices = (d.resolution + 1) * (std::max(3, d.resolution / 4) + 1);
  double rim = 0.0, hole = 1e9, bottom = 1e9, top = -1e9, x_lo = 1e9, y_hi = 0.0;
  for (int i = 0; i < int(mesh.vertices.size()); ++i) {
    const Vec3& v = mesh.vertices[i];
    top = std::max(top, v.z());
    if (i < cup_vertices) {
      EXPECT_LE(v.z(), d.mount_height + 1e-12);
      const double r = std::hypot(v.x() - d.small_spoon_offset, v.y());
      rim = std::max(rim, r);
      hole = std::min(hole, r);
      bottom = std::min(bottom, v.z());
    } else {
      x_lo = std::min(x_lo, v.x());
      y_hi = std::max(y_hi, std::abs(v.y()));
    }
  }
  EXPECT_NEAR(2 * rim, 0.059, 1e-9);   // maximum diameter 59 mm
  EXPECT_NEAR(2 * hole, 0.015, 1e-9);  // 15 mm hole at the bottom
  // The hole's rim lies above the cap's (absent) pole: depth 22 mm from the rim to the pole.
  const double rs = (0.25 * 0.059 * 0.059 + 0.022 * 0.022) / (2 * 0.022);
  EXPECT_NEAR(d.mount_height - (bottom - (rs - std::sqrt(rs * rs - 0.0075 * 0.0075))), 0.022, 1e-9);
  EXPECT_NEAR(top - d.mount_height, 0.090, 1e-12);  // large spoon 90 mm long
  EXPECT_NEAR(-x_lo, 0.022, 1e-9);                  // 22 mm deep ("thickness")
  EXPECT_NEAR(2 * y_hi, 0.059, 1e-9);               // 59 mm across
}

// The small spoon stands ahead of the large spoon's rim plane (x = 0) by its radius: its rear rim touches
// that plane, so a seed resting on the trough's rims (centre 30-38 mm ahead of it) slides down into the cup.
TEST(SpoonAssembly, SmallSpoonStandsAheadOfTheTroughsRims) {
  // The mesh begins with the cup's (resolution + 1) x (rings + 1) grid (device_geometry.cpp).
  const auto cup_extent = [](const SpoonAssemblyDims& d) {
    const TriangleMesh mesh = spoon_assembly_mesh(d);
    const int cup_vertices = (d.resolution + 1) * (std::max(3, d.resolution / 4) + 1);
    double lo = 1e9, hi = -1e9;
    for (int v = 0; v < cup_vertices; ++v) {
      lo = std::min(lo, mesh.vertices[v].x());
      hi = std::max(hi, mesh.vertices[v].x());
    }
    return std::make_pair(lo, hi);
  };
  SpoonAssemblyDims d;
  EXPECT_NEAR(cup_extent(d).first, 0.0, 1e-9);
  EXPECT_NEAR(cup_extent(d).second, 0.059, 1e-9);
  d.small_spoon_offset = 0.0;  // the earlier design: the cup centred on the rim plane
  EXPECT_NEAR(cup_extent(d).first, -0.0295, 1e-9);
}

// The scoop rack's cheeks (rack_cheek_reach > 0): two plates in y = +-(width / 2 + gap), from the trough's
// back to `reach` ahead of its rims and from the cup's bottom (clear of the racks) to the trough's outer
// end; none by default.
TEST(SpoonAssembly, ScoopRackCheeksFlankTheTrough) {
  SpoonAssemblyDims d;
  const std::size_t plain = spoon_assembly_mesh(d).vertices.size();
  d.rack_cheek_reach = 0.05;
  d.rack_cheek_gap = 0.012;
  const TriangleMesh mesh = spoon_assembly_mesh(d);
  ASSERT_GT(mesh.vertices.size(), plain);
  double x_lo = 1e9, x_hi = -1e9, z_lo = 1e9, z_hi = -1e9;
  for (std::size_t v = plain; v < mesh.vertices.size(); ++v) {
    const Vec3& p = mesh.vertices[v];
    EXPECT_NEAR(std::abs(p.y()), 0.0295 + 0.012, 1e-12);
    x_lo = std::min(x_lo, p.x()), x_hi = std::max(x_hi, p.x());
    z_lo = std::min(z_lo, p.z()), z_hi = std::max(z_hi, p.z());
  }
  EXPECT_NEAR(x_lo, -d.large_spoon_depth, 1e-12);
  EXPECT_NEAR(x_hi, 0.05, 1e-12);
  EXPECT_NEAR(z_lo, d.mount_height - d.small_spoon_depth, 1e-12);
  EXPECT_NEAR(z_hi, d.mount_height + d.large_spoon_length, 1e-12);
  d.rack_cheek_gap = -0.001;
  EXPECT_THROW(spoon_assembly_mesh(d), std::invalid_argument);
}

// large_spoon_tilt_deg turns the trough and its end plate about the root line (x = 0, z = mount_height)
// towards +x; the small spoon stays. Every turned vertex keeps its distance from the root line, and the
// trough's outer end (its rim corners, x = 0 and z = mount + length untilted) moves to length * (sin a,
// cos a) from the root.
TEST(SpoonAssembly, TiltTurnsTheLargeSpoonForwardAboutItsRoot) {
  SpoonAssemblyDims d;
  d.end_plate_lip = 0.0;  // the trough's last vertices are then its outer rim corners
  const TriangleMesh plain = spoon_assembly_mesh(d);
  d.large_spoon_tilt_deg = 30.0;
  const TriangleMesh tilted = spoon_assembly_mesh(d);
  ASSERT_EQ(plain.vertices.size(), tilted.vertices.size());
  const double a = 30.0 * M_PI / 180.0;
  int moved = 0, corners = 0;
  for (std::size_t v = 0; v < plain.vertices.size(); ++v) {
    const Vec3 p = plain.vertices[v], q = tilted.vertices[v];
    if ((p - q).norm() < 1e-15) continue;  // the small spoon, and points on the root line
    ++moved;
    const Vec2 root_p(p.x(), p.z() - d.mount_height), root_q(q.x(), q.z() - d.mount_height);
    EXPECT_NEAR(root_p.norm(), root_q.norm(), 1e-12);
    EXPECT_DOUBLE_EQ(p.y(), q.y());
    if (std::abs(p.x()) < 1e-12 && std::abs(p.z() - d.mount_height - d.large_spoon_length) < 1e-12) {
      ++corners;
      EXPECT_NEAR(q.x(), d.large_spoon_length * std::sin(a), 1e-12);
      EXPECT_NEAR(q.z(), d.mount_height + d.large_spoon_length * std::cos(a), 1e-12);
    }
  }
  EXPECT_GT(moved, 0);
  EXPECT_EQ(corners, 2);
  d.large_spoon_tilt_deg = 41.0;
  EXPECT_THROW(spoon_assembly_mesh(d), std::invalid_argument);
}

// The end plate's flare leans its lip outward: the lip's edge (x = end_plate_lip) stands
// end_plate_lip x tan(flare) farther out than the upright plate's, the part behind the rims does not move,
// and the assembly's outward reach (the carrying box's depth, the sensors' pockets) grows with it.
TEST(SpoonAssembly, FlareLeansTheEndPlatesLipOutward) {
  SpoonAssemblyDims d;
  d.end_plate_lip = 0.06;
  const TriangleMesh upright = spoon_assembly_mesh(d);
  d.end_plate_flare_deg = 20.0;
  const TriangleMesh flared = spoon_assembly_mesh(d);
  ASSERT_EQ(upright.vertices.size(), flared.vertices.size());
  const double end = d.mount_height + d.large_spoon_length, rise = 0.06 * std::tan(20.0 * M_PI / 180.0);
  int lip = 0;
  for (std::size_t v = 0; v < upright.vertices.size(); ++v) {
    const Vec3 p = upright.vertices[v], q = flared.vertices[v];
    if (p.x() <= 0.0 || std::abs(p.z() - end) > 1e-12) {
      EXPECT_LT((p - q).norm(), 1e-15);  // the cup, the trough, and the plate behind the rims
      continue;
    }
    EXPECT_NEAR(q.z() - end, p.x() * std::tan(20.0 * M_PI / 180.0), 1e-12);
    if (std::abs(p.x() - 0.06) < 1e-12) ++lip;
  }
  EXPECT_GT(lip, 0);
  EXPECT_NEAR(spoon_outward_reach(d), end + rise, 1e-12);
  d.end_plate_flare_deg = 46.0;
  EXPECT_THROW(spoon_assembly_mesh(d), std::invalid_argument);
}

TEST(SpoonAssembly, RejectsImpossibleDimensions) {
  SpoonAssemblyDims d;
  d.small_spoon_hole = 0.07;
  EXPECT_THROW(spoon_assembly_mesh(d), std::invalid_argument);
}

TEST(MeteringDevice, TwelveAssembliesOnASeventyTwoLinkChain) {
  Model model;
  const MeteringDevice device = add_metering_device(DeviceSpec{}, model);
  EXPECT_NEAR(device.path->length(), 1.8288, 1e-9);
  EXPECT_NEAR(device.spacing(), 0.1524, 1e-12);
  ASSERT_EQ(device.spoon_parts.size(), 12u);
  EXPECT_EQ(model.parts[device.spoon_parts[11]].name, "spoon_11");
  EXPECT_NEAR(device.forward_speed(), 2.17 * 0.6, 1e-12);
}

TEST(MeteringDevice, ASpoonCountThatDoesNotFitTheChainIsRefused) {
  DeviceSpec spec;
  spec.spoons.count = 13;
  Model model;
  try {
    add_metering_device(spec, model);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("13 spoon assemblies every 6 links need a chain of 78 links; it has 72"));
  }
  spec.spoons.count = 12;
  spec.chain.drive = "IV";
  EXPECT_THROW(add_metering_device(spec, model), std::invalid_argument);
}

TEST(MeteringDevice, SpoonsNeverTouchTheStaticParts) {
  for (const double cheeks : {0.0, 0.05}) {
    Model model;
    DeviceSpec spec;
    spec.spoons.dims.rack_cheek_reach = cheeks;  // the scoop rack's cheeks widen the sweep
    spec.spoons.mesh = spoon_assembly_mesh(spec.spoons.dims);
    const MeteringDevice device = add_metering_device(spec, model);
    const DeviceMeshes meshes = device_meshes(*device.path, spec.spoons.dims, DeviceLayoutDims{}, "III", "I", "II");
    TriangleMesh statics = meshes.seed_box;
    append_mesh(statics, meshes.chain_rack);
    append_mesh(statics, meshes.seed_separator);
    append_mesh(statics, meshes.carrying_box);
    append_mesh(statics, meshes.spoon_guides);
    // With cheeks, only their vertices (after the plain assembly's) are new: 20 steps of them (the sanitizer
    // build runs this test too).
    const std::size_t first = cheeks > 0.0 ? spoon_assembly_mesh(SpoonAssemblyDims{}).vertices.size() : 0;
    const double closest = closest_approach(device, model, statics, cheeks > 0.0 ? 20 : 40, first);
    EXPECT_GT(closest, 0.002);  // m: machine parts clear each other
    // and the guard round sprocket III is within the clearance of the spoons' sweep: a potato (61 mm thin
    // at the smallest) cannot pass between them.
    EXPECT_LT(closest, DeviceLayoutDims{}.spoon_clearance + 0.01);
  }
}

// The top run's rack runs from sprocket I round II and meets the falling run's rack edge to edge (no gap
// for a potato to enter the loop at II), within its width, and the spoons pass it without touching: on the
// default chain and on the #17 candidate's (a leaning rising run, I with 30 teeth).
TEST(MeteringDevice, TopRackClosesTheLoopFromSprocketIToTheFallingRack) {
  DeviceSpec leaning;
  leaning.chain.sprockets[1].centre = Vec2(-0.20, 0.74);
  leaning.chain.sprockets[1].teeth = 30;
  leaning.chain.sprockets[2].centre = Vec2(0.17, 0.94);
  for (const DeviceSpec& spec : {DeviceSpec{}, leaning}) {
    Model model;
    const MeteringDevice device = add_metering_device(spec, model);
    DeviceLayoutDims dims;
    dims.guard_start_deg = 230.0;  // clear of a leaning run's spoons (see the test below)
    const auto racks = [&](const DeviceLayoutDims& l) {
      return device_meshes(*device.path, spec.spoons.dims, l, "III", "I", "II").chain_rack;
    };
    const TriangleMesh plain = racks(dims);
    dims.top_rack_width = dims.carrying_width;
    const TriangleMesh rack = racks(dims);
    ASSERT_GT(rack.vertices.size(), plain.vertices.size());
    // The top rack's vertices come after the rising and falling racks'.
    const std::vector<Vec3> top(rack.vertices.begin() + long(plain.vertices.size()), rack.vertices.end());
    const ChainPath& path = *device.path;
    const Vec2 c2 = path.sprockets()[2].centre;
    double nearest_falling = 1e9, highest = -1e9;
    for (const Vec3& v : top) {
      EXPECT_LE(std::abs(v.y()), 0.5 * dims.top_rack_width + 1e-12);
      highest = std::max(highest, v.z());
      for (const Vec3& w : plain.vertices) nearest_falling = std::min(nearest_falling, (v - w).norm());
    }
    EXPECT_LT(nearest_falling, 1e-9);  // shares the falling rack's top edge
    // Round II it stands rack_offset outside the pitch circle, at the top.
    EXPECT_NEAR(highest, c2.y() + path.pitch_radius(2) + dims.rack_offset, 1e-3);
    // The spoons against the top rack's triangles alone (those after the plain racks').
    TriangleMesh top_rack = rack;
    top_rack.triangles.erase(top_rack.triangles.begin(), top_rack.triangles.begin() + long(plain.triangles.size()));
    EXPECT_GT(closest_approach(device, model, top_rack, 40), 0.002);
  }
}

// A rising run that leans back over the box (sprocket I moved rearward) leaves sprocket III's circle
// later round it, carrying the spoons outward of the guard's start: that start is refused with the
// angle to use, and at that angle the spoons clear the guard by at least half the clearance.
TEST(MeteringDevice, AGuardThatALeaningRunWouldCutIsRefused) {
  DeviceSpec spec;
  spec.chain.sprockets[1].centre = Vec2(-0.20, 0.74);
  spec.chain.sprockets[2].centre = Vec2(0.17, 0.94);
  Model model;
  const MeteringDevice device = add_metering_device(spec, model);
  DeviceLayoutDims dims;
  try {
    device_meshes(*device.path, spec.spoons.dims, dims, "III", "I", "II");
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("guard_start_deg = 185 deg, but the spoons leave III's circle"));
    EXPECT_THAT(e.what(), testing::HasSubstr("set guard_start_deg to at least 206"));
  }
  dims.guard_start_deg = 206.0;
  const TriangleMesh guard = device_meshes(*device.path, spec.spoons.dims, dims, "III", "I", "II").seed_box;
  EXPECT_GT(closest_approach(device, model, guard, 20), 0.5 * dims.spoon_clearance - 0.002);
}

// With a cross slope, the separator is a ridge along the chain's plane that falls by half the box width x
// tan(cross slope) to each side wall, and the rising rack's top follows it (no step where seeds roll off
// its rear edge). The default is a flat plate (cross slope 0).
TEST(MeteringDevice, SeparatorIsARidgeFallingToTheSides) {
  const DefaultDevice d;
  const MeteringDevice& device = d.device;
  DeviceLayoutDims dims;
  EXPECT_EQ(dims.separator_cross_slope_deg, 0.0);
  dims.separator_cross_slope_deg = 25.0;
  const DeviceMeshes meshes = d.meshes(dims);
  const double half = 0.5 * dims.box_width;
  double ridge_lo = 1e9, side_lo = 1e9, ridge_hi = -1e9, side_hi = -1e9;
  for (const Vec3& v : meshes.seed_separator.vertices) {
    if (std::abs(v.y()) < 1e-12) {
      ridge_lo = std::min(ridge_lo, v.z());
      ridge_hi = std::max(ridge_hi, v.z());
    }
    if (std::abs(std::abs(v.y()) - half) < 1e-12) {
      side_lo = std::min(side_lo, v.z());
      side_hi = std::max(side_hi, v.z());
    }
    EXPECT_LE(std::abs(v.y()), half + 1e-12);
  }
  const double fall = half * std::tan(dims.separator_cross_slope_deg * 3.14159265358979323846 / 180.0);
  EXPECT_NEAR(ridge_lo - side_lo, fall, 1e-9);
  EXPECT_NEAR(ridge_hi - side_hi, fall, 1e-9);
  // (within 1 mm: the rack, and the ridge's rear end on it, stand rack_offset outward of the chain)
  EXPECT_NEAR(ridge_lo, device.path->sprockets()[1].centre.y() - dims.separator_rear_drop, 1e-3);
  // The rising rack ends where the separator begins: its highest point is the ridge's rear end, and
  // at the side walls it ends at the separator's side corner.
  double rack_ridge = -1e9, rack_side = -1e9;
  for (const Vec3& v : meshes.chain_rack.vertices) {
    if (v.x() > 0.0) continue;  // the falling rack (the carrying box's back wall) lies ahead of x = 0
    if (std::abs(v.y()) < 1e-12) rack_ridge = std::max(rack_ridge, v.z());
    if (std::abs(std::abs(v.y()) - half) < 1e-12) rack_side = std::max(rack_side, v.z());
  }
  EXPECT_NEAR(rack_ridge, ridge_lo, 1e-9);
  EXPECT_NEAR(rack_side, side_lo, 1e-9);
  DeviceLayoutDims steep = dims;
  steep.separator_cross_slope_deg = 70.0;
  EXPECT_THROW(d.meshes(steep), std::invalid_argument);
}

// The spoon guides flank the spoons (12 mm outside the large spoon's rims) from 0.10 m below sprocket I's
// centre on the rising run, round the sprocket, to 50 mm along the top run, and reach past the spoons.
TEST(MeteringDevice, SpoonGuidesFlankTheSpoonsRoundSprocketI) {
  const DefaultDevice d;
  const DeviceLayoutDims dims;
  const TriangleMesh guides = d.meshes(dims).spoon_guides;
  ASSERT_FALSE(guides.vertices.empty());
  const Vec2 c1 = d.device.path->sprockets()[1].centre;
  double z_lo = 1e9, reach = 0.0;
  for (const Vec3& v : guides.vertices) {
    EXPECT_NEAR(std::abs(v.y()), 0.0295 + 0.012, 1e-12);
    z_lo = std::min(z_lo, v.z());
    reach = std::max(reach, std::hypot(v.x() - c1.x(), v.z() - c1.y()));
  }
  // The inner edge starts guide_rear_drop below the centre (walked back in 1 mm steps of chain); the outer
  // edge, along the rising run's outward normal, may lie lower since that run leans back.
  const double outer = spoon_outward_reach(d.spec.spoons.dims) + dims.guide_reach_margin;
  EXPECT_LT(z_lo, c1.y() - dims.guide_rear_drop + 0.002);
  EXPECT_GT(z_lo, c1.y() - dims.guide_rear_drop - outer);
  EXPECT_GT(reach, d.device.path->pitch_radius(1) + spoon_outward_reach(d.spec.spoons.dims));
  DeviceLayoutDims bad = dims;
  bad.guide_clearance = 0.0;
  EXPECT_THROW(d.meshes(bad), std::invalid_argument);
}

// With a lead-in the guides' mouth stands guide_entry_flare further out, and they close linearly to
// guide_clearance within guide_entry_length of chain: no vertex outside the two bounds, the widest ones at
// the mouth, none widened beyond the lead-in.
TEST(MeteringDevice, SpoonGuidesLeadInClosesFromTheMouthToTheirClearance) {
  const DefaultDevice d;
  DeviceLayoutDims dims;
  dims.guide_entry_length = 0.10;
  dims.guide_entry_flare = 0.03;
  const TriangleMesh guides = d.meshes(dims).spoon_guides;
  ASSERT_FALSE(guides.vertices.empty());
  const double narrow = 0.0295 + 0.012, wide = narrow + 0.03;
  double widest = 0.0, narrowest = 1.0;
  Vec3 mouth = Vec3::Zero();
  int narrow_count = 0;
  for (const Vec3& v : guides.vertices) {
    const double y = std::abs(v.y());
    if (y > widest) widest = y, mouth = v;
    narrowest = std::min(narrowest, y);
    narrow_count += y < narrow + 1e-12;
  }
  EXPECT_NEAR(widest, wide, 1e-12);
  EXPECT_NEAR(narrowest, narrow, 1e-12);
  EXPECT_GT(narrow_count, int(guides.vertices.size()) / 2);  // most of the guides lie past the lead-in
  // Every widened vertex lies within the lead-in's length of chain (plus the plate's outward reach) of the
  // mouth's edge.
  const double outer = spoon_outward_reach(d.spec.spoons.dims) + dims.guide_reach_margin;
  for (const Vec3& v : guides.vertices)
    if (std::abs(v.y()) > narrow + 1e-9) {
      EXPECT_LT(std::hypot(v.x() - mouth.x(), v.z() - mouth.z()), dims.guide_entry_length + 2.0 * outer + 0.011);
    }
  DeviceLayoutDims bad = dims;
  bad.guide_entry_flare = -0.01;
  EXPECT_THROW(d.meshes(bad), std::invalid_argument);
}
TEST(MeteringDevice, SeedBoxFloorMeetsTheGuardWithoutAGap) {
  const DefaultDevice d;
  const MeteringDevice& device = d.device;
  const DeviceLayoutDims dims;
  const DeviceMeshes meshes = d.meshes(dims);
  // The guard's rear edge (its first row of vertices) lies on the floor panel.
  TriangleMesh floor_and_walls = meshes.seed_box;
  const Vec3 c3(device.path->sprockets()[0].centre.x(), 0.0, device.path->sprockets()[0].centre.y());
  int on_edge = 0;
  for (const Vec3& v : meshes.seed_box.vertices) {
    double angle = std::atan2(v.z() - c3.z(), v.x() - c3.x()) * 180.0 / 3.14159265358979323846;
    if (angle < 0.0) angle += 360.0;
    if (std::abs(angle - dims.guard_start_deg) < 1e-6) ++on_edge;
  }
  EXPECT_GE(on_edge, 2 * (dims.cells + 1));  // both the guard's and the floor's edge vertices
}

}  // namespace
}  // namespace spudsim

namespace spudsim {
namespace {

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The meshes in models/device are the generator's output: regenerate them when the layout changes
// (`spudsim generate-models`), or this fails.
TEST(DeviceModels, CommittedMeshesAreTheGeneratorsOutput) {
  const std::string dir = ::testing::TempDir() + "/device_models";
  write_device_models(dir);
  for (const char* name : {"spoon_assembly.obj", "seed_box.obj", "chain_rack.obj", "seed_separator.obj",
                           "carrying_box.obj", "spoon_guides.obj"}) {
    const std::string committed = file_text(std::string(SPUDSIM_SOURCE_DIR) + "/models/device/" + name);
    ASSERT_FALSE(committed.empty()) << name;
    EXPECT_EQ(file_text(dir + "/" + name), committed) << name << " differs: run spudsim generate-models";
  }
}

}  // namespace
}  // namespace spudsim
