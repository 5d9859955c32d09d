#include "core/material.h"

#include <algorithm>
#include <stdexcept>

namespace spudsim {

Material Material::from_youngs(std::string name, double density, double youngs, double poisson) {
  return Material{std::move(name), density, youngs / (2.0 * (1.0 + poisson)), poisson};
}

std::size_t MaterialTable::add(const Material& m) {
  materials_.push_back(m);
  return materials_.size() - 1;
}

void MaterialTable::set_interaction(std::size_t a, std::size_t b, const Interaction& i) {
  interactions_[{std::min(a, b), std::max(a, b)}] = i;
}

bool MaterialTable::has_interaction(std::size_t a, std::size_t b) const {
  return interactions_.count({std::min(a, b), std::max(a, b)}) != 0;
}

const Interaction& MaterialTable::interaction(std::size_t a, std::size_t b) const {
  auto it = interactions_.find({std::min(a, b), std::max(a, b)});
  if (it == interactions_.end())
    throw std::out_of_range("no interaction defined between materials '" + material(a).name + "' and '" +
                            material(b).name + "'");
  return it->second;
}

int MaterialTable::find(const std::string& name) const {
  for (std::size_t i = 0; i < materials_.size(); ++i)
    if (materials_[i].name == name) return static_cast<int>(i);
  return -1;
}

MaterialTable paper_table4_materials() {
  MaterialTable t;
  // Potato: Table 4 gives G = 1.336 MPa and nu = 0.57, which is what EDEM was given, so E = 2 G (1 + nu)
  // = 4.195 MPa is what the paper ran; the text's "4.42 MPa" with nu 0.576 is the bench measurement.
  const auto potato = t.add(Material{"potato", 1048.0, 1.336e6, 0.57});
  // Steel (45 steel): Table 4 as printed.
  const auto steel = t.add(Material{"steel", 7800.0, 7.0e10, 0.30});
  // Plastic: Table 4 prints a density of 1.20 kg/m^3, surely 1.20 g/cm^3 = 1200 kg/m^3 (no solid plastic
  // is lighter than air). Walls are kinematic, so the value only enters through the Rayleigh time.
  const auto plastic = t.add(Material{"plastic", 1200.0, 1.3e9, 0.35});

  // Potato-potato: Table 4 gives e = 0.79 (Feng et al.) but no single static friction: Table 1 measured
  // 0.442 (with soil) and 0.483 (washed), and the sweeps hold "0.045", a typo for 0.45 at best. The
  // paper's validation run used washed-potato calibration elsewhere (plastic 0.517, steel 0.445 lie
  // between its with/without-soil columns), so we take the washed value 0.483 as the baseline; the
  // sweeps override it. Rolling friction 0.022 from the repose-angle calibration (Eq 19).
  t.set_interaction(potato, potato,
                    Interaction{0.79, kPaperPotatoPotatoStaticFriction, kPaperPotatoPotatoRollingFriction});
  t.set_interaction(potato, steel, Interaction{0.71, 0.445, 0.269});
  t.set_interaction(potato, plastic, Interaction{0.66, 0.517, 0.301});
  // Wall-wall pairs never touch (walls are kinematic), but define them so every pair is looked up safely.
  t.set_interaction(steel, steel, Interaction{0.5, 0.3, 0.0});
  t.set_interaction(steel, plastic, Interaction{0.5, 0.3, 0.0});
  t.set_interaction(plastic, plastic, Interaction{0.5, 0.3, 0.0});
  return t;
}

}  // namespace spudsim
