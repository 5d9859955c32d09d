#include "experiments/calibration/single_seed_bench.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <vector>

#include "run/blow_up_guard.h"
#include "run/simulation.h"

namespace spudsim {

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;
constexpr double kLeftSpoon = 0.25;  // m from the link's origin: a seed this far has left its spoon

struct Seed {
  int assembly = -1;
  std::uint64_t id = 0;
  double insert_time = 0.0;
  double left_at = -1.0;  // m of chain its spoon had run since the seed was dropped when the seed left it
  bool delivered = false;
  bool stuck = false;  // still on its assembly when the spoon was past the outlet
};

// The templates and weights the scene's fills draw from, or each template once without a fill.
void fill_templates(const Scene& scene, std::vector<int>& templates, std::vector<double>& weights) {
  for (const FillSpec& f : scene.fills) {
    if (f.mix_templates.empty()) {
      templates.push_back(f.template_id);
      weights.push_back(1.0);
    }
    templates.insert(templates.end(), f.mix_templates.begin(), f.mix_templates.end());
    weights.insert(weights.end(), f.mix_weights.begin(), f.mix_weights.end());
  }
  if (templates.empty())
    for (int t = 0; t < int(scene.model.templates.size()); ++t) {
      templates.push_back(t);
      weights.push_back(1.0);
    }
}

// Where chain coordinate s lies: on which wrap or run, and how far into it (deg of wrap, m of run).
struct ChainPlace {
  std::string part;  // "round I", "run I-II"
  bool wrap = false;
  double into = 0.0;
};

ChainPlace place_on_chain(const ChainPath& path, double s) {
  s = std::fmod(s, path.length());
  if (s < 0) s += path.length();
  const std::vector<Sprocket>& sprockets = path.sprockets();
  const auto& segments = path.segments();
  const std::size_t n = segments.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& g = segments[i];
    if (s < g.start || s >= g.start + g.length) continue;
    if (g.kind == ChainPath::Segment::kWrap)
      return {"round " + sprockets[g.sprocket].name, true, std::abs(g.sweep) * (s - g.start) / g.length / kDegree};
    return {"run " + sprockets[segments[(i + n - 1) % n].sprocket].name + "-" +
                sprockets[segments[(i + 1) % n].sprocket].name,
            false, s - g.start};
  }
  return {"?", false, 0.0};
}

// The place in bins of 10 deg of wrap or 0.1 m of run: "round I 40-50 deg", "run I-II 0.2-0.3 m".
std::string binned(const ChainPlace& p) {
  const double step = p.wrap ? 10.0 : 0.1, lo = std::floor(p.into / step) * step;
  char b[96];
  std::snprintf(b, sizeof b, p.wrap ? "%s %.0f-%.0f deg" : "%s %.1f-%.1f m", p.part.c_str(), lo, lo + step);
  return b;
}

}  // namespace

std::string where_on_chain(const ChainPath& path, double s) {
  const ChainPlace p = place_on_chain(path, s);
  char text[96];
  std::snprintf(text, sizeof text, p.wrap ? "%s %.0f deg" : "%s %.2f m", p.part.c_str(), p.into);
  return text;
}

