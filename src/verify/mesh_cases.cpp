#include "verify/mesh_cases.h"

#include <algorithm>
#include <cmath>

#include "verify/test_worlds.h"

namespace spudsim {

namespace {
constexpr double kRadius = 0.02;  // m
constexpr double kG = 9.81;       // m/s^2
constexpr double kDt = 2.0e-5;    // s

// Inverted square pyramid with its apex at the origin: 4 faces rising at `angle` to the horizontal up
// to height h, each face a triangle (apex, two rim corners) subdivided into n^2 similar triangles.
TriangleMesh pyramid_cup(int n, double angle, double h) {
  const double half = h / std::tan(angle);  // rim half-width
  const Vec3 corners[4] = {Vec3(half, half, h), Vec3(-half, half, h), Vec3(-half, -half, h), Vec3(half, -half, h)};
  TriangleMesh m;
  for (int f = 0; f < 4; ++f) {
    const Vec3 a = Vec3::Zero(), b = corners[f], c = corners[(f + 1) % 4];
    // Barycentric grid: vertex (i, j) = a + i/n (b - a) + j/n (c - a), i + j <= n.
    const int base = int(m.vertices.size());
    auto index = [&](int i, int j) { return base + i * (n + 1) - i * (i - 1) / 2 + j; };
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n - i; ++j) m.vertices.push_back(a + (double(i) / n) * (b - a) + (double(j) / n) * (c - a));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n - i; ++j) {
        m.triangles.push_back({index(i, j), index(i + 1, j), index(i, j + 1)});
        if (j < n - i - 1) m.triangles.push_back({index(i + 1, j), index(i + 1, j + 1), index(i, j + 1)});
      }
  }
  return m;
}
}  // namespace

double sliding_velocity_after(int cells, double v0, double time) {
  TestMaterial m;
  m.pair = Interaction{0.5, 0.3, 0.0};
  Model model = single_material_model(m, kDt, Vec3(0, 0, -kG));
  add_sphere_template(model, kRadius);
  // 0.5 m plate: with 32 cells a triangle edge is crossed every ~16 mm of the ~90 mm slide.
  add_plate(model, 0.5, cells, Pose{Vec3(0.2, 0.0013, 0), Quat::Identity()});
  World world(std::move(model));
  ClumpInit init;
  init.pose.position = Vec3(0, 0, kRadius - 3.0e-5);
  init.velocity = Vec3(v0, 0, 0);
  world.add_clump(init);
  while (world.time() < time - 0.5 * kDt) world.step();
  return world.particles().velocity[0].x();
}

CupRecord sphere_in_pyramid_cup(int subdivisions, double wall_angle_deg) {
  TestMaterial m;
  m.pair = Interaction{0.3, 0.3, 0.0};
  Model model = single_material_model(m, kDt, Vec3(0, 0, -kG));
  const int sphere = add_sphere_template(model, kRadius);
  KinematicPart cup;
  cup.name = "cup";
  cup.mesh = pyramid_cup(subdivisions, wall_angle_deg * M_PI / 180.0, 0.08);
  cup.motion = std::make_shared<StaticMotion>(Pose{});
  model.parts.push_back(cup);
  const double mass = model.templates[sphere].mass;
  World world(std::move(model));
  ClumpInit init;
  // Centre where the sphere just touches all four faces: distance R from each face plane.
  init.pose.position = Vec3(0, 0, kRadius / std::cos(wall_angle_deg * M_PI / 180.0));
  world.add_clump(init);
  while (world.time() < 0.5) world.step();
  CupRecord r;
  r.contacts = int(world.contacts().sphere_wall.size());
  r.support_over_weight = -world.parts()[0].force.z() / (mass * kG);
  double lo = 1e300, hi = 0, sum = 0;
  for (const auto& c : world.contacts().sphere_wall) {
    lo = std::min(lo, c.overlap);
    hi = std::max(hi, c.overlap);
    sum += c.overlap;
  }
  r.overlap_spread = r.contacts ? (hi - lo) / (sum / r.contacts) : 0.0;
  return r;
}

double carried_speed(double plate_speed, double time) {
  TestMaterial m;
  // The 10-sphere potato rests on its two middle spheres, whose centres are at the height of its centre
  // of mass: without rolling resistance it rocks like a ball and never settles to the plate's speed. So
  // this case uses the paper's potato-steel pair (Table 4: e 0.71, mu_s 0.445, mu_r 0.269).
  m.pair = Interaction{0.71, 0.445, 0.269};
  Model model = single_material_model(m, kDt, Vec3(0, 0, -kG));
  const int potato = add_reference_potato_template(model);
  add_plate(model, 2.0, 4, {},
            std::make_shared<LinearMotion>(Pose{Vec3(0.5, 0, 0), Quat::Identity()}, Vec3(plate_speed, 0, 0)));
  World world(std::move(model));
  ClumpInit init;
  init.template_id = potato;
  init.pose = world.model().templates[potato].body_pose(Pose{Vec3(0, 0, 0.0315 + 0.002), Quat::Identity()});
  world.add_clump(init);
  while (world.time() < time - 0.5 * kDt) world.step();
  return world.particles().velocity[0].x();
}

CaseResults mesh_contact_cases() {
  CaseResults out;
  {
    // Sliding phase lasts 2 v0 / (7 mu g) = 0.19 s for v0 = 2 m/s: look at 0.1 s.
    const double v0 = 2.0, t = 0.1, mu = 0.3;
    const double coarse = sliding_velocity_after(1, v0, t);
    const double fine = sliding_velocity_after(32, v0, t);
    const std::string conv = "default conventions";
    out.push_back({"sphere sliding on 2-triangle plate", "velocity loss over 0.1 s [m/s]", v0 - coarse, mu * kG * t,
                   0.01, false, "Coulomb sliding: dv = mu g t", conv});
    out.push_back({"sphere sliding on 2048-triangle plate", "velocity loss over 0.1 s [m/s]", v0 - fine, v0 - coarse,
                   0.01, false, "the same slide on 2 triangles", conv});
  }
  {
    const CupRecord r = sphere_in_pyramid_cup(6, 45.0);
    const std::string src = "4 faces touch a sphere resting in a square pyramid";
    out.push_back({"sphere in 576-triangle pyramid cup", "contacts", double(r.contacts), 4.0, 0.0, true, src, ""});
    out.push_back({"sphere in 576-triangle pyramid cup", "vertical support / weight", r.support_over_weight, 1.0, 0.005,
                   false, "static equilibrium", ""});
    out.push_back({"sphere in 576-triangle pyramid cup", "overlap spread (max-min)/mean", r.overlap_spread, 0.0, 0.01,
                   true, "symmetry: equal load on the 4 faces", ""});
  }
  {
    const double v = 0.2;
    out.push_back({"potato (10 spheres) on moving plate", "speed after 0.5 s [m/s]", carried_speed(v, 0.5), v, 0.005,
                   false, "carried at the plate's speed", "Table 4 potato-steel pair"});
  }
  return out;
}

}  // namespace spudsim
