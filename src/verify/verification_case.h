#pragma once
// One verification result: a quantity the engine measured against its analytic or reference value.
#include <string>
#include <vector>

namespace spudsim {

struct CaseResult {
  std::string name;      // e.g. "normal impact, sphere-wall"
  std::string quantity;  // e.g. "contact duration [s]"
  double measured = 0.0;
  double expected = 0.0;
  double tolerance = 0.0;  // relative to |expected| unless absolute_tolerance
  bool absolute_tolerance = false;
  std::string source;      // where `expected` comes from (theory, reference run)
  std::string convention;  // contact-law options the case used

  double error() const;  // relative (or absolute) error of measured against expected
  bool passed() const { return error() <= tolerance; }
};

using CaseResults = std::vector<CaseResult>;

}  // namespace spudsim
