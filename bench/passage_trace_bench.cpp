// `spudsim_bench passage-trace SCENE`: the device's whole run, with each spoon passage counted at a row
// of probes along the chain, from below the top of the rising run, round sprocket I and along the top run
// to the bridging count, instead of at the stage table's four points. At each probe a potato counts if it
// lies in the large or the small spoon's pocket (the sensors' boxes) and moves with the spoon to within
// the sensors' held speed. Where the bed still covers a probe the count includes bed potatoes carried up
// with the spoon; past the bed's surface it is what the spoon holds. The table gives, per probe, the
// share of passages holding none, one, two and more, over the passages collected after --from seconds:
// where the empty spoons appear is where the seeds are lost. The last row is what each spoon holds on
// leaving the bed: at the first step past the first probe at which no potato lies within 40 mm of its
// pockets that neither moves with the spoon nor has ridden in them (a candidate for an honest stage-I
// count, issue #17).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench.h"
#include "io/scene.h"
#include "run/blow_up_guard.h"
#include "run/simulation.h"

namespace spudsim::bench {

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

struct Probe {
  std::string label;
  double coordinate = 0.0;  // chain coordinate of the assembly's trailing joint, m
};

std::vector<Probe> probes_of(const ChainPath& path, double bridge) {
  std::vector<Probe> probes;
  const double start = path.wrap_start("I"), wrap = path.wrap_length("I");
  double sweep = 0.0;
  for (const auto& g : path.segments())
    if (g.kind == ChainPath::Segment::kWrap && path.sprockets()[g.sprocket].name == "I") sweep = std::abs(g.sweep);
  for (double back : {0.30, 0.20, 0.10, path.pitch()})
    probes.push_back({"I - " + std::to_string(int(std::lround(back * 1000))) + " mm", start - back});
  for (double deg = 0.0; deg < sweep / kDegree; deg += 15.0)
    probes.push_back({"round I " + std::to_string(int(deg)) + " deg", start + wrap * deg * kDegree / sweep});
  const double top = start + wrap;
  for (double along = 0.0; top + along < bridge; along += 0.10)
    probes.push_back({"run I-II " + std::to_string(int(std::lround(along * 1000))) + " mm", top + along});
  probes.push_back({"bridging count", bridge});
  return probes;
}

}  // namespace

