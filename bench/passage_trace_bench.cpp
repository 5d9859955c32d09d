// `spudsim_bench passage-trace SCENE`: the device's whole run, with each spoon passage counted at a row
// of probes along the chain, from below the top of the rising run, round sprocket I and along the top run
// to the bridging count, instead of at the stage table's four points. At each probe a potato counts if it
// lies in the large or the small spoon's pocket (the sensors' boxes) and moves with the spoon to within
// the sensors' held speed. Where the bed still covers a probe the count includes bed potatoes carried up
// with the spoon; past the bed's surface it is what the spoon holds. The table gives, per probe, the
// share of passages holding none, one, two and more, over the passages collected after --from seconds:
// where the empty spoons appear is where the seeds are lost.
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
          if (spec.held_relative_speed > 0.0 &&
              (p.velocity[i] - twist.velocity_at(p.position[i])).norm() >= spec.held_relative_speed)
            continue;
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
  if (!stopped.empty()) std::printf("stopped by the blow-up guard: %s\n", stopped.c_str());
  return 0;
}

}  // namespace spudsim::bench
