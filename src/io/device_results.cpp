#include "io/device_results.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "device/metering_indices.h"
#include "device/spacing_indices.h"
#include "io/hdf5_handle.h"
#include "io/impact_results.h"
#include "io/version.h"

namespace spudsim {
namespace {

hsize_t n_of(std::size_t n) { return hsize_t(n); }

void write_vec3s(hid_t group, const std::string& name, const std::vector<Vec3>& v, const std::string& units) {
  std::vector<double> flat;
  flat.reserve(3 * v.size());
  for (const Vec3& x : v) flat.insert(flat.end(), {x.x(), x.y(), x.z()});
  write_doubles(group, name, flat.data(), {n_of(v.size()), 3}, units);
}

template <typename Record, typename Get>
std::vector<double> column(const std::vector<Record>& records, Get get) {
  std::vector<double> out;
  out.reserve(records.size());
  for (const Record& r : records) out.push_back(double(get(r)));
  return out;
}

template <typename Record, typename Get>
std::vector<std::int32_t> int_column(const std::vector<Record>& records, Get get) {
  std::vector<std::int32_t> out;
  out.reserve(records.size());
  for (const Record& r : records) out.push_back(std::int32_t(get(r)));
  return out;
}

void doubles(hid_t g, const std::string& name, const std::vector<double>& v, const std::string& units) {
  write_doubles(g, name, v.data(), {n_of(v.size())}, units);
}
void ints(hid_t g, const std::string& name, const std::vector<std::int32_t>& v) {
  write_int32s(g, name, v.data(), {n_of(v.size())}, "-");
}

double theoretical_spacing(const MeteringDevice& device) {
  // Ground distance the machine travels while the chain moves one assembly spacing.
  return device.forward_speed() * device.spacing() / device.spec.chain.speed;
}

}  // namespace

void write_device_group(hid_t file, const MeteringSensors& sensors) {
  if (link_exists(file, "device") && H5Ldelete(file, "device", H5P_DEFAULT) < 0)
    throw Hdf5Error("HDF5: cannot replace the device group");
  const H5Id device = create_group(file, "device");
  const MeteringDevice& d = sensors.device();
  write_attribute(device.get(), "chain_speed", d.spec.chain.speed);
  write_attribute(device.get(), "forward_speed", d.forward_speed());
  write_attribute(device.get(), "spacing", d.spacing());
  write_attribute(device.get(), "theoretical_spacing", theoretical_spacing(d));
  write_attribute(device.get(), "lost", std::uint64_t(sensors.lost()));

  const auto& passages = sensors.passages();
  {
    const H5Id g = create_group(device.get(), "passages");
    ints(g.get(), "assembly", int_column(passages, [](const PassageRecord& r) { return r.assembly; }));
    ints(g.get(), "lap", int_column(passages, [](const PassageRecord& r) { return r.lap; }));
    doubles(g.get(), "collect_time", column(passages, [](const PassageRecord& r) { return r.collect_time; }), "s");
    std::vector<std::int32_t> held;
    for (const PassageRecord& r : passages) held.insert(held.end(), r.held, r.held + 4);
    write_int32s(g.get(), "held", held.data(), {n_of(passages.size()), 4}, "-");
    ints(g.get(), "complete", int_column(passages, [](const PassageRecord& r) { return r.complete ? 1 : 0; }));
  }
  const auto& deliveries = sensors.deliveries();
  {
    const H5Id g = create_group(device.get(), "deliveries");
    std::vector<std::uint64_t> ids;
    for (const Delivery& x : deliveries) ids.push_back(x.id);
    write_uint64s(g.get(), "id", ids.data(), {n_of(ids.size())}, "-");
    ints(g.get(), "passage", int_column(deliveries, [](const Delivery& x) { return x.passage; }));
    doubles(g.get(), "time", column(deliveries, [](const Delivery& x) { return x.time; }), "s");
    std::vector<Vec3> pos, vel;
    for (const Delivery& x : deliveries) {
      pos.push_back(x.position);
      vel.push_back(x.velocity);
    }
    write_vec3s(g.get(), "position", pos, "m");
    write_vec3s(g.get(), "velocity", vel, "m/s");
    doubles(g.get(), "landing_time", column(deliveries, [](const Delivery& x) { return x.landing_time; }), "s");
    doubles(g.get(), "ground_x", column(deliveries, [](const Delivery& x) { return x.ground_x; }), "m");
  }
  {
    const H5Id g = create_group(device.get(), "activity");
    const auto& a = sensors.activity();
    doubles(g.get(), "time", column(a, [](const ActivitySample& s) { return s.time; }), "s");
    ints(g.get(), "count", int_column(a, [](const ActivitySample& s) { return s.count; }));
    doubles(g.get(), "mean_speed", column(a, [](const ActivitySample& s) { return s.mean_speed; }), "m/s");
    doubles(g.get(), "mean_angular_speed", column(a, [](const ActivitySample& s) { return s.mean_angular_speed; }),
            "rad/s");
    doubles(g.get(), "bulk_density", column(a, [](const ActivitySample& s) { return s.bulk_density; }), "kg/m^3");
  }
  {
    const H5Id g = create_group(device.get(), "clearing");
    const auto& c = sensors.clearing();
    doubles(g.get(), "time", column(c, [](const ClearingSample& s) { return s.time; }), "s");
    ints(g.get(), "entries", int_column(c, [](const ClearingSample& s) { return s.entries; }));
  }
  {
    const H5Id g = create_group(device.get(), "loads");
    const auto& l = sensors.loads();
    doubles(g.get(), "time", column(l, [](const LoadSample& s) { return s.time; }), "s");
    const std::size_t parts = l.empty() ? 0 : l.front().force.size();
    std::vector<double> f, t;
    for (const LoadSample& s : l)
      for (std::size_t p = 0; p < parts; ++p) {
        f.insert(f.end(), {s.force[p].x(), s.force[p].y(), s.force[p].z()});
        t.insert(t.end(), {s.torque[p].x(), s.torque[p].y(), s.torque[p].z()});
      }
    write_doubles(g.get(), "force", f.data(), {n_of(l.size()), n_of(parts), 3}, "N");
    write_doubles(g.get(), "torque", t.data(), {n_of(l.size()), n_of(parts), 3}, "N m");
    doubles(g.get(), "drive_torque", column(l, [](const LoadSample& s) { return s.drive_torque; }), "N m");
    doubles(g.get(), "drive_power", column(l, [](const LoadSample& s) { return s.drive_power; }), "W");
  }
}

void write_summary_json(const std::string& path, const Scene& scene, const MeteringSensors& sensors,
                        const RunTotals& totals, const ImpactReport* impacts) {
  nlohmann::ordered_json j;
  j["scene"] = scene.file;
  j["seed"] = scene.run.seed;
  j["spudsim_version"] = kVersion;
  j["wall_time_s"] = totals.wall_seconds;
  j["stage_seconds"] = {{"kinematics", totals.stages.kinematics},
                        {"collision", totals.stages.collision},
                        {"contact_law", totals.stages.contact_law},
                        {"integration", totals.stages.integration}};
  j["steps"] = totals.steps;
  j["collision_counts"] = {{"list_rebuilds", totals.collision.rebuilds},
                           {"partial_list_rebuilds", totals.collision.partial_rebuilds},
                           {"clumps_rebuilt", totals.collision.clumps_rebuilt},
                           {"part_list_refreshes", totals.collision.part_refreshes},
                           {"sphere_pair_tests", totals.collision.sphere_pair_tests},
                           {"sphere_part_pair_tests", totals.collision.wall_pair_tests},
                           {"sphere_triangle_tests", totals.collision.triangle_tests}};
  j["interrupted"] = totals.interrupted;
  j["guard"] = {{"largest_speed", totals.guard.speed},
                {"largest_overlap_fraction", totals.guard.overlap_fraction},
                {"largest_step_travel_fraction", totals.guard.step_travel_fraction},
                {"max_speed", scene.run.guard.max_speed},
                {"max_overlap", scene.run.guard.max_overlap},
                {"max_step_travel", scene.run.guard.max_step_travel}};
  j["chain_speed"] = sensors.device().spec.chain.speed;
  j["forward_speed"] = sensors.device().forward_speed();

  int counted[4] = {0, 0, 0, 0};
  int empty[4] = {0, 0, 0, 0};
  double sums[4] = {0, 0, 0, 0};
  int complete = 0;
  for (const PassageRecord& r : sensors.passages()) {
    if (r.complete) ++complete;
    for (int s = 0; s < 4; ++s)
      if (r.held[s] >= 0 && (s < 3 || r.complete)) {
        ++counted[s];
        sums[s] += r.held[s];
        if (r.held[s] == 0) ++empty[s];
      }
  }
  const char* names[4] = {"collecting", "bridging", "carrying", "throwing"};
  nlohmann::ordered_json stages;
  for (int s = 0; s < 4; ++s)
    stages[names[s]] = {{"passages", counted[s]},
                        {"seeds", sums[s]},
                        {"mean_per_passage", counted[s] > 0 ? sums[s] / counted[s] : 0.0}};
  j["passages"] = sensors.passages().size();
  j["complete_passages"] = complete;
  j["stage_totals"] = stages;
  j["mean_picked_per_large_spoon"] = counted[0] > 0 ? sums[0] / counted[0] : 0.0;
  // The paper's "misses among 32 sampling points" (Figs 13, 15, 17, 18): empty spoons after collecting
  // (picks) and after bridging and clearing, scaled to 32 passages.
  if (counted[0] > 0) j["missing_per_32_after_collecting"] = 32.0 * empty[0] / counted[0];
  if (counted[1] > 0) j["missing_per_32_after_bridging"] = 32.0 * empty[1] / counted[1];
  // Where each complete passage's miss arose (metering_sensors.h): the stage to look at first.
  const MissesByStage misses = misses_by_stage(sensors.passages());
  j["misses_by_stage"] = {{"collecting", misses.collecting},
                          {"bridging", misses.bridging},
                          {"carrying", misses.carrying},
                          {"throwing", misses.throwing}};
  // Bulk density of the bed: the first sample at or after t = 1 s (settled; the paper fills within 1 s).
  for (const ActivitySample& a : sensors.activity())
    if (a.time >= 1.0 - 1e-9) {
      j["bulk_density_kg_m3"] = a.bulk_density;
      j["bulk_density_time_s"] = a.time;
      break;
    }
  j["deliveries"] = sensors.deliveries().size();
  // Strays: deliveries seen in no spoon's carrying cell (passage -1), potatoes that reached the outlet
  // outside a spoon. The device fidelity issue (#17) wants none; D counts only the passages' seeds.
  // Deliveries carried by a passage that began before the sensors (at t = 0 or a restart) are counted apart.
  std::size_t strays = 0, before_sensors = 0;
  for (const Delivery& d : sensors.deliveries()) {
    strays += d.passage == -1 ? 1 : 0;
    before_sensors += d.passage == kPassageBeforeSensors ? 1 : 0;
  }
  j["strays"] = strays;
  j["deliveries_before_sensors"] = before_sensors;
  j["lost"] = sensors.lost();
  if (impacts != nullptr) j["impacts"] = impact_summary_json(summarize_impacts(impacts->totals), impacts->speed_floor);

  const std::vector<int> seeds = sensors.delivered_per_passage();
  j["seeds_per_passage"] = seeds;
  // Rates from less than one chain lap of passages say little (a 3 s run: D 0 %, interval [0, 0], from one
  // passage), and the interval's blocks are laps: below one, "not enough passages" instead of a rate.
  const int lap = sensors.device().spec.spoons.count;
  nlohmann::ordered_json warnings = nlohmann::ordered_json::array();
  if (int(seeds.size()) < lap) {
    const std::string why = "not enough passages: " + std::to_string(seeds.size()) +
                            " complete, fewer than one chain lap (" + std::to_string(lap) +
                            "); D, M1 and their intervals need at least one (run longer: simulation.duration)";
    j["rates"] = why;
    warnings.push_back(why);
  }
  if (strays > 0)
    warnings.push_back(std::to_string(strays) + " of " + std::to_string(sensors.deliveries().size()) +
                       " deliveries were strays: potatoes that reached the outlet outside any spoon (passage -1 in "
                       "/device/deliveries); D counts only the spoons' seeds");
  j["warnings"] = warnings;
  if (int(seeds.size()) >= lap && !seeds.empty()) {
    const RunRates rates = run_rates(seeds);
    j["D"] = rates.single_rate;
    j["M1"] = rates.missing_rate;
    j["multiple"] = rates.multiple_rate;
    BlockBootstrapOptions options;
    options.block_length = std::min<int>(12, int(seeds.size()));  // one chain lap of passages per block
    options.seed = scene.run.seed;
    const BlockBootstrapResult boot = block_bootstrap_interval(seeds, options);
    j["interval_method"] = "moving-block bootstrap within the run, block = one chain lap (12 passages), 95 %";
    j["D_interval"] = {boot.single.lower, boot.single.upper};
    j["M1_interval"] = {boot.missing.lower, boot.missing.upper};
    j["multiple_interval"] = {boot.multiple.lower, boot.multiple.upper};
  }
  std::vector<double> ground;
  for (const Delivery& d : sensors.deliveries()) ground.push_back(d.ground_x);
  if (ground.size() >= 2) {
    const double x_ref = theoretical_spacing(sensors.device());
    const SpacingIndices s = spacing_indices(ground, x_ref);
    j["theoretical_spacing_m"] = x_ref;
    j["miss_index"] = s.miss_index;
    j["multiple_index"] = s.multiple_index;
    j["quality_of_feed_index"] = s.quality_of_feed;
    if (std::isfinite(s.precision)) j["precision"] = s.precision;
  }
  std::ofstream out(path);
  out << j.dump(2) << "\n";
  if (!out) throw std::runtime_error(path + ": cannot write the run summary");
}

}  // namespace spudsim