SingleSeedBenchResult run_single_seed_bench(Scene scene, const SingleSeedBenchOptions& o) {
  if (!scene.device) throw std::invalid_argument(scene.file + ": the single-seed bench needs a device: section");
  if (o.spoons < 1) throw std::invalid_argument("single-seed bench: spoons must be at least 1");
  std::vector<int> templates;
  std::vector<double> weights;
  fill_templates(scene, templates, weights);
  scene.fills.clear();
  scene.particles.clear();
  const MeteringDevice& device = *scene.device;
  const ChainPath& path = *device.path;
  const double insert_at = path.wrap_start("III") + path.wrap_length("III") + o.insert_after_iii;
  const double L = path.length();
  // How far a spoon runs from the insertion point to the end of the top run, and to past the outlet
  // (which lies past III, after the insertion point's lap has begun again), but not back to the
  // insertion point, where it gets its next seed.
  auto after_insert = [&](double stage) {
    const double d = std::fmod(stage - insert_at, L);
    return d < 0 ? d + L : d;
  };
  const double bridge_after_insert = after_insert(scene.sensors.stages.bridge);
  double complete_after_insert = after_insert(scene.sensors.stages.complete);
  if (complete_after_insert < bridge_after_insert) complete_after_insert += L;
  complete_after_insert = std::min(complete_after_insert, L - 0.05);

  // Where a seed is dropped, in the link frame: over the large spoon, turned with it when it is tilted.
  const Vec3 drop_point = turned_with_large_spoon(device.spec.spoons.dims, Vec3(0.075, 0.0, 0.08));

  Simulation sim = Simulation::from_scene(scene);
  std::mt19937_64 rng(o.rng_seed);
  std::discrete_distribution<std::size_t> pick(weights.begin(), weights.end());
  std::normal_distribution<double> normal;
  std::vector<Seed> seeds;
  std::map<std::uint64_t, int> seed_of_id;
  const double dt = sim.world().model().dt;
  const double lap_time = L / device.spec.chain.speed;
  double last_insert = 0.0;
  SingleSeedBenchResult result;
  int seeded = 0;
  for (int steps = 1;; ++steps) {
    const double t = sim.world().time();
    // A spoon passing the insertion point gets its seed: 75 mm ahead of the large spoon's rim plane and
    // 80 mm out (drop_point), clear of the spoon in any orientation (a potato's half length is at most 49 mm); it falls
    // onto the spoon as it rises. One seed only: the 130 mm between the rim plane and the back of the
    // assembly ahead hold one potato, and a second placed anywhere else falls off before a bed would let it.
    for (int k = 0; k < int(device.spoon_motions.size()) && seeded < o.spoons; ++k) {
      const ChainLinkMotion& motion = *device.spoon_motions[k];
      if (std::floor((motion.trailing_joint_at(t + dt) - insert_at) / L) <=
          std::floor((motion.trailing_joint_at(t) - insert_at) / L))
        continue;
      ++seeded;
      ClumpInit c;
      c.template_id = templates[pick(rng)];
      c.pose.position = motion.pose_at(t).to_world(drop_point);
      c.pose.orientation = Quat(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
      c.velocity = motion.twist_at(t).velocity_at(c.pose.position);
      const int index = sim.world().add_clump(c);
      Seed s;
      s.assembly = k;
      s.id = sim.world().particles().id[index];
      s.insert_time = t;
      seed_of_id[s.id] = int(seeds.size());
      seeds.push_back(s);
      last_insert = t;
    }
    try {
      sim.step();
    } catch (const BlowUpError& e) {
      result.blow_up = e.what();  // a pinch: the seeds followed so far are reported
      break;
    }
    // Every 10 steps: a seed that has left its spoon before the end of the top run is lost, and a seed
    // still on its assembly when the spoon is past the outlet is stuck (the next lap's seed would meet it,
    // a pinch). Both are taken out, so that lost seeds do not gather into a bed.
    if (steps % 10 == 0) {
      const ParticleState& p = sim.world().particles();
      std::vector<int> lost;
      for (std::size_t i = 0; i < p.size(); ++i) {
        auto it = seed_of_id.find(p.id[i]);
        if (it == seed_of_id.end()) continue;
        Seed& s = seeds[it->second];
        const ChainLinkMotion& motion = *device.spoon_motions[s.assembly];
        const double travelled = motion.trailing_joint_at(sim.world().time()) - motion.trailing_joint_at(s.insert_time);
        if (travelled > complete_after_insert) {
          s.stuck = true;
          lost.push_back(int(i));
        } else if (s.left_at < 0.0 && travelled <= bridge_after_insert &&
                   sim.world().parts()[device.spoon_parts[s.assembly]].pose.to_local(p.position[i]).norm() >
                       kLeftSpoon) {
          s.left_at = travelled;
          lost.push_back(int(i));
        }
      }
      if (!lost.empty()) sim.world().remove_clumps(lost);
    }
    if (seeded >= o.spoons && sim.world().time() > last_insert + 0.9 * lap_time) break;
  }

  const MeteringSensors& sensors = *sim.sensors();
  for (const Delivery& d : sensors.deliveries()) {
    auto it = seed_of_id.find(d.id);
    if (it != seed_of_id.end()) seeds[it->second].delivered = true;
  }
  result.seeds = int(seeds.size());
  for (const Seed& s : seeds) {
    if (s.delivered) {
      ++result.delivered;
      continue;
    }
    const std::string where = s.stuck            ? "stuck on the assembly past the outlet"
                              : s.left_at >= 0.0 ? binned(place_on_chain(path, insert_at + s.left_at))
                                                 : "after the top run (or in flight at the end)";
    ++result.lost_where[where];
  }
  // The stage table of the seeded passages, and what each delivered.
  for (const PassageRecord& r : sensors.passages()) {
    if (!r.complete || r.held[0] < 0) continue;
    const bool seeded_passage = std::any_of(seeds.begin(), seeds.end(), [&](const Seed& s) {
      return s.assembly == r.assembly && r.collect_time > s.insert_time && r.collect_time < s.insert_time + lap_time;
    });
    if (!seeded_passage) continue;
    ++result.passages;
    for (int j = 0; j < 4; ++j) result.held[j] += r.held[j] > 0;
    result.single += r.held[3] == 1;
    result.missed += r.held[3] == 0;
    result.multiple += r.held[3] > 1;
  }
  return result;
}

}  // namespace spudsim
