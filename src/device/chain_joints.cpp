#include "device/chain_joints.h"

namespace spudsim {

std::vector<Vec3> chain_joints(const MeteringDevice& device, double t) {
  const ChainSpec& chain = device.spec.chain;
  const double moved = device.drive->coordinate(t);
  std::vector<Vec3> out;
  out.reserve(std::size_t(chain.links));
  for (int j = 0; j < chain.links; ++j) {
    const Vec2 p = device.path->at(j * chain.pitch + moved).position;  // (u, w) in the chain plane
    out.push_back(chain.plane_origin + Vec3(p.x(), 0.0, p.y()));       // chain_link_motion.h's mapping
  }
  return out;
}

}  // namespace spudsim
