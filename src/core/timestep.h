#pragma once
// Time-step stability: the Rayleigh time of the scene's materials and particle sizes.
#include <string>
#include <vector>

#include "core/clump_template.h"
#include "core/material.h"

namespace spudsim {

// Rayleigh time of a sphere of radius r (m) of material m (s):
//   T_R = pi r sqrt(rho / G) / (0.1631 nu + 0.8766)            (as EDEM and LIGGGHTS compute it)
double rayleigh_time(const Material& m, double radius);

// The smallest Rayleigh time over every sphere of every template, with its own material.
double rayleigh_time(const MaterialTable& materials, const std::vector<ClumpTemplate>& templates);

// Largest dt / T_R accepted without an explicit override. EDEM's guidance is 20-40 % for dense beds;
// the paper ran 1.11e-4 s, about 6 % of its potatoes' T_R. 0.4 is the upper end of that guidance.
constexpr double kMaxStableRayleighFraction = 0.4;

// Throws std::invalid_argument naming dt, T_R and the fraction when dt > max_fraction * T_R.
void check_timestep(double dt, double rayleigh, double max_fraction = kMaxStableRayleighFraction);

}  // namespace spudsim
