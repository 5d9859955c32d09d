#pragma once
// Clump mass-property verification: exact sums for disjoint spheres, grid integration for overlaps.
#include "verify/verification_case.h"

namespace spudsim {

CaseResults clump_mass_cases();

}  // namespace spudsim
