#pragma once
// Materials (bulk properties) and interactions (pair properties), and the paper's Table 4 set.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace spudsim {

// Bulk elastic properties. EDEM takes G and nu, so a material is stored as (G, nu); E = 2 G (1 + nu).
struct Material {
  std::string name;
  double density = 0.0;        // kg/m^3
  double shear_modulus = 0.0;  // Pa, G
  double poisson_ratio = 0.0;  // -, nu (EDEM accepts up to 0.5; LIGGGHTS refuses >= 0.5)

  double youngs_modulus() const { return 2.0 * shear_modulus * (1.0 + poisson_ratio); }  // Pa
  static Material from_youngs(std::string name, double density, double youngs, double poisson);
};

// Pair properties of two materials, symmetric in the pair.
struct Interaction {
  double restitution = 0.5;       // -, e in (0, 1]
  double static_friction = 0.5;   // -, mu_s (Eq 3)
  double rolling_friction = 0.0;  // -, mu_r (Eq 6)
  // J/m^3, k of the simplified JKR cohesion (LIGGGHTS `cohesion sjkr`), F = k A while in contact: soil
  // adhesion between tubers, an effect of the gap diagnosis' library (issue #6); 0 (off) by default.
  double cohesion_energy_density = 0.0;
};

// Materials by index and the symmetric interaction table between them.
class MaterialTable {
 public:
  std::size_t add(const Material& m);  // returns the material's index
  void set_interaction(std::size_t a, std::size_t b, const Interaction& i);

  std::size_t size() const { return materials_.size(); }
  const Material& material(std::size_t i) const { return materials_.at(i); }
  const Interaction& interaction(std::size_t a, std::size_t b) const;  // throws if the pair was never set
  bool has_interaction(std::size_t a, std::size_t b) const;
  // Index of the material called `name`, or -1.
  int find(const std::string& name) const;

 private:
  std::vector<Material> materials_;
  std::map<std::pair<std::size_t, std::size_t>, Interaction> interactions_;  // key: (min, max)
};

// The paper's Table 4 (Shi et al.), with each reading of an ambiguous value documented in material.cpp:
// materials "potato", "steel", "plastic" and all six interactions.
MaterialTable paper_table4_materials();

// Baseline potato-potato static friction chosen for the Table 4 set (see material.cpp).
constexpr double kPaperPotatoPotatoStaticFriction = 0.483;
// Potato-potato rolling friction calibrated by the paper's repose-angle fit (Eq 19).
constexpr double kPaperPotatoPotatoRollingFriction = 0.022;

}  // namespace spudsim
