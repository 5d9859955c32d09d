// `templates:` section: clump shapes, built with make_clump_template (mass and inertia from the spheres).
#include <stdexcept>

#include "core/clump_template.h"
#include "io/scene_sections.h"

namespace spudsim {

double read_length_unit(const Field& unit) {
  static constexpr double kMetresPerUnit[] = {1.0, 1e-3, 1e-2};
  return kMetresPerUnit[unit.choice({"m", "mm", "cm"})];
}

void read_templates(const Field& templates, Model& model) {
  std::vector<int> materials_so_far;   // of earlier templates: every pair of clump materials must interact
  for (const auto& [name, f] : templates.entries()) {
    f.allow_only({"material", "density", "unit", "spheres"});
    const Field material_field = f.at("material");
    const int material = read_material_name(material_field, model.materials);
    const double density =
        f.has("density") ? f.at("density").positive() : model.materials.material(std::size_t(material)).density;
    const double unit = f.has("unit") ? read_length_unit(f.at("unit")) : 1.0;

    const Field list = f.at("spheres");
    std::vector<Sphere> spheres;
    for (const Field& item : list.items()) {
      const std::vector<double> v = item.numbers(4);
      if (!(v[3] > 0.0)) item.fail("expected a sphere [x, y, z, r] with radius r > 0, got r = " + item.items()[3].text());
      spheres.push_back(Sphere{unit * Vec3(v[0], v[1], v[2]), unit * v[3]});
    }
    if (spheres.empty()) list.fail("expected at least one sphere [x, y, z, r]");

    materials_so_far.push_back(material);
    require_interactions(material_field, material, materials_so_far, model.materials);
    try {
      model.templates.push_back(make_clump_template(name, spheres, density, material));
    } catch (const std::invalid_argument& e) {
      f.fail(e.what());   // the checks above should make this unreachable
    }
  }
}

}  // namespace spudsim
