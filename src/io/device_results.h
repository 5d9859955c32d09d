#pragma once
// What a metering run reports, beside the particle frames: the device group of results.h5 and summary.json
// (the indices a user reads first). The XDMF sidecar that every run writes is io/xdmf_writer.h's.
//
// results.h5 /device (written at the end of a run, replaced by a restart, which restarts the sensors):
//   attributes chain_speed (m/s), forward_speed (m/s), spacing (m of chain), theoretical_spacing (m on
//   the ground), lost (potatoes that left the device other than through the outlet)
//   passages/   assembly (n), lap (n), collect_time (n) s, held (n x 4): seeds after stages I collecting,
//               II bridging, III carrying, IV throwing (-1: not counted), complete (n): 1 when IV is final
//   deliveries/ id, passage (-1: not seen in a carrying cell), time s, position (n x 3) m,
//               velocity (n x 3) m/s at the outlet plane, landing_time s, ground_x m
//   activity/   time s, count, mean_speed m/s, mean_angular_speed rad/s of the potatoes in the zone,
//               bulk_density kg/m^3 in the bulk density zone
//   clearing/   time s, entries (potatoes entering the clearing zone since the previous sample)
//   loads/      time s, force (s x parts x 3) N, torque (s x parts x 3) N m, drive_torque N m, drive_power W
#include <string>

#include <hdf5.h>

#include "device/metering_sensors.h"
#include "io/impact_results.h"
#include "io/scene.h"

namespace spudsim {

void write_device_group(hid_t file, const MeteringSensors& sensors);

struct RunTotals {
  double wall_seconds = 0.0;
  StageTimes stages;            // s per stage of World::step, summed over this run (or restart)
  CollisionCounters collision;  // list rebuilds and pair tests, over this run (or restart)
  std::uint64_t steps = 0;
  bool interrupted = false;
  GuardExtremes guard;  // the blow-up guard's largest speed, overlap and step travel
};

// summary.json: scene, seed, version, wall time; the stage table's totals; D, M1 and multiple rate of the
// complete passages (Eqs 20-21) with a block-bootstrap 95 % interval (one run cannot give a replicate
// interval: `spudsim sweep` runs replicates); mean seeds picked per large spoon; empty spoons after
// collecting and after bridging per 32 passages (the paper's misses among 32); the bed's bulk density
// at t = 1 s; the ISO 7256-1 spacing indices of the landing positions; with `impacts`, the distribution
// of the impact energies the potatoes received (impact_results.h).
void write_summary_json(const std::string& path, const Scene& scene, const MeteringSensors& sensors,
                        const RunTotals& totals, const ImpactReport* impacts = nullptr);

}  // namespace spudsim
