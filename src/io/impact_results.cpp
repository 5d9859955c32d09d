#include "io/impact_results.h"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "io/hdf5_handle.h"

namespace spudsim {
namespace {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double h = q * double(v.size() - 1);
  const std::size_t lo = std::size_t(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - double(lo)) * (v[hi] - v[lo]);
}

}  // namespace

void write_impacts_group(hid_t file, const ImpactReport& report) {
  if (link_exists(file, "impacts") && H5Ldelete(file, "impacts", H5P_DEFAULT) < 0)
    throw Hdf5Error("HDF5: cannot replace the impacts group");
  const H5Id g = create_group(file, "impacts");
  write_attribute(g.get(), "speed_floor", report.speed_floor);
  const std::vector<ImpactTotals>& t = report.totals;
  const hsize_t n = t.size();
  std::vector<std::uint64_t> id;
  std::vector<std::int32_t> impacts, part_impacts;
  std::vector<double> max_energy, total_energy, part_energy, max_speed;
  for (const ImpactTotals& x : t) {
    id.push_back(x.id);
    impacts.push_back(x.impacts);
    part_impacts.push_back(x.part_impacts);
    max_energy.push_back(x.max_energy);
    total_energy.push_back(x.total_energy);
    part_energy.push_back(x.part_energy);
    max_speed.push_back(x.max_speed);
  }
  write_uint64s(g.get(), "id", id.data(), {n}, "-");
  write_int32s(g.get(), "impacts", impacts.data(), {n}, "-");
  write_int32s(g.get(), "part_impacts", part_impacts.data(), {n}, "-");
  write_doubles(g.get(), "max_energy", max_energy.data(), {n}, "J");
  write_doubles(g.get(), "total_energy", total_energy.data(), {n}, "J");
  write_doubles(g.get(), "part_energy", part_energy.data(), {n}, "J");
  write_doubles(g.get(), "max_speed", max_speed.data(), {n}, "m/s");
}

ImpactSummary summarize_impacts(const std::vector<ImpactTotals>& totals) {
  ImpactSummary s;
  std::vector<double> maxima, sums;
  double all = 0.0, parts = 0.0;
  for (const ImpactTotals& t : totals) {
    if (t.impacts == 0) continue;
    ++s.potatoes;
    s.impacts += std::size_t(t.impacts);
    s.max_energy = std::max(s.max_energy, t.max_energy);
    maxima.push_back(t.max_energy);
    sums.push_back(t.total_energy);
    all += t.total_energy;
    parts += t.part_energy;
  }
  if (s.potatoes == 0) return s;
  s.median_max_energy = quantile(maxima, 0.5);
  s.p95_max_energy = quantile(maxima, 0.95);
  // Both are of what the potatoes received: a potato-potato impact is credited to each of the two.
  s.mean_total_energy = all / double(s.potatoes);
  s.part_energy_share = all > 0.0 ? parts / all : 0.0;
  return s;
}

nlohmann::json impact_summary_json(const ImpactSummary& s, double speed_floor) {
  return {{"speed_floor_m_s", speed_floor},
          {"potatoes_hit", s.potatoes},
          {"impacts", s.impacts},
          {"max_energy_J", s.max_energy},
          {"median_max_energy_J", s.median_max_energy},
          {"p95_max_energy_J", s.p95_max_energy},
          {"mean_total_energy_J", s.mean_total_energy},
          {"part_energy_share", s.part_energy_share}};
}

}  // namespace spudsim
