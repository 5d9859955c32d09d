#pragma once
// Impact verification: Hertz normal impact, restitution, oblique impact (Walton theory and LIGGGHTS).
#include <vector>

#include "core/contact_law.h"
#include "verify/verification_case.h"

namespace spudsim {

// What one sphere does in one impact on a static flat wall, or on a second, free sphere.
struct ImpactRecord {
  double contact_duration = 0.0;      // s
  double max_overlap = 0.0;           // m
  double max_normal_force = 0.0;      // N
  double vn_in = 0.0, vt_in = 0.0;    // m/s, normal (towards the wall, < 0) and tangential before
  double vn_out = 0.0, vt_out = 0.0;  // m/s, after
  double omega_out = 0.0;             // rad/s, about the axis (normal x tangent), positive when rolling forward
};

struct ImpactSetup {
  double radius = 0.02;     // m
  double density = 1048.0;  // kg/m^3
  double youngs = 1.0e7;    // Pa
  double poisson = 0.3;     // -
  double restitution = 0.5;
  double friction = 0.3;
  double speed = 1.0;                 // m/s
  double angle_deg = 0.0;             // from the wall normal
  double steps_per_contact = 2000.0;  // dt = Hertz contact time / this
  ContactLawOptions options;
};

// Sphere on a wall (the wall is the same material, a 2-triangle plate).
ImpactRecord simulate_wall_impact(const ImpactSetup& s);
// Two equal spheres, head on, each at speed/2 (relative speed = speed).
ImpactRecord simulate_pair_impact(const ImpactSetup& s);

// Hertz theory for a collision of reduced radius R*, mass m*, modulus E*, approach speed v (m/s):
// delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5), F_max = 4/3 E* sqrt(R*) delta_max^1.5,
// t_c = 2.9432 delta_max / v (Johnson, Contact Mechanics, 11.2).
struct HertzPrediction {
  double max_overlap, max_force, duration;
};
HertzPrediction hertz_prediction(double effective_radius, double effective_mass, double effective_youngs, double v);

CaseResults normal_impact_cases();
CaseResults restitution_cases();
CaseResults oblique_walton_cases();
CaseResults oblique_liggghts_cases();

}  // namespace spudsim
