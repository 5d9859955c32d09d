#include "verify/verification_case.h"

#include <cmath>

namespace spudsim {

double CaseResult::error() const {
  const double diff = std::abs(measured - expected);
  if (absolute_tolerance) return diff;
  return expected != 0.0 ? diff / std::abs(expected) : diff;
}

}  // namespace spudsim
