// `materials:` and `interactions:` sections, and the material helpers shared by the other sections.
#include <cmath>
#include <map>

#include "io/scene_sections.h"

namespace spudsim {

namespace {

Material read_material(const std::string& name, const Field& f) {
  f.allow_only({"density", "shear_modulus", "youngs_modulus", "poisson_ratio"});
  const double density = f.at("density").positive();
  const Field nu_field = f.at("poisson_ratio");
  const double nu = nu_field.number();
  // Isotropic elasticity needs -1 < nu < 0.5, but Table 4 gives the potato 0.57 (what EDEM was given), so
  // only the bounds where E, G and the Rayleigh formula stay finite and positive are enforced.
  if (!(nu > -1.0 && nu < 1.0)) nu_field.fail("expected a Poisson ratio in (-1, 1), got " + nu_field.text());
  const bool has_g = f.has("shear_modulus"), has_e = f.has("youngs_modulus");
  if (has_g && has_e) f.fail("give shear_modulus or youngs_modulus, not both");
  if (has_e) return Material::from_youngs(name, density, f.at("youngs_modulus").positive(), nu);
  return Material{name, density, f.at("shear_modulus").positive(), nu};
}

Interaction read_interaction(const Field& f) {
  f.allow_only({"pair", "restitution", "static_friction", "rolling_friction", "cohesion_energy_density"});
  Interaction i;
  const Field e = f.at("restitution");
  i.restitution = e.number();
  // e = 0 would need an infinite damping ratio (Eq 15: ln e).
  if (!(i.restitution > 0.0 && i.restitution <= 1.0))
    e.fail("expected a coefficient of restitution in (0, 1], got " + e.text());
  i.static_friction = f.at("static_friction").non_negative();
  i.rolling_friction = f.at("rolling_friction").non_negative();
  if (const auto k = f.get("cohesion_energy_density")) i.cohesion_energy_density = k->non_negative();  // J/m^3
  return i;
}

}  // namespace

int read_material_name(const Field& name, const MaterialTable& materials) {
  const std::string s = name.text();
  const int index = materials.find(s);
  if (index < 0) {
    std::vector<std::string> known;
    for (std::size_t i = 0; i < materials.size(); ++i) known.push_back(materials.material(i).name);
    name.fail("unknown material '" + s + "'; expected " + list_choices(known));
  }
  return index;
}

void require_interactions(const Field& where, int material, const std::vector<int>& others,
                          const MaterialTable& materials) {
  for (int other : others)
    if (!materials.has_interaction(std::size_t(material), std::size_t(other)))
      where.fail("no interaction between materials '" + materials.material(material).name + "' and '" +
                 materials.material(other).name + "'; expected an entry {pair: [" + materials.material(material).name +
                 ", " + materials.material(other).name +
                 "], restitution, static_friction, rolling_friction} in interactions");
}

MaterialTable read_materials(const Field& root) {
  const Field section = root.at("materials");
  std::vector<Material> materials;
  std::map<std::pair<std::string, std::string>, Interaction> pairs;  // by names, so a replaced material keeps its pairs
  const auto load_builtin = [&](const Field& f) {
    f.choice({"paper_table4"});
    const MaterialTable t = paper_table4_materials();
    for (std::size_t a = 0; a < t.size(); ++a) {
      materials.push_back(t.material(a));
      for (std::size_t b = a; b < t.size(); ++b)
        if (t.has_interaction(a, b)) pairs[{t.material(a).name, t.material(b).name}] = t.interaction(a, b);
    }
  };
  if (section.node().IsScalar()) {
    load_builtin(section);
  } else {
    if (const auto builtin = section.get("builtin")) load_builtin(*builtin);
    for (const auto& [name, f] : section.entries()) {
      if (name == "builtin") continue;
      Material m = read_material(name, f);
      bool replaced = false;
      for (Material& old : materials)
        if (old.name == name) {
          old = m;
          replaced = true;
        }
      if (!replaced) materials.push_back(m);
    }
  }
  if (materials.empty()) section.fail("expected at least one material");

  MaterialTable table;
  for (const Material& m : materials) table.add(m);
  for (const auto& [names, interaction] : pairs)
    table.set_interaction(std::size_t(table.find(names.first)), std::size_t(table.find(names.second)), interaction);
  if (const auto list = root.get("interactions")) {
    for (const Field& item : list->items()) {
      const Interaction i = read_interaction(item);
      const Field pair = item.at("pair");
      const std::vector<Field> names = pair.items();
      if (names.size() != 2) pair.fail("expected two material names [a, b], got " + std::to_string(names.size()));
      table.set_interaction(std::size_t(read_material_name(names[0], table)),
                            std::size_t(read_material_name(names[1], table)), i);
    }
  }
  return table;
}

}  // namespace spudsim