int passage_trace_main(const std::vector<std::string>& args) {
  std::string path_arg;
  std::vector<std::string> overrides;
  double from = 5.0;
  for (std::size_t i = 0; i < args.size(); ++i) {
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw std::invalid_argument(args[i] + " needs a value");
      return args[++i];
    };
    if (args[i] == "--set")
      overrides.push_back(value());
    else if (args[i] == "--from")
      from = std::stod(value());
    else if (path_arg.empty() && args[i][0] != '-')
      path_arg = args[i];
    else
      throw std::invalid_argument("unknown option '" + args[i] + "'");
  }
  if (path_arg.empty()) throw std::invalid_argument("give a device scene");
  const Scene scene = load_scene(path_arg, overrides);
  if (!scene.device) throw std::invalid_argument(path_arg + ": no device: section");
  const MeteringDevice& device = *scene.device;
  const ChainPath& chain = *device.path;
  const double L = chain.length();
  const std::vector<Probe> probes = probes_of(chain, scene.sensors.stages.bridge);
  const SensorSpec& spec = scene.sensors;

  Simulation sim = Simulation::from_scene(scene);
  // counts[probe][n]: passages (collected after `from`) holding n potatoes (n capped at 3) at the probe.
  std::vector<std::array<int, 4>> counts(probes.size(), {0, 0, 0, 0});
  // On leaving the bed: between the first probe and the bridging count, the first step at which no potato
  // lies in its pockets grown by kBedMargin that neither moves with the spoon now nor has ridden in its
  // pockets since the first probe (those are extras sliding off, not the bed). What it holds then, and
  // where (m of chain past the start of wrap I); passages that never clear are counted apart.
  constexpr double kBedMargin = 0.04;  // m, about half a potato's thickness
  const double window_start = probes.front().coordinate, window_end = spec.stages.bridge;
  std::array<int, 4> on_leaving = {0, 0, 0, 0};
  int never_clear = 0;
  double leaving_at_sum = 0.0;
  std::vector<std::int64_t> cleared_lap(device.spoon_motions.size(), -1000000);
  std::vector<std::int64_t> watched_lap(device.spoon_motions.size(), -1000000);
  std::vector<std::vector<std::uint64_t>> ever_held(device.spoon_motions.size());  // ids, this lap's window
  auto grow = [](const Box3& b, double m) { return Box3{b.lo - Vec3::Constant(m), b.hi + Vec3::Constant(m)}; };
  const Box3 large_near = grow(spec.large_pocket, kBedMargin), small_near = grow(spec.small_pocket, kBedMargin);
  std::string stopped;
  while (sim.world().time() < scene.run.duration - 1e-12) {
    const double before = sim.world().time();
    try {
      sim.step();
    } catch (const BlowUpError& e) {
      stopped = e.what();
      break;
    }
    const World& world = sim.world();
    const double now = world.time();
    for (int k = 0; k < int(device.spoon_motions.size()) && now >= from; ++k) {
      const double joint = device.spoon_motions[k]->trailing_joint_at(now);
      const std::int64_t lap = std::int64_t(std::floor(joint / L));
      const double along = joint - double(lap) * L;
      if (along < window_start) continue;
      if (along > window_end) {  // the window is over: did this lap's passage clear the bed?
        if (watched_lap[k] == lap && cleared_lap[k] != lap) ++never_clear, cleared_lap[k] = lap;
        continue;
      }
      if (watched_lap[k] != lap) ever_held[k].clear();
      watched_lap[k] = lap;
      if (cleared_lap[k] == lap) continue;
      const Pose& pose = world.parts()[device.spoon_parts[k]].pose;
      const Twist twist = device.spoon_motions[k]->twist_at(now);
      const ParticleState& p = world.particles();
      int held = 0, bed = 0;
      for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec3 local = pose.to_local(p.position[i]);
        if (!large_near.contains(local) && !small_near.contains(local)) continue;
        const bool moves_with = moves_with_spoon(spec, twist, p.position[i], p.velocity[i]);
        const bool in_pocket = spec.large_pocket.contains(local) || spec.small_pocket.contains(local);
        std::vector<std::uint64_t>& seen = ever_held[k];
        const bool was_held = std::find(seen.begin(), seen.end(), p.id[i]) != seen.end();
        if (in_pocket && moves_with) {
          ++held;
          if (!was_held) seen.push_back(p.id[i]);
        } else if (!moves_with && !was_held) {
          ++bed;  // not an extra sliding off after riding with the spoon, nor a neighbour's seed riding along
        }
      }
      if (bed > 0) continue;
      cleared_lap[k] = lap;
      ++on_leaving[std::min(held, 3)];
      leaving_at_sum += along - chain.wrap_start("I");
    }
    for (int k = 0; k < int(device.spoon_motions.size()); ++k) {
      const double a = device.spoon_motions[k]->trailing_joint_at(before);
      const double b = device.spoon_motions[k]->trailing_joint_at(now);
      for (std::size_t j = 0; j < probes.size(); ++j) {
        if (std::floor((b - probes[j].coordinate) / L) <= std::floor((a - probes[j].coordinate) / L)) continue;
        // The passage's collect time: when this spoon reaches the top of the rising run on this lap.
        const double to_collect = std::fmod(spec.stages.collect - probes[j].coordinate + 2 * L, L);
        const double collect_time =
            now + (to_collect < 0.5 * L ? to_collect : to_collect - L) / device.spec.chain.speed;
        if (collect_time < from) continue;
        const Pose& pose = world.parts()[device.spoon_parts[k]].pose;
        const Twist twist = device.spoon_motions[k]->twist_at(now);
        const ParticleState& p = world.particles();
        int n = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
          const Vec3 local = pose.to_local(p.position[i]);
          if (!spec.large_pocket.contains(local) && !spec.small_pocket.contains(local)) continue;
          if (!moves_with_spoon(spec, twist, p.position[i], p.velocity[i])) continue;
          ++n;
        }
        ++counts[j][std::min(n, 3)];
      }
    }
  }
  std::printf("passage trace: %s, passages collected from %.1f s to %.1f s\n", path_arg.c_str(), from,
              sim.world().time());
  std::printf("%-22s %6s %7s %7s %7s %7s\n", "probe", "n", "none %", "one %", "two %", "3+ %");
  for (std::size_t j = 0; j < probes.size(); ++j) {
    const auto& c = counts[j];
    const int n = c[0] + c[1] + c[2] + c[3];
    if (n == 0) continue;
    std::printf("%-22s %6d %7.1f %7.1f %7.1f %7.1f\n", probes[j].label.c_str(), n, 100.0 * c[0] / n, 100.0 * c[1] / n,
                100.0 * c[2] / n, 100.0 * c[3] / n);
  }
  const int cleared = on_leaving[0] + on_leaving[1] + on_leaving[2] + on_leaving[3];
  if (cleared > 0)
    std::printf("%-22s %6d %7.1f %7.1f %7.1f %7.1f   (on average %.3f m of chain past the start of wrap I)\n",
                "on leaving the bed", cleared, 100.0 * on_leaving[0] / cleared, 100.0 * on_leaving[1] / cleared,
                100.0 * on_leaving[2] / cleared, 100.0 * on_leaving[3] / cleared, leaving_at_sum / cleared);
  std::printf("passages that did not leave the bed before the bridging count: %d\n", never_clear);
  if (!stopped.empty()) std::printf("stopped by the blow-up guard: %s\n", stopped.c_str());
  return 0;
}

}  // namespace spudsim::bench
