#pragma once
// The cross-bridge metering device as kinematic parts of a core Model: the spoon chain (sprockets,
// tensioner, drive) and the spoon assemblies riding on it. The static parts (seed box, racks, separator,
// carrying box) are ordinary parts, read from mesh files (device_geometry.h makes the default ones).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/model.h"
#include "device/chain_drive.h"
#include "device/chain_link_motion.h"
#include "device/chain_path.h"
#include "device/device_geometry.h"

namespace spudsim {

struct ChainSpec {
  double pitch = 0.0254;  // m: 152.4 mm between assemblies is 6 pitches of a 25.4 mm (16B / ANSI 80) chain
  int links = 72;         // 72 x 25.4 mm = 1828.8 mm, the paper's chain length
  double speed = 0.6;     // m/s, mean chain speed (paper: 0.26-0.64, runs at 0.6)
  ChainSpeedModel speed_model = ChainSpeedModel::kChordal;
  ChainPathModel path_model = ChainPathModel::kLinkPolygon;
  std::string drive = "I";   // the sprocket that turns uniformly
  double drive_phase = 0.0;  // teeth, see ChainDrive
  // In the order the chain meets them. Default (a choice; the paper gives no sprocket sizes or places):
  // III at the bottom, I top rear, II top front, the chain running up behind (through the seed box),
  // forward over the top and down in front (the carrying box). I and II have 24 teeth (pitch radius
  // 97 mm) so that a seed in the small spoon is not flung out going over them: at 0.6 m/s the spoon
  // turns at 6.2 rad/s and the centripetal acceleration at the small spoon, ~0.13 m from the centre,
  // is 5 m/s^2 < g (a 12-tooth sprocket would give 18 m/s^2 and throw every seed off). III has 15.
  // II stands 0.12 m above I, so the top run rises forward at 29 deg: the large spoon then leans back and
  // its hollow holds the seed while it slides down into the small spoon (on a level run the seed
  // topples forward off the upright spoon: tests/run/device_run_test.cpp follows one seed).
  std::vector<Sprocket> sprockets = {
      {"III", Vec2(0.0, 0.15), 15}, {"I", Vec2(-0.05, 0.74), 24}, {"II", Vec2(0.17, 0.86), 24}};
  // The take-up: this sprocket moves along `direction` until the loop is exactly links * pitch long.
  std::optional<std::string> tensioner = std::string("III");
  Vec2 tensioner_direction = Vec2(0.0, -1.0);
  Vec3 plane_origin = Vec3::Zero();  // m: chain coordinates (u, w) are world (x, z) + this
  ChainVibration vibration;          // off by default (chain_link_motion.h)
};

struct SpoonSpec {
  int count = 12;          // assemblies (paper)
  int every_links = 6;     // links between neighbours: 6 x 25.4 = 152.4 mm (paper)
  int first_link = 0;      // the link carrying assembly 0 at t = 0
  int material = 0;        // MaterialTable index
  TriangleMesh mesh;       // in the link frame; default: spoon_assembly_mesh(dims)
  SpoonAssemblyDims dims;  // for the default mesh and the sensors' pockets
};

struct DeviceSpec {
  ChainSpec chain;
  SpoonSpec spoons;
  // Forward speed of the machine = ratio x chain speed (paper: chain 0.26-0.64 m/s for forward
  // 0.56-1.39 m/s, about 2.17). Sets where the seeds land on the ground.
  double forward_speed_ratio = 2.17;
};

// What add_metering_device made: the chain and where the spoon assemblies are among Model::parts.
struct MeteringDevice {
  DeviceSpec spec;  // as given, with the tensioned sprockets
  std::shared_ptr<const ChainPath> path;
  std::shared_ptr<const ChainDrive> drive;
  std::vector<int> spoon_parts;  // index into Model::parts of assembly k
  std::vector<std::shared_ptr<const ChainLinkMotion>> spoon_motions;
  double spacing() const { return spec.spoons.every_links * spec.chain.pitch; }         // m of chain
  double forward_speed() const { return spec.forward_speed_ratio * spec.chain.speed; }  // m/s
};

// Tensions the chain, then appends the spoon assemblies to model.parts ("spoon_00", ...). Throws
// std::invalid_argument naming the problem (a spoon count that does not fit the chain, a drive sprocket
// that does not exist, a chain that cannot close).
MeteringDevice add_metering_device(const DeviceSpec& spec, Model& model);

// The chain of `spec` after tensioning (no parts added).
ChainPath tensioned_path(const ChainSpec& spec);

// Writes the default device's meshes (spoon assembly and the static parts for the default chain) as OBJ
// files in mm into `folder`: spoon_assembly.obj, seed_box.obj, chain_rack.obj, seed_separator.obj,
// carrying_box.obj.
void write_device_models(const std::string& folder);

}  // namespace spudsim
