#pragma once
// Friction and rolling-resistance verification: bodies at rest, sliding and rolling on plates.
#include "verify/verification_case.h"

namespace spudsim {

// A tripod (three-sphere clump, cannot roll) on a plate tilted by theta, released at rest: displacement
// along the slope (m) over `duration` s after `settle` s, and the mean acceleration over the second half
// of that window (m/s^2).
struct SlopeRecord {
  double displacement = 0.0;
  double acceleration = 0.0;
};
SlopeRecord tripod_on_slope(double theta_deg, double static_friction, double settle, double duration);

// The same for a sphere with rolling friction mu_r (default, EDEM rolling model).
SlopeRecord sphere_on_slope(double theta_deg, double rolling_friction, double settle, double duration);

// A sphere rolling on a flat plate at v0 (m/s), without slip: its deceleration (m/s^2), from a linear
// fit of v(t) over [0.1 s, 0.1 s + duration].
double rolling_deceleration(double rolling_friction, double v0, double duration);

CaseResults static_friction_cases();
CaseResults rolling_resistance_cases();

}  // namespace spudsim
