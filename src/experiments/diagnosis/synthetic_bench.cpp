#include "experiments/diagnosis/synthetic_bench.h"

#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "experiments/diagnosis/effect_library.h"
#include "experiments/diagnosis/simulated_run.h"
#include "io/scene.h"

namespace spudsim {
namespace fs = std::filesystem;

namespace {

constexpr std::uint64_t kFirstBenchSeed = 1000000000ull;  // far above any diagnosis' seeds

std::string number(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

}  // namespace

std::vector<SweepJob> plan_synthetic_bench(const SyntheticBenchSpec& spec) {
  if (spec.conditions.empty()) throw std::invalid_argument("synthetic bench: no conditions");
  if (spec.runs < 1) throw std::invalid_argument("synthetic bench: runs must be >= 1");
  if (spec.out_dir.empty()) throw std::invalid_argument("synthetic bench: no output folder");
  if (!spec.effect.empty()) {
    library_effect(spec.effect);  // throws for an unknown name
    if (!(spec.magnitude > 0.0))
      throw std::invalid_argument("synthetic bench: " + spec.effect + " needs a magnitude > 0");
  }
  std::vector<SweepJob> plan;
  for (std::size_t c = 0; c < spec.conditions.size(); ++c) {
    const ConditionData& cond = spec.conditions[c];
    if (!(cond.chain_speed > 0.0))
      throw std::invalid_argument("synthetic bench: condition " + cond.name + ": chain speed > 0 needed");
    std::vector<std::string> overrides = condition_overrides(cond);
    overrides.insert(overrides.end(), spec.extra_overrides.begin(), spec.extra_overrides.end());
    const Scene scene = load_scene(spec.scene, overrides);
    if (!scene.device)
      throw std::invalid_argument(spec.scene + ": no device: section; a bench needs a metering device");
    if (!spec.effect.empty()) {
      const std::vector<std::string> effect = library_effect(spec.effect).overrides(spec.magnitude, scene);
      overrides.insert(overrides.end(), effect.begin(), effect.end());
    }
    const Scene with_effect = load_scene(spec.scene, overrides);  // throws SceneError naming the key
    if (!spec.restart.empty()) check_restart(spec.restart, with_effect, cond.name, spec.runs);
    for (int r = 0; r < spec.runs; ++r) {
      SweepJob j;
      j.index = plan.size();
      j.value = cond.name;
      j.replicate = r;
      j.seed = kFirstBenchSeed + 1000 * spec.seed + plan.size();
      j.overrides = overrides;
      j.overrides.push_back("simulation.seed=" + std::to_string(j.seed));
      j.out_dir = (fs::path(spec.out_dir) / ("condition" + std::to_string(c)) / ("run" + std::to_string(r))).string();
      j.log_path = j.out_dir + "/log.txt";
      j.restart = spec.restart;
      plan.push_back(std::move(j));
    }
  }
  return plan;
}

Measurements generate_synthetic_bench(const SyntheticBenchSpec& spec, const SweepRunOptions& options) {
  const std::vector<SweepJob> plan = plan_synthetic_bench(spec);
  const std::vector<JobResult> results = run_jobs(spec.scene, plan, spec.jobs, options);
  Measurements m;
  m.file = "(synthetic)";
  m.conditions = spec.conditions;
  for (ConditionData& c : m.conditions) c.runs.clear();
  std::size_t k = 0;
  for (std::size_t c = 0; c < spec.conditions.size(); ++c)
    for (int r = 0; r < spec.runs; ++r, ++k) {
      if (results[k].status != JobStatus::kOk)
        throw std::runtime_error("synthetic bench: run " + plan[k].out_dir + " " + to_string(results[k].status) +
                                 " (log " + plan[k].log_path + ")");
      RunCounts run = read_simulated_run(plan[k].out_dir + "/results.h5").run;
      if (!spec.stage_counts)
        for (PassageCounts& p : run.passages) p.held = {-1, -1, -1, p.held[3]};
      m.conditions[c].runs.push_back(std::move(run));
    }
  return m;
}

std::string measurements_yaml(const Measurements& m, bool stage_counts, const std::string& note) {
  std::ostringstream y;
  std::istringstream lines(note);
  for (std::string line; std::getline(lines, line);) y << "# " << line << "\n";
  y << "conditions:\n";
  auto list = [&](const RunCounts& run, int stage) {
    std::string s = "[";
    for (std::size_t i = 0; i < run.passages.size(); ++i)
      s += (i ? ", " : "") + std::to_string(run.passages[i].held[std::size_t(stage)]);
    return s + "]";
  };
  for (const ConditionData& c : m.conditions) {
    y << "  - name: " << c.name << "\n    chain_speed: " << number(c.chain_speed) << "\n";
    if (c.forward_speed) y << "    forward_speed: " << number(*c.forward_speed) << "\n";
    if (c.fill_level) y << "    fill_level: " << number(*c.fill_level) << "\n";
    if (c.lot != PotatoLot::unspecified)
      y << "    lot: " << (c.lot == PotatoLot::washed ? "washed" : "with_soil") << "\n";
    y << "    runs:\n";
    for (const RunCounts& run : c.runs) {
      y << "      - outlet: " << list(run, 3) << "\n";
      if (stage_counts)
        y << "        stages: {collecting: " << list(run, 0) << ", bridging: " << list(run, 1)
          << ", carrying: " << list(run, 2) << "}\n";
      if (!run.spacings.empty()) {
        y << "        spacings: [";
        for (std::size_t i = 0; i < run.spacings.size(); ++i) y << (i ? ", " : "") << number(run.spacings[i]);
        y << "]\n";
      }
      if (run.zone_velocity)
        y << "        zone_velocity: {mean: " << number(run.zone_velocity->mean)
          << ", sd: " << number(run.zone_velocity->sd) << "}\n";
    }
  }
  return y.str();
}

}  // namespace spudsim
