#include "verify/friction_cases.h"

#include <cmath>
#include <sstream>

#include "verify/test_worlds.h"

namespace spudsim {

namespace {

constexpr double kRadius = 0.02;  // m
constexpr double kG = 9.81;       // m/s^2
constexpr double kDt = 2.0e-5;    // s, ~1.8 % of the Rayleigh time of these spheres

// Gravity of a plate tilted by theta about y: the slope descends towards +x.
Vec3 tilted_gravity(double theta_deg) {
  const double t = theta_deg * M_PI / 180.0;
  return kG * Vec3(std::sin(t), 0.0, -std::cos(t));
}

// Places a body resting on the plate z = 0 with its lowest sphere at the static Hertz overlap, so the
// release transient is small.
double resting_height(double radius, double load, double youngs, double poisson) {
  const double E = youngs / (2.0 * (1.0 - poisson * poisson));
  const double overlap = std::pow(3.0 * load / (4.0 * E * std::sqrt(radius)), 2.0 / 3.0);
  return radius - overlap;
}

// Slope record over `duration` after `settle` s: the release from rest loads the tangential springs
// suddenly and the first elastic swing (up to twice the static load) can slip a few micrometres; that
// transient is not creep, so it is excluded.
SlopeRecord run_on_slope(World& world, double settle, double duration) {
  for (std::uint64_t i = 0, n = std::uint64_t(settle / world.model().dt); i < n; ++i) world.step();
  const double x0 = world.particles().position[0].x();
  const std::uint64_t steps = std::uint64_t(duration / world.model().dt);
  double v_half = 0.0;
  for (std::uint64_t i = 0; i < steps; ++i) {
    world.step();
    if (i + 1 == steps / 2) v_half = world.particles().velocity[0].x();
  }
  SlopeRecord r;
  r.displacement = world.particles().position[0].x() - x0;
  r.acceleration = (world.particles().velocity[0].x() - v_half) / (duration - double(steps / 2) * world.model().dt);
  return r;
}

std::string degrees(double theta) {
  std::ostringstream s;
  s << theta << " deg";
  return s.str();
}

}  // namespace

SlopeRecord tripod_on_slope(double theta_deg, double static_friction, double settle, double duration) {
  TestMaterial m;
  m.pair = Interaction{0.5, static_friction, 0.0};
  Model model = single_material_model(m, kDt, tilted_gravity(theta_deg));
  const int tripod = add_tripod_template(model, kRadius, 2.5 * kRadius);
  add_plate(model, 4.0, 1);
  const double mass = model.templates[tripod].mass;
  World world(std::move(model));
  ClumpInit init;
  init.template_id = tripod;
  init.pose.position =
      Vec3(0, 0, resting_height(kRadius, mass * kG * std::cos(theta_deg * M_PI / 180) / 3.0, m.youngs, m.poisson));
  world.add_clump(init);
  return run_on_slope(world, settle, duration);
}

SlopeRecord sphere_on_slope(double theta_deg, double rolling_friction, double settle, double duration) {
  TestMaterial m;
  m.pair = Interaction{0.5, 0.5, rolling_friction};
  Model model = single_material_model(m, kDt, tilted_gravity(theta_deg));
  const int sphere = add_sphere_template(model, kRadius);
  add_plate(model, 8.0, 1);
  const double mass = model.templates[sphere].mass;
  World world(std::move(model));
  ClumpInit init;
  init.template_id = sphere;
  init.pose.position =
      Vec3(0, 0, resting_height(kRadius, mass * kG * std::cos(theta_deg * M_PI / 180), m.youngs, m.poisson));
  world.add_clump(init);
  return run_on_slope(world, settle, duration);
}

double rolling_deceleration(double rolling_friction, double v0, double duration) {
  TestMaterial m;
  m.pair = Interaction{0.5, 0.5, rolling_friction};
  Model model = single_material_model(m, kDt, Vec3(0, 0, -kG));
  const int sphere = add_sphere_template(model, kRadius);
  add_plate(model, 8.0, 1, Pose{Vec3(1.5, 0, 0), Quat::Identity()});
  const double mass = model.templates[sphere].mass;
  World world(std::move(model));
  ClumpInit init;
  init.template_id = sphere;
  init.pose.position = Vec3(0, 0, resting_height(kRadius, mass * kG, m.youngs, m.poisson));
  init.velocity = Vec3(v0, 0, 0);
  init.angular_velocity = Vec3(0, v0 / kRadius, 0);  // rolling without slip along +x
  world.add_clump(init);
  // Least-squares slope of v(t) after a 0.1 s settling of the contact.
  const std::uint64_t skip = std::uint64_t(0.1 / kDt), steps = std::uint64_t(duration / kDt);
  for (std::uint64_t i = 0; i < skip; ++i) world.step();
  double st = 0, sv = 0, stt = 0, stv = 0;
  for (std::uint64_t i = 0; i < steps; ++i) {
    world.step();
    const double t = world.time(), v = world.particles().velocity[0].x();
    st += t;
    sv += v;
    stt += t * t;
    stv += t * v;
  }
  const double n = double(steps);
  return -(n * stv - st * sv) / (n * stt - st * st);
}

CaseResults static_friction_cases() {
  // A tripod cannot roll: it stays when tan(theta) < mu_s, and slides with a = g (sin - mu cos) above.
  CaseResults out;
  const double mu = 0.5;  // friction angle 26.57 deg
  const std::string src = "Coulomb: rest iff tan(theta) < mu_s";
  for (double theta : {15.0, 25.0}) {
    const SlopeRecord r = tripod_on_slope(theta, mu, 0.3, 1.0);
    out.push_back({"tripod at rest on slope " + degrees(theta), "creep over 1 s [m]", r.displacement, 0.0, 1e-6, true,
                   src, "mu_s 0.5, default conventions, after 0.3 s settling"});
  }
  for (double theta : {30.0, 40.0}) {
    const double t = theta * M_PI / 180.0;
    const SlopeRecord r = tripod_on_slope(theta, mu, 0.0, 0.5);
    out.push_back({"tripod sliding on slope " + degrees(theta), "acceleration [m/s^2]", r.acceleration,
                   kG * (std::sin(t) - mu * std::cos(t)), 0.01, false, "a = g (sin theta - mu_s cos theta)",
                   "mu_s 0.5, default conventions"});
  }
  return out;
}

CaseResults rolling_resistance_cases() {
  CaseResults out;
  const std::string conv = "EDEM model (own omega, r = |contact - centre|), limiter on";
  {
    const double mu_r = 0.05;
    out.push_back({"sphere rolling on plate", "deceleration [m/s^2]", rolling_deceleration(mu_r, 0.5, 0.5),
                   5.0 / 7.0 * mu_r * kG, 0.01, false, "a = 5/7 mu_r g (solid sphere)", conv});
  }
  const double mu_r = 0.1;  // rolling angle atan(0.1) = 5.71 deg
  {
    const SlopeRecord r = sphere_on_slope(4.0, mu_r, 0.5, 10.0);
    out.push_back({"sphere at rest on slope 4 deg (mu_r 0.1)", "creep over 10 s [m]", r.displacement, 0.0, 1e-5, true,
                   "rest iff tan(theta) < mu_r; the limiter keeps creep below 10 um", conv});
  }
  {
    const double t = 8.0 * M_PI / 180.0;
    const SlopeRecord r = sphere_on_slope(8.0, mu_r, 0.0, 1.0);
    out.push_back({"sphere rolling down slope 8 deg (mu_r 0.1)", "acceleration [m/s^2]", r.acceleration,
                   5.0 / 7.0 * kG * (std::sin(t) - mu_r * std::cos(t)), 0.01, false,
                   "a = 5/7 g (sin theta - mu_r cos theta)", conv});
  }
  return out;
}

}  // namespace spudsim
