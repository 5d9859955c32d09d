#pragma once
// Seed-spacing indices of a planted row, after ISO 7256-1 and Kachman & Smith (1995), "Alternative
// measures of accuracy in plant spacing for planters using single seed metering", Trans. ASAE 38(2).
//
// Definitions implemented (positions are sorted first; x_ref > 0 is the theoretical spacing):
//   spacings       x_i = p_(i+1) - p_i,  i = 1 .. N,  N = seeds - 1
//   multiple index D = n1 / N,  n1 = #{ x_i <= 0.5 x_ref }
//   miss index     M = n2 / N,  n2 = #{ x_i >  1.5 x_ref }
//   quality of feed A = 1 - D - M = n3 / N,  n3 = #{ 0.5 x_ref < x_i <= 1.5 x_ref }
//   precision      C = s3 / x_ref,  s3 = sqrt( sum over the n3 singles (x_i - xbar3)^2 / (n3 - 1) ),
//                  the sample standard deviation of the single spacings (those in (0.5, 1.5] x_ref),
//                  divided by the theoretical spacing (Kachman & Smith's C; not by their mean).
// The indices are fractions (0-1), not percent. C is NaN when fewer than two spacings are singles.
#include <vector>

namespace spudsim {

struct SpacingIndices {
  int seeds = 0;                     // seed drop positions given
  int spacings = 0;                  // N = seeds - 1
  int multiple_spacings = 0;         // n1: x_i <= 0.5 x_ref
  int miss_spacings = 0;             // n2: x_i > 1.5 x_ref
  int single_spacings = 0;           // n3: 0.5 x_ref < x_i <= 1.5 x_ref
  double multiple_index = 0.0;       // D = n1 / N
  double miss_index = 0.0;           // M = n2 / N
  double quality_of_feed = 0.0;      // A = 1 - D - M = n3 / N
  double mean_single_spacing = 0.0;  // xbar3, m; NaN when n3 = 0
  double precision = 0.0;            // C = s3 / x_ref (dimensionless); NaN when n3 < 2
};

// positions: seed drop positions along the row (m), any order; x_ref: theoretical spacing (m).
// Throws std::invalid_argument for fewer than 2 seeds, a non-finite position or x_ref not finite and > 0.
SpacingIndices spacing_indices(const std::vector<double>& positions, double x_ref);
// The same indices from the spacings themselves (as a bench measures them), seeds = spacings + 1. Throws
// std::invalid_argument for no spacing, a negative or non-finite spacing, or a bad x_ref.
SpacingIndices spacing_indices_of_spacings(const std::vector<double>& spacings, double x_ref);

}  // namespace spudsim
