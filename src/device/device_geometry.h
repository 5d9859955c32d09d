#pragma once
// Meshes of the cross-bridge metering device (paper Fig 1), built from its dimensions. The generator
// (`spudsim generate-models`) writes them as OBJ files into models/device/, which the paper scenes load
// with assimp; a user may replace any of them by a mesh of their own.
//
// Frames. World: x forward (the machine's direction of travel), y across, z up; the chain runs in the
// plane y = 0. A spoon assembly's mesh is in its chain link's frame (chain_link_motion.h): x along the
// link in the direction of travel, z outward from the loop, y across.
#include "core/kinematic_part.h"
#include "device/chain_path.h"

namespace spudsim {

// One seed spoon assembly (paper: "Potato metering device"). The paper's "semicylindrical" large spoon of
// diameter 59 mm and thickness 22 mm, and its hemispherical small spoon of diameter 59 mm and depth 22 mm,
// are read as circular segments of chord 59 mm and depth 22 mm: a sphere (cap) and a cylinder (trough)
// of radius (59^2 / 4 + 22^2) / (2 * 22) = 30.78 mm, since a true half of a 59 mm circle is 29.5 mm deep.
struct SpoonAssemblyDims {
  double small_spoon_diameter = 0.059;  // m, rim of the small spoon (paper)
  double small_spoon_depth = 0.022;     // m (paper)
  double small_spoon_hole = 0.015;      // m, hole at its bottom (paper)
  double large_spoon_width = 0.059;     // m, chord of the large spoon (paper: "diameter")
  double large_spoon_depth = 0.022;     // m (paper: "thickness")
  double large_spoon_length = 0.090;    // m, along the outward direction (paper)
  // Not in the paper (choice): the small spoon's rim plane lies this far outward of the link, its
  // opening facing outward; the large spoon runs outward from that plane, its hollow facing the
  // direction of travel, its bottom line behind the small spoon's centre (so a potato sliding down the
  // large spoon towards the chain falls into the small one: the spoons face each other).
  double mount_height = 0.030;  // m
  // Not in the paper (choice): how far the small spoon's centre lies ahead (+x) of the large spoon's rim
  // plane. A potato is thicker (61-75 mm) than the trough is deep (22 mm), so one lying in the trough
  // rests on its rim edges with its centre 30-38 mm ahead of that plane; it slides down the trough on the
  // top run and lands where its centre is. With the cup centred on the plane (offset 0) the seed's centre
  // comes down ahead of the cup's front rim and the seed falls past the cup (20 % of single seeds, the
  // bridging bench, docs/device.md); set to the cup's radius, the trough stands on the cup's rear rim and
  // the seed comes down into the cup, the trough its backrest ("the spoons face each other").
  double small_spoon_offset = 0.0295;  // m
  // Choice (not in the paper): a plate closing the large spoon's outer end, reaching `end_plate_lip`
  // past its rim plane. Over sprocket I the spoon turns at ~6 rad/s and a seed slides outward along it
  // (centripetal acceleration beats the slope); without the plate it leaves the tip and never reaches
  // the small spoon (tests/device/device_geometry_test.cpp follows one seed over the sprocket). 0 disables.
  double end_plate_lip = 0.030;  // m
  // Choice (not in the paper): the end plate's lip, ahead of the trough's rims, leans outward by this
  // angle, so the trough widens towards the lip. Upright (0), a plate reaching 60 mm ahead stands 90 mm
  // from the small spoon's front rim, and an oval potato (97 mm long) jams lengthwise between the two and
  // rides on round sprocket III instead of dropping at the outlet (traced, docs/device.md). Range 0-45 deg
  // (past that it no longer stops a seed sliding outward over sprocket I). It costs lone seeds on the top
  // run: on the #17 candidate (60 mm lip) the single-seed bench delivered 99 of 100 upright, 94 at 15 deg
  // and 79 at 25 deg. So 0 by default.
  double end_plate_flare_deg = 0.0;
  // Choice (not in the paper, which says only that the spoons "are vertically facing each other"): the
  // large spoon (trough, end plate and cheeks) turned about its root, the line across the link at the
  // small spoon's rim plane, by this angle towards the direction of travel. On a rising run that leans
  // back over the box the untilted trough points outward and down by the lean (34 deg on the #17
  // candidate), and a seed lies against its end plate; turned forward by about the lean, the trough is
  // level there. Range: 0 to 40 deg (past that the trough closes over the small spoon's opening).
  double large_spoon_tilt_deg = 0.0;
  // The scoop rack (paper Fig 1, item 12), read as the bracket that carries the spoons on the chain link
  // (items 10-12 detail the spoon assembly, item 2; the Chinese "shao jia" is a spoon holder): two cheek
  // plates beside the large spoon, `rack_cheek_gap` outside its rims, from the cup's bottom to the
  // trough's outer end and from its back to `rack_cheek_reach` ahead of its rim plane. They ride with the spoon,
  // so they cannot pinch a potato against it (static guides did: docs/device.md), and they keep a seed
  // lying on the trough's rims from rolling off sideways over sprocket I. The paper gives no bracket
  // dimensions: reach 0 (no cheeks) to 0.06 m (a potato's half length), gap 0 to 0.02 m (a potato,
  // 61-75 mm across, must still drop between them). 0 disables.
  double rack_cheek_reach = 0.0;  // m
  double rack_cheek_gap = 0.008;  // m
  int resolution = 16;            // segments round the small spoon; the rest scales with it
};
TriangleMesh spoon_assembly_mesh(const SpoonAssemblyDims& dims);
// Largest distance of the assembly's mesh from its link frame's origin (m), and its outward reach.
double spoon_outward_reach(const SpoonAssemblyDims& dims);
// A point of the untilted large spoon (link frame), turned with it by large_spoon_tilt_deg about its root,
// the line x = 0, z = mount_height: the outward axis (0, 0, 1) goes to (sin a, 0, cos a).
Vec3 turned_with_large_spoon(const SpoonAssemblyDims& dims, const Vec3& untilted);

// The static parts round the chain. Every dimension the paper does not give is a choice made here to
// match Fig 1 and the process of Figs 9, 12 and 14: the seed box behind the rising (collecting) run, the
// seed carrying box in front of the falling run, the outlet under the bottom sprocket.
struct DeviceLayoutDims {
  double box_width = 0.30;        // m, across (y), of the seed box
  double box_rear = -0.85;        // m, x of the seed box's rear wall
  double box_top = 1.10;          // m, z of the seed box's walls' top
  double floor_slope_deg = 15.0;  // floor falls towards the chain, so the bed feeds the spoons
  // Choice: hopper sides. The paper's seed population "converges from top to bottom at the seed spoon
  // assembly" (its Fig 12a), but it gives no box section. With hopper_side_slope_deg > 0, two plates
  // rise from the edges of a lane hopper_lane_width wide along the floor and the guard, outward at that
  // angle to the side walls, so that potatoes beside the spoons' 59 mm lane roll into it instead of
  // resting on a flat floor out of the spoons' reach. 0 (the default): a flat floor, vertical walls.
  // Plausible: 0-60 deg (the paper's heap of these potatoes stands at 24.7 deg, docs/calibration.md, so a
  // side steeper than that drains into the lane), a lane from the spoons' 59 mm plus about half a potato
  // (0.09 m) to the box's width. Screened on the #17 candidate: 30 and 45 deg, lanes 0.09 and 0.11 m.
  double hopper_side_slope_deg = 0.0;
  double hopper_lane_width = 0.11;  // m, across, of the floor's flat strip under the spoons
  double spoon_clearance = 0.012;   // m, between the spoons' sweep and the guard round the bottom
                                    // sprocket (smaller than any potato: none can fall through)
  // Angles (from +x, towards +z) where the guard round the bottom sprocket begins, behind and just below
  // its centre (higher, it would cut the spoons' path up the straight run), and ends, just past the
  // bottom (so potatoes rest in its lowest point, not at its lip).
  // The start is refused where the spoons, leaving III for a rising run that leans back, would pass within
  // half the clearance of the guard (the error gives the least start that clears them).
  double guard_start_deg = 185.0;
  double guard_end_deg = 285.0;
  // The seed separator runs inside the loop from the rising rack's top, this far below sprocket I's
  // centre, up to the falling rack, this far below sprocket II's: cleared seeds land on it and roll back.
  // At 0.15 m below I (a 30 deg plate) the returning seeds dropped off the plate's rear edge onto the
  // rising spoons above the bed, rode over sprocket I and fell on it again, and a pile grew inside the
  // loop until it reached the top run; at 0.30 m (44 deg) they slide straight back into the bed.
  double separator_rear_drop = 0.30;   // m
  double separator_front_drop = 0.05;  // m
  // Choice: how steeply the separator falls to each side of the chain's plane (0: a flat plate). A ridge
  // would steer returning seeds past the rising spoons (59 mm wide), but at 25 deg they wedge between it
  // and the side walls and stay (friction on both beats the slope; 20 s baseline runs, docs/device.md).
  double separator_cross_slope_deg = 0.0;
  double rack_offset = 0.004;  // m, outward of the chain: the spoon chain rack plates that keep
                               // potatoes out of the loop (the chain itself is not simulated)
  // Choice: a chain rack along the top run as well, from where the chain leaves sprocket I, round
  // sprocket II (an arc rack_offset outside its pitch circle) to the falling run's rack, this wide across.
  // Without it the top run is open: an oval potato riding beside a small spoon across the chain's line was
  // carried round II into the corner of the falling rack's top, the separator's front edge and the carrying
  // box's side wall, and pinched there (docs/device.md). 0 (the default): no top rack. Plausible: the
  // spoons' 59 mm to the carrying box's width (a plate as wide as the falling run's rack). Measured on
  // the #17 candidate (docs/device.md): 0.11 m wide, the seeds that fall off the spoons on the top run stay
  // on it and ride into the carrying box (15-19 % multiples against 1 %), so it stays off.
  double top_rack_width = 0.0;  // m
  // Spoon guides (the paper's item 12, "scoop rack"; placement a choice): two plates beside the spoons,
  // guide_clearance outside the large spoon's rims, reaching guide_reach_margin beyond the spoons' reach,
  // from guide_rear_drop below sprocket I's centre on the rising run, round sprocket I, to
  // guide_top_run_length along the top run. A seed lying on the large spoon rests on its two rims (it is
  // wider than the 59 mm trough) and, without them, rolls off sideways over sprocket I in 8 of 40
  // single-seed passages with random orientations (the bridging bench in docs/device.md; none of 40 with
  // them). They end on the top run, so that extra seeds can still fall off there (clearing). Not in the
  // baseline: their entry pinches potatoes lying across the spoon (docs/device.md). On the #17 candidate
  // 1 of 5 runs stopped with these defaults, and 18 of 20 with a lead-in, an entry at I's centre height
  // or a 3 mm clearance: potatoes are caught between the moving spoons and the static plates.
  double guide_clearance = 0.012;      // m
  double guide_reach_margin = 0.03;    // m
  double guide_rear_drop = 0.10;       // m
  double guide_top_run_length = 0.05;  // m
  // Choice: a lead-in at the guides' entry. Over their first guide_entry_length along the path the plates
  // stand guide_entry_flare further out at the mouth, closing linearly to guide_clearance, so that a potato
  // lying across a spoon is pushed onto it or off it rather than caught on a square leading edge. 0 (the
  // default) gives square plates. Plausible: a length of a potato or two (0.05-0.2 m) and a flare of up to
  // half a potato (0-0.04 m), so the mouth stays narrower than the box. Measured on the #17 candidate
  // (docs/device.md): a 0.1 m lead-in of 0.03 m did not stop the pinches (4 of 5 runs stopped).
  double guide_entry_length = 0.0;  // m
  double guide_entry_flare = 0.03;  // m
  double carrying_width = 0.11;     // m, across, of the seed carrying box (one potato wide)
  // Choice: close the floor beside the outlet. The guard ends just past the bottom across the whole box
  // width, so potatoes lying beside the spoons' lane creep round under sprocket III and drop over its
  // front edge into the outlet, outside any spoon (6-53 strays in 20 s, docs/device.md). With this on,
  // plates outside the carrying box's width run from the guard's front edge forward to the side walls'
  // front, rising at outlet_side_slope_deg so what lands on them rolls back into the guard; the outlet
  // is then only as wide as the carrying box.
  bool close_outlet_sides = false;
  double outlet_side_slope_deg = 20.0;
  double carrying_clearance = 0.015;  // m, from the spoons' reach to its front wall
  // Choice: the decks beside the carrying box's mouth, at sprocket II's centre height, rise outward from
  // its side walls at this angle, so that a potato overhanging a spoon's side (the box is 0.11 m wide, the
  // spoon 59 mm) is steered into the mouth instead of being pressed by the spoon onto the deck's edge.
  // 0 (the default): flat decks. Flat, 2 of 30 runs of the paper's sweeps on the #17 candidate stopped
  // with a potato pinched there (docs/device.md). Plausible: 0-60 deg (the potato-steel friction angle is
  // 27 deg, so a steeper deck sheds what lands on it).
  double carrying_lead_in_deg = 0.0;
  int cells = 8;  // subdivisions of each flat panel
};

struct DeviceMeshes {
  TriangleMesh seed_box;        // rear wall, side walls, sloping floor, guard round the bottom sprocket
  TriangleMesh chain_rack;      // plates along the inside of the rising and falling runs
  TriangleMesh seed_separator;  // inside the loop under the top run: returns cleared seeds to the box
  TriangleMesh carrying_box;    // front and side walls of the seed carrying box
  TriangleMesh spoon_guides;    // plates beside the spoons round sprocket I
};
// `bottom`, `top_rear` and `top_front`: the names of sprockets III, I and II in `path`.
DeviceMeshes device_meshes(const ChainPath& path, const SpoonAssemblyDims& spoon, const DeviceLayoutDims& dims,
                           const std::string& bottom, const std::string& top_rear, const std::string& top_front);

// Flat quadrilateral p00 -> p10 -> p11 -> p01 split into 2 n m triangles, and mesh concatenation.
TriangleMesh quad_mesh(const Vec3& p00, const Vec3& p10, const Vec3& p11, const Vec3& p01, int n, int m);
void append_mesh(TriangleMesh& to, const TriangleMesh& from);

}  // namespace spudsim
