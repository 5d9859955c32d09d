#pragma once
// The immutable description of a simulation (MuJoCo's mjModel): materials, particle templates, machine
// parts, gravity, time step and contact conventions. The mutable state lives in World.
#include <vector>

#include "core/clump_template.h"
#include "core/contact_law.h"
#include "core/external_load.h"
#include "core/friction_variability.h"
#include "core/kinematic_part.h"
#include "core/material.h"

namespace spudsim {

struct Model {
  MaterialTable materials;
  std::vector<ClumpTemplate> templates;
  std::vector<KinematicPart> parts;
  std::vector<ExternalLoad> loads;       // prescribed forces on single clumps (calibration devices)
  Vec3 gravity = Vec3(0.0, 0.0, -9.81);  // m/s^2
  double dt = 1.0e-5;                    // s
  ContactLawOptions contact;
  FrictionVariability friction_variability;  // per-potato friction factors (off by default)
  // Fattening of Bullet's broadphase boxes (m): larger means fewer tree updates, more candidate pairs.
  double broadphase_margin = 0.002;
  // Largest accepted dt as a fraction of the Rayleigh time (see timestep.h).
  double max_rayleigh_fraction = 0.4;
};

}  // namespace spudsim
