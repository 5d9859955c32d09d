#include "verify/verify.h"

#include <iomanip>

#include "verify/clump_cases.h"
#include "verify/friction_cases.h"
#include "verify/impact_cases.h"
#include "verify/mesh_cases.h"

namespace spudsim {

CaseResults all_verification_cases() {
  CaseResults all;
  for (CaseResults (*group)() :
       {normal_impact_cases, restitution_cases, oblique_walton_cases, oblique_liggghts_cases, static_friction_cases,
        rolling_resistance_cases, mesh_contact_cases, clump_mass_cases}) {
    CaseResults r = group();
    all.insert(all.end(), r.begin(), r.end());
  }
  return all;
}

void print_verification_table(const CaseResults& results, std::ostream& out) {
  out << std::left << std::setw(48) << "case" << std::setw(38) << "quantity" << std::right << std::setw(14)
      << "measured" << std::setw(14) << "expected" << std::setw(11) << "error" << std::setw(10) << "tol"
      << "  result\n";
  for (const CaseResult& r : results) {
    out << std::left << std::setw(48) << r.name << std::setw(38) << r.quantity << std::right << std::setprecision(6)
        << std::setw(14) << r.measured << std::setw(14) << r.expected << std::setprecision(3) << std::setw(10)
        << (r.absolute_tolerance ? r.error() : 100.0 * r.error()) << (r.absolute_tolerance ? " " : "%") << std::setw(9)
        << (r.absolute_tolerance ? r.tolerance : 100.0 * r.tolerance) << (r.absolute_tolerance ? " " : "%") << "  "
        << (r.passed() ? "pass" : "FAIL") << "\n";
  }
}

int run_verification(std::ostream& out) {
  const CaseResults results = all_verification_cases();
  print_verification_table(results, out);
  int failed = 0;
  for (const CaseResult& r : results) failed += r.passed() ? 0 : 1;
  out << "\n" << results.size() - failed << " passed, " << failed << " failed\n";
  out << "Sources and contact-law conventions of each case: src/verify/*_cases.cpp and README.md.\n";
  return failed == 0 ? 0 : 1;
}

}  // namespace spudsim
