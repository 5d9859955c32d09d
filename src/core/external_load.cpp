#include "core/external_load.h"

#include <algorithm>

namespace spudsim {

double ExternalLoad::magnitude_at(double time) const {
  if (time < from) return 0.0;
  return std::min(initial_force + rate * (time - from), max_force);
}

void apply_external_loads(const std::vector<ExternalLoad>& loads, double time, ParticleState& p) {
  if (loads.empty()) return;
  for (const ExternalLoad& load : loads) {
    // A linear search: ids are not sorted by index (fill entries take ids from reserved blocks, pass by
    // pass), and loads are few (a device's pull), so no map is kept beside the state.
    const auto it = std::find(p.id.begin(), p.id.end(), load.clump_id);
    if (it == p.id.end()) continue;
    const std::size_t i = std::size_t(it - p.id.begin());
    const Vec3 force = load.magnitude_at(time) * load.direction;
    p.force[i] += force;
    const Vec3 lever = load.at_world_height ? Vec3(0.0, 0.0, load.world_height - p.position[i].z())
                                            : Vec3(p.orientation[i] * load.body_point);
    p.torque[i] += lever.cross(force);
  }
}

}  // namespace spudsim
