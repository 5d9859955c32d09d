#pragma once
// `spudsim verify`: runs every verification case and prints a table (case, quantity, measured,
// expected, error, tolerance, pass/fail). Returns 0 when all pass, 1 otherwise.
#include <ostream>

#include "verify/verification_case.h"

namespace spudsim {

CaseResults all_verification_cases();
void print_verification_table(const CaseResults& results, std::ostream& out);
int run_verification(std::ostream& out);

}  // namespace spudsim
