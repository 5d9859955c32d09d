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

}  // namespace spudsim
