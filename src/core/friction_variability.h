#pragma once
// Per-potato friction variability (an effect of the gap diagnosis' library, issue #6; off by default):
// real tubers differ in skin and soil, and the paper's bench measured it (Table 1 SDs 0.02-0.04 on SFs of
// 0.42-0.53, Table 3 SDs 0.04-0.10 on RFs of 0.26-0.41), while a contact law with one coefficient per
// material pair makes every potato alike. Each clump gets factors f_s, f_r = max(0, 1 + cv z), z a
// standard normal truncated at +-2 drawn from its persistent id and a seed (a hash, no state: the same
// potato keeps its factors across restarts and sinks, and a replicate's seed draws another lot). A
// contact's coefficients are the pair's times the mean of the two clumps' factors (a wall: the clump's).
#include <cstdint>
#include <vector>

namespace spudsim {

struct FrictionVariability {
  double static_cv = 0.0;   // -, SD of the static friction factor (coefficient of variation)
  double rolling_cv = 0.0;  // -, SD of the rolling friction factor
  std::uint64_t seed = 0;   // the lot: simulation.seed in a scene

  bool enabled() const { return static_cv > 0.0 || rolling_cv > 0.0; }
};

// A standard normal truncated at +-2, a pure function of (id, seed, stream): splitmix64 of the three
// feeds the Box-Muller transform, redrawn (the counter advanced) while |z| > 2.
double variability_normal(std::uint64_t id, std::uint64_t seed, std::uint64_t stream);

// The factors of the clumps with these ids, in order: static (stream 1) and rolling (stream 2).
struct FrictionFactors {
  std::vector<double> static_factor, rolling_factor;
};
FrictionFactors friction_factors(const FrictionVariability& v, const std::vector<std::uint64_t>& ids);

}  // namespace spudsim
