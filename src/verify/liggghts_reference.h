#pragma once
// The LIGGGHTS 3.8 oblique-impact reference (tests/reference/liggghts/oblique_impact.csv), compiled into
// the binary so that `spudsim verify` needs no source tree.
#include <vector>

namespace spudsim {

struct LiggghtsImpact {
  double theta_deg, vt_in, vn_in, vt_out, vn_out, omega_out;
};

std::vector<LiggghtsImpact> liggghts_oblique_reference();

}  // namespace spudsim
