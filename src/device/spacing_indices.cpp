#include "device/spacing_indices.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace spudsim {

namespace {

void check_x_ref(double x_ref) {
  if (!(std::isfinite(x_ref) && x_ref > 0.0)) {
    std::ostringstream msg;
    msg << "spacing_indices: the theoretical spacing x_ref must be finite and > 0 m, got " << x_ref;
    throw std::invalid_argument(msg.str());
  }
}

}  // namespace

SpacingIndices spacing_indices(const std::vector<double>& positions, double x_ref) {
  if (positions.size() < 2) {
    std::ostringstream msg;
    msg << "spacing_indices: needs at least 2 seed positions to form a spacing, got " << positions.size();
    throw std::invalid_argument(msg.str());
  }
  check_x_ref(x_ref);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    if (!std::isfinite(positions[i])) {
      std::ostringstream msg;
      msg << "spacing_indices: seed position " << i << " is not finite (" << positions[i] << ")";
      throw std::invalid_argument(msg.str());
    }
  }
  std::vector<double> p = positions;
  std::sort(p.begin(), p.end());
  std::vector<double> spacings;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) spacings.push_back(p[i + 1] - p[i]);
  return spacing_indices_of_spacings(spacings, x_ref);
}

SpacingIndices spacing_indices_of_spacings(const std::vector<double>& spacings, double x_ref) {
  if (spacings.empty()) throw std::invalid_argument("spacing_indices: needs at least 1 spacing, got none");
  check_x_ref(x_ref);
  SpacingIndices s;
  s.spacings = int(spacings.size());
  s.seeds = s.spacings + 1;
  std::vector<double> singles;
  for (std::size_t i = 0; i < spacings.size(); ++i) {
    const double x = spacings[i];
    if (!(std::isfinite(x) && x >= 0.0)) {
      std::ostringstream msg;
      msg << "spacing_indices: spacing " << i << " must be finite and >= 0 m, got " << x;
      throw std::invalid_argument(msg.str());
    }
    if (x <= 0.5 * x_ref)
      ++s.multiple_spacings;
    else if (x > 1.5 * x_ref)
      ++s.miss_spacings;
    else
      singles.push_back(x);
  }
  s.single_spacings = int(singles.size());
  const double n = double(s.spacings);
  s.multiple_index = s.multiple_spacings / n;
  s.miss_index = s.miss_spacings / n;
  s.quality_of_feed = s.single_spacings / n;  // = 1 - D - M, without rounding

  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  s.mean_single_spacing = kNaN;
  s.precision = kNaN;
  if (!singles.empty()) {
    double sum = 0.0;
    for (double x : singles) sum += x;
    s.mean_single_spacing = sum / double(singles.size());
  }
  if (singles.size() >= 2) {
    double ss = 0.0;
    for (double x : singles) ss += (x - s.mean_single_spacing) * (x - s.mean_single_spacing);
    s.precision = std::sqrt(ss / double(singles.size() - 1)) / x_ref;
  }
  return s;
}

}  // namespace spudsim
