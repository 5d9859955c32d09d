// `spudsim_bench bridging SCENE`: the single-seed bench of a device scene
// (experiments/calibration/single_seed_bench.h), printed as a table and one JSON line.
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench.h"
#include "experiments/calibration/single_seed_bench.h"
#include "io/scene.h"

namespace spudsim::bench {

int bridging_main(const std::vector<std::string>& args) {
  std::string scene_path;
  std::vector<std::string> overrides;
  SingleSeedBenchOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw std::invalid_argument(args[i] + " needs a value");
      return args[++i];
    };
    if (args[i] == "--spoons")
      o.spoons = std::stoi(value());
    else if (args[i] == "--rng")
      o.rng_seed = std::stoull(value());
    else if (args[i] == "--set")
      overrides.push_back(value());
    else if (args[i] == "--insert-after-iii")
      o.insert_after_iii = std::stod(value());
    else if (scene_path.empty() && args[i][0] != '-')
      scene_path = args[i];
    else
      throw std::invalid_argument("unknown option '" + args[i] + "'");
  }
  if (scene_path.empty()) throw std::invalid_argument("give a device scene");
  const SingleSeedBenchResult r = run_single_seed_bench(load_scene(scene_path, overrides), o);
  std::printf("single-seed bench: %s, %d seeds, %d complete seeded passages\n", scene_path.c_str(), r.seeds,
              r.passages);
  const double per = r.passages > 0 ? 100.0 / r.passages : 0.0;
  std::printf("  passages delivering one seed %d (%.1f %%), none %d (%.1f %%), more %d (%.1f %%)\n", r.single,
              r.single * per, r.missed, r.missed * per, r.multiple, r.multiple * per);
  std::printf("  passages holding a seed at stage I %d, II %d, III %d, IV %d; seeds delivered %d of %d\n", r.held[0],
              r.held[1], r.held[2], r.held[3], r.delivered, r.seeds);
  for (const auto& [where, n] : r.lost_where) std::printf("  left its spoon %s: %d\n", where.c_str(), n);
  if (!r.blow_up.empty()) std::printf("  stopped by the blow-up guard: %s\n", r.blow_up.c_str());
  std::printf(
      "{\"passages\": %d, \"single\": %d, \"missed\": %d, \"multiple\": %d, \"seeds\": %d, \"delivered\": %d, "
      "\"blow_up\": %s}\n",
      r.passages, r.single, r.missed, r.multiple, r.seeds, r.delivered, r.blow_up.empty() ? "false" : "true");
  return 0;
}

}  // namespace spudsim::bench
