#include "core/friction_variability.h"

#include <algorithm>
#include <cmath>

namespace spudsim {

namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// (0, 1]: the top 53 bits, shifted off zero so that the logarithm is finite.
double unit_open(std::uint64_t bits) { return (double(bits >> 11) + 1.0) * 0x1.0p-53; }

}  // namespace

double variability_normal(std::uint64_t id, std::uint64_t seed, std::uint64_t stream) {
  const std::uint64_t base = splitmix64(splitmix64(id) ^ splitmix64(seed + 0x5350554453ull) ^ (stream << 56));
  for (std::uint64_t k = 0;; ++k) {
    const double u = unit_open(splitmix64(base + 2 * k)), v = unit_open(splitmix64(base + 2 * k + 1));
    const double z = std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * M_PI * v);
    if (std::abs(z) <= 2.0) return z;
  }
}

FrictionFactors friction_factors(const FrictionVariability& v, const std::vector<std::uint64_t>& ids) {
  FrictionFactors f;
  f.static_factor.assign(ids.size(), 1.0);
  f.rolling_factor.assign(ids.size(), 1.0);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (v.static_cv > 0.0)
      f.static_factor[i] = std::max(0.0, 1.0 + v.static_cv * variability_normal(ids[i], v.seed, 1));
    if (v.rolling_cv > 0.0)
      f.rolling_factor[i] = std::max(0.0, 1.0 + v.rolling_cv * variability_normal(ids[i], v.seed, 2));
  }
  return f;
}

}  // namespace spudsim
