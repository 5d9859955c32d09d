#pragma once
// What a run reports of its impacts (counted by run/impact_recorder.h), for bruising.
//
// results.h5 /impacts (every run; written at the end, replaced by a restart, which restarts the recorder):
//   attribute speed_floor (m/s); one row per clump seen in contact, in id order:
//   id, impacts, part_impacts (of which against a machine part), max_energy J, total_energy J,
//   part_energy J (of which against parts), max_speed m/s (largest normal approach speed)
// summary.json "impacts": the distribution of the per-potato maximum and total energies.
#include <hdf5.h>
#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <vector>

namespace spudsim {

struct ImpactTotals {
  std::uint64_t id = 0;       // persistent clump id
  int impacts = 0;            // with v_n >= speed_floor
  int part_impacts = 0;       // of which against a part
  double max_energy = 0.0;    // J, largest single impact
  double total_energy = 0.0;  // J, sum over impacts
  double part_energy = 0.0;   // J, of which against parts
  double max_speed = 0.0;     // m/s, largest normal approach speed
};

// A run's impacts as recorded: every clump seen in contact, in id order, and the floor below which a
// contact's onset was not counted as an impact.
struct ImpactReport {
  double speed_floor = 0.0;  // m/s
  std::vector<ImpactTotals> totals;
};

void write_impacts_group(hid_t file, const ImpactReport& report);

struct ImpactSummary {
  std::size_t potatoes = 0;        // clumps that had at least one impact
  std::size_t impacts = 0;         // impacts in all (a clump-clump impact counts for both)
  double max_energy = 0.0;         // J, the largest single impact
  double median_max_energy = 0.0;  // J, over potatoes, of each one's largest impact
  double p95_max_energy = 0.0;     // J
  double mean_total_energy = 0.0;  // J per potato
  double part_energy_share = 0.0;  // -, share of all impact energy taken against machine parts
};
// Quantiles by linear interpolation between order statistics (type 7, as R's and numpy's default).
ImpactSummary summarize_impacts(const std::vector<ImpactTotals>& totals);
nlohmann::json impact_summary_json(const ImpactSummary& s, double speed_floor);

}  // namespace spudsim
