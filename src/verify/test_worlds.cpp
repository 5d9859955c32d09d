#include "verify/test_worlds.h"

namespace spudsim {

Model single_material_model(const TestMaterial& material, double dt, const Vec3& gravity) {
  Model model;
  const auto m =
      model.materials.add(Material::from_youngs("test", material.density, material.youngs, material.poisson));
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
  const double c = spacing / std::sqrt(3.0);  // circumradius of the triangle of centres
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

std::unique_ptr<World> make_head_on_pair(double speed) {
  Model model = single_material_model(TestMaterial{}, 1e-5);
  add_sphere_template(model, 0.02);
  auto world = std::make_unique<World>(std::move(model));
  ClumpInit a, b;
  a.pose.position = Vec3(-0.03, 0, 0);
  a.velocity = Vec3(speed, 0, 0);
  b.pose.position = Vec3(0.03, 0, 0);
  b.velocity = Vec3(-speed, 0, 0);
  world->add_clump(a);
  world->add_clump(b);
  return world;
}

std::unique_ptr<World> make_tripod_pile(int clumps, int stray) {
  TestMaterial m;
  m.pair = Interaction{0.5, 0.5, 0.05};
  Model model = single_material_model(m, 2e-5, Vec3(0, 0, -9.81));
  add_tripod_template(model, 0.01, 0.018);  // overlapping spheres
  KinematicPart box;
  box.name = "box";
  box.mesh = make_box_mesh(Vec3(-0.05, -0.05, 0.0), Vec3(0.05, 0.05, 0.5));
  box.motion = std::make_shared<StaticMotion>(Pose{});
  model.parts.push_back(box);
  auto world = std::make_unique<World>(std::move(model));
  for (int i = 0; i < clumps; ++i) {
    ClumpInit c;
    c.pose.position = Vec3(0.02 * ((i % 3) - 1), 0.02 * (((i / 3) % 2) - 0.5), 0.03 + 0.03 * i);
    if (i == stray) c.pose.position = Vec3(10.0, 0.0, 1.0);
    c.pose.orientation = Quat(Eigen::AngleAxisd(0.7 * i, Vec3(1, 0.3 * i, 0.5).normalized()));
    c.angular_velocity = Vec3(0.5 * i, -1.0, 2.0);
    world->add_clump(c);
  }
  return world;
}

}  // namespace spudsim
