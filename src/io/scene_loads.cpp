// `loads:` section: prescribed forces on single clumps (core/external_load.h), e.g. the pull of the
// sliding-friction device.
#include <cmath>

#include "io/scene_sections.h"

namespace spudsim {

std::vector<ExternalLoad> read_loads(const Field& loads, std::uint64_t reserved_ids) {
  std::vector<ExternalLoad> out;
  for (const Field& f : loads.items()) {
    f.allow_only({"clump", "direction", "rate", "from", "initial", "max", "at", "at_height"});
    ExternalLoad load;
    const Field clump = f.at("clump");
    const long long id = clump.integer();
    // Ids: particles: in file order, then each fill: entry's block of `count` (top-up clumps come later
    // and are not addressable here: they do not exist when the scene is read).
    if (id < 0 || std::uint64_t(id) >= reserved_ids)
      clump.fail("expected the id of a clump the scene creates (0.." + std::to_string(std::int64_t(reserved_ids) - 1) +
                 ": particles: in order, then each fill: entry's count), got " + std::to_string(id));
    load.clump_id = std::uint64_t(id);
    const Field direction = f.at("direction");
    const Vec3 d = direction.vec3();
    if (!(d.norm() > 0.0)) direction.fail("expected a non-zero direction [x, y, z]");
    load.direction = d.normalized();
    load.rate = f.at("rate").non_negative();                                                  // N/s
    if (const auto from = f.get("from")) load.from = from->non_negative();                    // s
    if (const auto initial = f.get("initial")) load.initial_force = initial->non_negative();  // N
    if (const auto max = f.get("max")) {
      load.max_force = max->non_negative();  // N
      if (load.max_force < load.initial_force)
        max->fail("expected max >= initial (" + std::to_string(load.initial_force) + " N)");
    }
    if (const auto at = f.get("at")) load.body_point = at->vec3();  // m, body frame
    if (const auto h = f.get("at_height")) {
      if (f.has("at")) h->fail("expected one of at (a body point) or at_height (a world height), not both");
      load.at_world_height = true;
      load.world_height = h->number();  // m, world z
    }
    if (load.rate == 0.0 && load.initial_force == 0.0)
      f.at("rate").fail("expected a load that is not zero for ever: rate > 0 or initial > 0");
    out.push_back(load);
  }
  return out;
}

}  // namespace spudsim
