#pragma once
// The designs of a device calibration, in the unit cube [0, 1]^d (scaled to the parameters' ranges by
// the campaign):
//
//   morris_trajectories  screening by elementary effects (Morris 1991; Saltelli et al., Global Sensitivity
//                        Analysis: The Primer, 2008, ch. 3): r trajectories of d + 1 points on a grid of
//                        `grid` levels, each step moving one coordinate by delta = grid / (2 (grid - 1)),
//                        so d + 1 runs give one effect of every parameter;
//   latin_hypercube      a space-filling design (McKay, Beckman and Conover 1979): every coordinate's
//                        range cut into n strata, each used once; of `candidates` such designs the one
//                        whose closest two points lie farthest apart (maximin, Johnson et al. 1990);
//   halton_sequence      a space-filling sequence (Halton 1960) with each digit of each coordinate put
//                        through a permutation of its own drawn from the seed (Owen-type scrambling, which
//                        breaks the plain sequence's correlated projections in the larger prime bases).
//                        Its first n points are the same whatever n: a campaign's design can grow between
//                        working stints and keep every run already made. The first b^m points of the
//                        coordinate of base b have exactly one in each stratum of width b^-m.
// Draws come from std::mt19937_64 and are mapped by hand (not std::uniform_real_distribution, whose output
// the standard leaves to the library), so a design is the same on every machine.
#include <cstdint>
#include <vector>

namespace spudsim {

using DesignPoint = std::vector<double>;

struct MorrisTrajectory {
  std::vector<DesignPoint> points;  // d + 1
  std::vector<int> moved;           // d: the coordinate that changed from points[i] to points[i + 1]
  std::vector<double> step;         // d: its change, +delta or -delta
};

// Throws std::invalid_argument for r < 1, d < 1 or an odd grid < 2.
std::vector<MorrisTrajectory> morris_trajectories(int r, int d, int grid, std::uint64_t seed);

// Throws std::invalid_argument for n < 1, d < 1 or candidates < 1.
std::vector<DesignPoint> latin_hypercube(int n, int d, std::uint64_t seed, int candidates = 32);

// Points `first` to first + n - 1 of the scrambled sequence in d <= 32 dimensions (the first 32 primes as
// bases). Throws std::invalid_argument for n < 0, d < 1 or d > 32.
std::vector<DesignPoint> halton_sequence(int first, int n, int d, std::uint64_t seed);

// The smallest distance between two points of a design (infinity for fewer than 2).
double smallest_distance(const std::vector<DesignPoint>& design);

}  // namespace spudsim
