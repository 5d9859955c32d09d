#pragma once
// Mesh-contact verification: friction independent of triangulation, several genuine contacts in a
// concave cup, and a body carried by a moving kinematic plate.
#include "verify/verification_case.h"

namespace spudsim {

// A sphere launched sliding (no spin) at v0 (m/s) across a square plate of 2 * cells^2 triangles:
// its velocity after `time` s (still in the sliding phase).
double sliding_velocity_after(int cells, double v0, double time);

// A sphere settled in an inverted square pyramid (4 faces, each split into 2 * n^2 triangles), half
// angle `wall_angle_deg` between each face and the horizontal: the number of contacts at rest and the
// vertical sum of their forces over the sphere's weight.
struct CupRecord {
  int contacts = 0;
  double support_over_weight = 0.0;
  double overlap_spread = 0.0;  // (max - min) / mean overlap among the contacts
};
CupRecord sphere_in_pyramid_cup(int subdivisions, double wall_angle_deg);

// The 10-sphere reference potato dropped onto a plate that moves at constant speed (m/s) along x: its
// speed after `time` s.
double carried_speed(double plate_speed, double time);

CaseResults mesh_contact_cases();

}  // namespace spudsim
