#pragma once
// The layout of a sweep's folder, for the sweep that writes it (experiments/sweep.h) and the readers that
// plot it (render/plots/plots.h): each run in <out_dir>/<leaf>=<value>/seed<seed>/, and sweep.json, the table
// of every job, at the top.
#include <cstdint>
#include <string>
#include <vector>

namespace spudsim {

// The last key of a path: "interactions[0].rolling_friction" -> "rolling_friction",
// "simulation.gravity[2]" -> "gravity[2]".
std::string parameter_leaf(const std::string& parameter);

// <out_dir>/<leaf>=<value>/seed<seed>: where the sweep puts the run of `value` with `seed`.
std::string sweep_run_folder(const std::string& out_dir, const std::string& parameter, const std::string& value,
                             std::uint64_t seed);

// What sweep.json says of the jobs (the fields a reader needs; experiments/sweep.h has the whole format).
struct SweepTableJob {
  std::string value;
  std::uint64_t seed = 0;
  std::string status;  // "ok", "failed", "not run", ...
};
struct SweepTable {
  std::string parameter;
  std::vector<std::string> values;
  std::vector<SweepTableJob> jobs;
};
// Reads <dir>/sweep.json. Throws std::runtime_error naming the file when it is missing or not a sweep table.
SweepTable read_sweep_table(const std::string& dir);

}  // namespace spudsim
