#pragma once
// One magnitude for several conditions (issue #6, "How far it shrinks"): an unmodelled effect is a property
// of the potatoes or the machine, so its magnitude is the same at every chain speed or fill level. The
// conditions' profile deviances (response_fit.h: D_c(m) = 2 (l_c(m_hat_c) - l_c(m)), quasi, on the same
// magnitude grid since every condition simulates the same magnitudes) are independent (different runs), so
// the joint deviance is their sum, D(m) = sum_c D_c(m) - min over m of that sum, and
//   m_hat = argmin sum_c D_c,   interval {m : I(m) <= F_crit(level; 1, sum of the conditions' df_m)},
//   I(m) = sum_c D_c(m) phi_c / phi_m,c - its minimum: each condition's deviance on its interval scale
//   (response_fit.h; chi^2_1 when no condition estimated its dispersion),
//   evidence LR = D(0): the joint likelihood ratio against no effect, QAIC gain LR - 2.
// Grid points are the first condition's; the others' profiles are interpolated linearly onto them. The
// minimum is refined by a parabola through the best grid point and its neighbours, the interval's ends by
// linear interpolation between grid points; it does not extend past the grid (the simulated range).
#include <string>
#include <vector>

#include "experiments/diagnosis/response_fit.h"

namespace spudsim {

struct JointMagnitude {
  std::string effect;
  int conditions = 0;
  double magnitude = 0.0;
  double lower = 0.0, upper = 0.0;
  bool lower_bounded = false, upper_bounded = false;  // as MagnitudeEstimate
  double likelihood_ratio = 0.0;                      // D(0)
  double qaic_gain = 0.0;                             // LR - 2
  double critical = 0.0;
};

// Throws std::invalid_argument for no estimates, estimates of different effects, or an empty profile.
JointMagnitude joint_magnitude(const std::vector<MagnitudeEstimate>& per_condition, double level = 0.95);

// D_c at m: a condition's profile deviance interpolated linearly (held constant past its grid's ends).
double profile_deviance(const MagnitudeEstimate& e, double m);

}  // namespace spudsim
