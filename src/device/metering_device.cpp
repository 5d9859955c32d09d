#include "device/metering_device.h"

#include <filesystem>
#include <stdexcept>

#include "device/potato_shapes.h"

namespace spudsim {

ChainPath tensioned_path(const ChainSpec& spec) {
  std::vector<Sprocket> sprockets = spec.sprockets;
  if (spec.tensioner) {
    int index = -1;
    for (std::size_t i = 0; i < sprockets.size(); ++i)
      if (sprockets[i].name == *spec.tensioner) index = int(i);
    if (index < 0) throw std::invalid_argument("device: the tensioner '" + *spec.tensioner + "' is not a sprocket");
    sprockets = tension_chain(sprockets, spec.pitch, spec.links, index, spec.tensioner_direction);
  }
  ChainPath path(sprockets, spec.pitch);
  if (std::abs(path.length() - spec.links * spec.pitch) > 1e-6 * spec.pitch)
    throw std::invalid_argument("device: the chain path is " + std::to_string(path.length()) + " m round, but " +
                                std::to_string(spec.links) + " links make " + std::to_string(spec.links * spec.pitch) +
                                " m: move the sprockets or name a tensioner");
  return path;
}

MeteringDevice add_metering_device(const DeviceSpec& spec, Model& model) {
  const SpoonSpec& spoons = spec.spoons;
  if (spoons.count < 1) throw std::invalid_argument("device: spoons.count must be >= 1");
  if (spoons.every_links < 1) throw std::invalid_argument("device: spoons.every_links must be >= 1");
  if (spoons.count * spoons.every_links != spec.chain.links)
    throw std::invalid_argument("device: " + std::to_string(spoons.count) + " spoon assemblies every " +
                                std::to_string(spoons.every_links) + " links need a chain of " +
                                std::to_string(spoons.count * spoons.every_links) + " links; it has " +
                                std::to_string(spec.chain.links));
  MeteringDevice device;
  device.spec = spec;
  device.path = std::make_shared<const ChainPath>(tensioned_path(spec.chain));
  device.spec.chain.sprockets = device.path->sprockets();
  int drive_teeth = 0;
  for (const Sprocket& s : device.path->sprockets())
    if (s.name == spec.chain.drive) drive_teeth = s.teeth;
  if (drive_teeth == 0)
    throw std::invalid_argument("device: the drive sprocket '" + spec.chain.drive + "' is not a sprocket");
  device.drive = std::make_shared<const ChainDrive>(spec.chain.speed, spec.chain.speed_model, spec.chain.pitch,
                                                    drive_teeth, spec.chain.drive_phase);
  const TriangleMesh mesh = spoons.mesh.triangles.empty() ? spoon_assembly_mesh(spoons.dims) : spoons.mesh;
  for (int k = 0; k < spoons.count; ++k) {
    const double joint = (spoons.first_link + k * spoons.every_links) * spec.chain.pitch;
    auto motion = std::make_shared<const ChainLinkMotion>(device.path, device.drive, joint, spec.chain.path_model,
                                                          spec.chain.plane_origin, spec.chain.vibration);
    KinematicPart part;
    part.name = (k < 10 ? "spoon_0" : "spoon_") + std::to_string(k);
    part.mesh = mesh;
    part.material = spoons.material;
    part.motion = motion;
    device.spoon_parts.push_back(int(model.parts.size()));
    device.spoon_motions.push_back(motion);
    model.parts.push_back(std::move(part));
  }
  return device;
}

void write_device_models(const std::string& folder) {
  std::filesystem::create_directories(folder);
  const DeviceSpec spec;
  const ChainPath path = tensioned_path(spec.chain);
  const std::string why = "spudsim generate-models: default cross-bridge device (src/device/device_geometry.h)";
  write_obj(folder + "/spoon_assembly.obj", spoon_assembly_mesh(spec.spoons.dims),
            why + "; spoon assembly in its chain link's frame (x travel, z outward)");
  const DeviceMeshes meshes = device_meshes(path, spec.spoons.dims, DeviceLayoutDims{}, "III", "I", "II");
  write_obj(folder + "/seed_box.obj", meshes.seed_box, why + "; world frame (x forward, z up)");
  write_obj(folder + "/chain_rack.obj", meshes.chain_rack, why + "; world frame");
  write_obj(folder + "/seed_separator.obj", meshes.seed_separator, why + "; world frame");
  write_obj(folder + "/carrying_box.obj", meshes.carrying_box, why + "; world frame");
  write_obj(folder + "/spoon_guides.obj", meshes.spoon_guides, why + "; world frame");
}

}  // namespace spudsim
