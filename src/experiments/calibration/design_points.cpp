#include "experiments/calibration/design_points.h"

#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

namespace spudsim {

namespace {

// A uniform draw in [0, 1) from the top 53 bits: the same on every standard library.
double unit_draw(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }

// An index in [0, n) (n small): the modulo bias is below 2^-50, far under anything a design can show.
std::size_t index_draw(std::mt19937_64& rng, std::size_t n) { return std::size_t(rng() % n); }

// Fisher-Yates with index_draw, for the same reason.
void shuffle(std::vector<int>& v, std::mt19937_64& rng) {
  for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[index_draw(rng, i)]);
}

}  // namespace

std::vector<MorrisTrajectory> morris_trajectories(int r, int d, int grid, std::uint64_t seed) {
  if (r < 1 || d < 1) throw std::invalid_argument("a Morris design needs r >= 1 trajectories and d >= 1 parameters");
  if (grid < 2 || grid % 2)
    throw std::invalid_argument("a Morris design needs an even grid of at least 2 levels, got " + std::to_string(grid));
  const double level = 1.0 / double(grid - 1);  // the grid's spacing
  const int delta_levels = grid / 2;            // delta = grid / (2 (grid - 1)) = delta_levels * level
  std::mt19937_64 rng(seed);
  std::vector<MorrisTrajectory> out;
  for (int t = 0; t < r; ++t) {
    // The base point on the lower half of the grid, so that +delta stays inside; each coordinate then moves
    // once, in a random order and a random direction (down when it starts high).
    std::vector<int> base(static_cast<std::size_t>(d));
    for (int& b : base) b = int(index_draw(rng, std::size_t(grid - delta_levels)));
    std::vector<int> order(static_cast<std::size_t>(d));
    std::iota(order.begin(), order.end(), 0);
    shuffle(order, rng);
    std::vector<int> at = base;
    for (int& a : at)
      if (index_draw(rng, 2)) a += delta_levels;  // start high for this coordinate: its step goes down
    MorrisTrajectory tr;
    auto point = [&] {
      DesignPoint p(static_cast<std::size_t>(d));
      for (int i = 0; i < d; ++i) p[std::size_t(i)] = at[std::size_t(i)] * level;
      return p;
    };
    tr.points.push_back(point());
    for (int i : order) {
      const bool up = at[std::size_t(i)] + delta_levels <= grid - 1 && at[std::size_t(i)] == base[std::size_t(i)];
      at[std::size_t(i)] += up ? delta_levels : -delta_levels;
      tr.moved.push_back(i);
      tr.step.push_back((up ? 1.0 : -1.0) * delta_levels * level);
      tr.points.push_back(point());
    }
    out.push_back(std::move(tr));
  }
  return out;
}

double smallest_distance(const std::vector<DesignPoint>& design) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < design.size(); ++a)
    for (std::size_t b = a + 1; b < design.size(); ++b) {
      double s = 0.0;
      for (std::size_t i = 0; i < design[a].size(); ++i)
        s += (design[a][i] - design[b][i]) * (design[a][i] - design[b][i]);
      best = std::min(best, std::sqrt(s));
    }
  return best;
}

std::vector<DesignPoint> latin_hypercube(int n, int d, std::uint64_t seed, int candidates) {
  if (n < 1 || d < 1 || candidates < 1)
    throw std::invalid_argument("a Latin hypercube needs n >= 1 points, d >= 1 parameters and >= 1 candidates");
  std::mt19937_64 rng(seed);
  std::vector<DesignPoint> best;
  double best_distance = -1.0;
  for (int c = 0; c < candidates; ++c) {
    std::vector<DesignPoint> design(static_cast<std::size_t>(n), DesignPoint(static_cast<std::size_t>(d)));
    for (int i = 0; i < d; ++i) {
      std::vector<int> strata(static_cast<std::size_t>(n));
      std::iota(strata.begin(), strata.end(), 0);
      shuffle(strata, rng);
      for (int k = 0; k < n; ++k)
        design[std::size_t(k)][std::size_t(i)] = (strata[std::size_t(k)] + unit_draw(rng)) / double(n);
    }
    const double distance = smallest_distance(design);
    if (distance > best_distance) {
      best_distance = distance;
      best = std::move(design);
    }
  }
  return best;
}

std::vector<DesignPoint> halton_sequence(int first, int n, int d, std::uint64_t seed) {
  static const int kPrimes[32] = {2,  3,  5,  7,  11, 13, 17, 19, 23, 29,  31,  37,  41,  43,  47,  53,
                                  59, 61, 67, 71, 73, 79, 83, 89, 97, 101, 103, 107, 109, 113, 127, 131};
  if (n < 0 || first < 0 || d < 1 || d > 32)
    throw std::invalid_argument("a Halton sequence needs n >= 0 points from index >= 0 in 1 to 32 dimensions");
  // Digits enough for double precision in base 2 (the finest); coarser bases need fewer, but more cost nothing.
  constexpr int kDigits = 53;
  std::mt19937_64 rng(seed);
  std::vector<std::vector<std::vector<int>>> permutation(static_cast<std::size_t>(d));
  for (int i = 0; i < d; ++i)
    for (int k = 0; k < kDigits; ++k) {
      std::vector<int> p(static_cast<std::size_t>(kPrimes[i]));
      std::iota(p.begin(), p.end(), 0);
      shuffle(p, rng);
      permutation[std::size_t(i)].push_back(std::move(p));
    }
  std::vector<DesignPoint> points;
  for (int j = first; j < first + n; ++j) {
    DesignPoint x(static_cast<std::size_t>(d));
    for (int i = 0; i < d; ++i) {
      const int base = kPrimes[i];
      double value = 0.0, scale = 1.0 / base;
      long long rest = j;
      // Every digit position is permuted, the index's leading zeros included, so that the sequence does
      // not pile up near 0 for small indices.
      for (int k = 0; k < kDigits && scale > 0x1.0p-53; ++k) {
        value += permutation[std::size_t(i)][std::size_t(k)][std::size_t(rest % base)] * scale;
        rest /= base;
        scale /= base;
      }
      x[std::size_t(i)] = std::min(value, 1.0 - 0x1.0p-53);
    }
    points.push_back(std::move(x));
  }
  return points;
}

}  // namespace spudsim
