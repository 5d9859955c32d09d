#pragma once
// The candidate unmodelled effects of a gap diagnosis (issue #6, "Which"), as scene overrides: each is a
// documented extension of the model that is off in a scene unless set, and `overrides(m, scene)` turns it
// on at magnitude m (its own unit) for one simulated run. Magnitude 0 is the base model.
//
//   size_variation        templates.<T>.size_sd = m x [L, W, T] (the template's own dimensions) with
//                         size_variants 6, for every template filled from a mesh or shape: the tubers of a
//                         lot differ in size (the paper: "potato size variation"); m = relative SD (-)
//   friction_variability  simulation.friction_variability {static_cv: m, rolling_cv: m}: tubers differ in
//                         skin and soil (Tables 1 and 3 SDs: cv 0.05-0.3); m = cv (-)
//   chain_vibration       device.chain.vibration {amplitude: m, frequency: 20 Hz}: "chain shaking", the
//                         paper's other named cause; m = amplitude (m)
//   soil_adhesion         interactions[0].cohesion_energy_density = m: soil on the skins sticks tubers
//                         together (simplified JKR), interactions[0] must be the potato-potato pair; m in J/m^3
//   shape_mix             fill[0].templates weights: the lot holds m more of its rarest shape (irregular in the
//                         paper's 238:233:29) as a share of all tubers, the others scaled down in proportion;
//                         m = share (-)
//
// The chordal action of the chain is part of the base model (device.chain.speed_model chordal), so it is
// not a candidate; `speed_model: uniform` removes it.
#include <functional>
#include <string>
#include <vector>

#include "experiments/diagnosis/stage_data.h"
#include "io/scene.h"

namespace spudsim {

struct LibraryEffect {
  std::string name;
  std::string unit;                        // of the magnitude
  std::string acts_on;                     // the stage(s) it is expected to act on, for the report
  std::vector<double> default_magnitudes;  // > 0, increasing (0, the base model, is always added)
  // The --set overrides of one run at magnitude m > 0. Throws std::invalid_argument naming the scene when
  // the scene cannot take the effect (no potato-potato interactions[0], no device, no filled template).
  std::function<std::vector<std::string>(double m, const Scene& scene)> overrides;
};

const std::vector<LibraryEffect>& effect_library();

// A measured condition as scene overrides: chain_speed -> device.chain.speed, forward_speed ->
// device.forward_speed_ratio (forward / chain), fill_level -> fill[0].count.
std::vector<std::string> condition_overrides(const ConditionData& condition);
// The scene loaded with soil_adhesion's overrides at m gives the first template's own material pair that
// cohesion (interactions[0] was the potato-potato pair).
bool soil_adhesion_reaches_the_potatoes(const Scene& with_effect, double m);
// Throws std::invalid_argument listing the library's names for an unknown one.
const LibraryEffect& library_effect(const std::string& name);

}  // namespace spudsim
