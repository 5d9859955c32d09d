#include "verify/test_worlds.h"

namespace spudsim {

Model single_material_model(const TestMaterial& material, double dt, const Vec3& gravity) {
  Model model;
  const auto m = model.materials.add(Material::from_youngs("test", material.density, material.youngs, material.poisson));
  model.materials.set_interaction(m, m, material.pair);
  model.dt = dt;
  model.gravity = gravity;
  return model;
}

int add_sphere_template(Model& model, double radius) {
  const double density = model.materials.material(0).density;
  model.templates.push_back(make_clump_template("sphere", {Sphere{Vec3::Zero(), radius}}, density, 0));
  return int(model.templates.size()) - 1;
}

int add_tripod_template(Model& model, double radius, double spacing) {
  const double density = model.materials.material(0).density;
  const double c = spacing / std::sqrt(3.0);   // circumradius of the triangle of centres
  std::vector<Sphere> s;
  for (int k = 0; k < 3; ++k) {
    const double a = 2.0 * M_PI * k / 3.0;
    s.push_back(Sphere{Vec3(c * std::cos(a), c * std::sin(a), 0.0), radius});
  }
  model.templates.push_back(make_clump_template("tripod", s, density, 0));
  return int(model.templates.size()) - 1;
}

std::vector<Sphere> reference_potato_spheres() {
  std::vector<Sphere> s;
  const double x[5] = {-0.024, -0.012, 0.0, 0.012, 0.024};
  const double r[5] = {0.021, 0.028, 0.0315, 0.028, 0.021};
  for (double y : {-0.0055, 0.0055})
    for (int i = 0; i < 5; ++i) s.push_back(Sphere{Vec3(x[i], y, 0.0), r[i]});
  return s;
}

int add_reference_potato_template(Model& model) {
  const double density = model.materials.material(0).density;
  model.templates.push_back(make_clump_template("potato", reference_potato_spheres(), density, 0));
  return int(model.templates.size()) - 1;
}

int add_plate(Model& model, double size, int cells, const Pose& pose, std::shared_ptr<const PartMotion> motion) {
  KinematicPart part;
  part.name = "plate";
  part.mesh = make_rectangle_mesh(size, size, cells, cells);
  part.material = 0;
  part.motion = motion ? std::move(motion) : std::make_shared<StaticMotion>(pose);
  model.parts.push_back(std::move(part));
  return int(model.parts.size()) - 1;
}

}  // namespace spudsim
