#pragma once
// Synthetic bench data with a withheld effect (issue #6, "Checked on data whose effect is withheld"):
// spudsim itself, with one effect of the library (or none) at a magnitude, run at each condition with
// seeds the diagnosis never uses (from 10^9 + 1000 x `seed`; a diagnosis' seeds start at its first_seed
// and rise by one per run), read back as stage tables and written as a measurements file
// (measurements_file.h). The diagnosis then gets only the file: not the effect, the magnitude, the seeds.
#include <cstdint>
#include <string>
#include <vector>

#include "experiments/diagnosis/measurements_file.h"
#include "experiments/sweep.h"

namespace spudsim {

struct SyntheticBenchSpec {
  std::string scene;
  std::vector<ConditionData> conditions;     // name, chain_speed (forward_speed, fill_level optional); no runs
  std::string effect;                        // a library effect; "" for none (the base model)
  double magnitude = 0.0;                    // > 0 with an effect
  int runs = 3;                              // bench groups per condition, >= 1
  std::uint64_t seed = 0;                    // the hidden seed
  bool stage_counts = false;                 // also write collecting / bridging / carrying counts (a camera)
  std::vector<std::string> extra_overrides;  // every run (e.g. simulation.duration)
  int jobs = 0;
  std::string out_dir;  // the runs' folders
  std::string restart;  // a checkpoint every run continues from (see DiagnosisSpec)
};

// The runs' plan: one SweepJob per (condition, run). Loads the scene with each condition's overrides;
// throws (naming the input) for an unknown effect, a bad magnitude, no conditions, or a scene error.
std::vector<SweepJob> plan_synthetic_bench(const SyntheticBenchSpec& spec);

// Runs the plan and reads it back. Throws std::runtime_error naming the run whose results are missing.
Measurements generate_synthetic_bench(const SyntheticBenchSpec& spec, const SweepRunOptions& options);

// A measurements file's text for `m` (outlet counts per spoon, stage counts when `stage_counts`), with a
// header comment `note`.
std::string measurements_yaml(const Measurements& m, bool stage_counts, const std::string& note);

}  // namespace spudsim
