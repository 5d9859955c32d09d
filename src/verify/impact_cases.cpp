#include "verify/impact_cases.h"

#include <cmath>
#include <sstream>

#include "verify/liggghts_reference.h"
#include "verify/test_worlds.h"

namespace spudsim {

namespace {

double effective_youngs_same(const ImpactSetup& s) {
  return s.youngs / (2.0 * (1.0 - s.poisson * s.poisson));  // Eq 11 with two identical materials
}

double sphere_mass(const ImpactSetup& s) { return s.density * 4.0 / 3.0 * M_PI * std::pow(s.radius, 3); }

Model impact_model(const ImpactSetup& s, double effective_radius, double effective_mass) {
  const double vn = s.speed * std::cos(s.angle_deg * M_PI / 180.0);
  const HertzPrediction h = hertz_prediction(effective_radius, effective_mass, effective_youngs_same(s), vn);
  TestMaterial m{s.density, s.youngs, s.poisson, Interaction{s.restitution, s.friction, 0.0}};
  Model model = single_material_model(m, h.duration / s.steps_per_contact);
  model.contact = s.options;
  add_sphere_template(model, s.radius);
  return model;
}

std::string describe(const ContactLawOptions& o) {
  std::ostringstream out;
  out << (o.coulomb_cap == CoulombCap::kTangentialSpring ? "cap=spring" : "cap=total") << ", "
      << (o.friction_load == FrictionLoad::kCompressiveOnly ? "load=max(Fn,0)" : "load=|Fn|") << ", "
      << (o.clip_attractive_normal ? "clip" : "no clip");
  return out.str();
}

// Steps until the contact is over, recording the peaks. `contact_now` reports the current overlap and
// normal force of the watched contact (0, 0 when there is none).
template <class Probe>
void run_through_contact(World& world, ImpactRecord& r, Probe contact_now) {
  bool touched = false;
  std::uint64_t first = 0, last = 0;
  const std::uint64_t limit = world.step_count() + 200000;
  while (world.step_count() < limit) {
    world.step();
    double overlap = 0.0, force = 0.0;
    if (contact_now(overlap, force)) {
      if (!touched) first = world.step_count();
      touched = true;
      last = world.step_count();
      r.max_overlap = std::max(r.max_overlap, overlap);
      r.max_normal_force = std::max(r.max_normal_force, force);
    } else if (touched) {
      break;
    }
  }
  // The contact exists in the steps first..last (forces evaluated at the start of each), so it spans
  // last - first + 1 intervals of dt.
  r.contact_duration = double(last - first + 1) * world.model().dt;
}

}  // namespace

HertzPrediction hertz_prediction(double R, double m, double E, double v) {
  HertzPrediction h;
  h.max_overlap = std::pow(15.0 * m * v * v / (16.0 * E * std::sqrt(R)), 0.4);
  h.max_force = 4.0 / 3.0 * E * std::sqrt(R) * std::pow(h.max_overlap, 1.5);
  h.duration = 2.9432 * h.max_overlap / v;
  return h;
}

ImpactRecord simulate_wall_impact(const ImpactSetup& s) {
  Model model = impact_model(s, s.radius, sphere_mass(s));
  add_plate(model, 1.0, 1);
  World world(std::move(model));
  const double theta = s.angle_deg * M_PI / 180.0;
  ClumpInit init;
  init.pose.position = Vec3(0, 0, s.radius + 1e-4);
  init.velocity = s.speed * Vec3(std::sin(theta), 0.0, -std::cos(theta));
  world.add_clump(init);
  ImpactRecord r;
  r.vn_in = init.velocity.z();
  r.vt_in = init.velocity.x();
  run_through_contact(world, r, [&](double& overlap, double& force) {
    if (world.contacts().sphere_wall.empty()) return false;
    overlap = world.contacts().sphere_wall.front().overlap;
    force = world.parts()[0].force.z() * -1.0;  // the wall feels the opposite of the sphere
    return true;
  });
  const ParticleState& p = world.particles();
  r.vn_out = p.velocity[0].z();
  r.vt_out = p.velocity[0].x();
  r.omega_out = p.angular_velocity[0].y();  // rolling along +x on a floor below spins about +y
  return r;
}

ImpactRecord simulate_pair_impact(const ImpactSetup& s) {
  const double m = sphere_mass(s);
  Model model = impact_model(s, 0.5 * s.radius, 0.5 * m);
  World world(std::move(model));
  ClumpInit a, b;
  a.pose.position = Vec3(0, 0, s.radius + 1e-4);
  a.velocity = Vec3(0, 0, -0.5 * s.speed);
  b.pose.position = Vec3(0, 0, -s.radius - 1e-4);
  b.velocity = Vec3(0, 0, 0.5 * s.speed);
  world.add_clump(a);
  world.add_clump(b);
  ImpactRecord r;
  r.vn_in = -s.speed;
  run_through_contact(world, r, [&](double& overlap, double& force) {
    if (world.contacts().sphere_sphere.empty()) return false;
    overlap = world.contacts().sphere_sphere.front().overlap;
    force = std::abs(world.particles().force[0].z());
    return true;
  });
  r.vn_out = world.particles().velocity[0].z() - world.particles().velocity[1].z();
  return r;
}

CaseResults normal_impact_cases() {
  CaseResults out;
  ImpactSetup s;
  s.restitution = 1.0;  // elastic: Hertz theory holds without damping
  const double E = effective_youngs_same(s), m = sphere_mass(s);
  const std::string src = "Hertz theory (Johnson 1985, 11.2)";
  const std::string conv = "e = 1 (no damping), dt = t_c/2000";
  {
    const ImpactRecord r = simulate_wall_impact(s);
    const HertzPrediction h = hertz_prediction(s.radius, m, E, s.speed);
    out.push_back(
        {"normal impact sphere-wall", "contact duration [s]", r.contact_duration, h.duration, 0.01, false, src, conv});
    out.push_back(
        {"normal impact sphere-wall", "max overlap [m]", r.max_overlap, h.max_overlap, 0.01, false, src, conv});
    out.push_back(
        {"normal impact sphere-wall", "max force [N]", r.max_normal_force, h.max_force, 0.01, false, src, conv});
  }
  {
    const ImpactRecord r = simulate_pair_impact(s);
    const HertzPrediction h = hertz_prediction(0.5 * s.radius, 0.5 * m, E, s.speed);
    out.push_back({"normal impact sphere-sphere", "contact duration [s]", r.contact_duration, h.duration, 0.01, false,
                   src, conv});
    out.push_back(
        {"normal impact sphere-sphere", "max overlap [m]", r.max_overlap, h.max_overlap, 0.01, false, src, conv});
    out.push_back(
        {"normal impact sphere-sphere", "max force [N]", r.max_normal_force, h.max_force, 0.01, false, src, conv});
  }
  return out;
}

CaseResults restitution_cases() {
  CaseResults out;
  for (double e : {0.15, 0.37, 0.5, 0.79, 0.95}) {
    ImpactSetup s;
    s.restitution = e;
    const ImpactRecord wall = simulate_wall_impact(s);
    std::ostringstream name;
    name << "restitution sphere-wall e=" << e;
    out.push_back({name.str(), "vn_out/|vn_in|", wall.vn_out / -wall.vn_in, e, 0.01, false,
                   "input e (Eqs 14-15 damping)", describe(s.options)});
    const ImpactRecord pair = simulate_pair_impact(s);
    std::ostringstream pname;
    pname << "restitution sphere-sphere e=" << e;
    out.push_back({pname.str(), "vn_out/|vn_in|", pair.vn_out / -pair.vn_in, e, 0.01, false,
                   "input e (Eqs 14-15 damping)", describe(s.options)});
  }
  return out;
}

CaseResults oblique_walton_cases() {
  // Gross sliding throughout the contact when tan(theta) > 7/2 mu (1 + e) (solid sphere): theta > 57.6
  // deg for mu 0.3, e 0.5. Rigid-body theory (Walton 1993) then gives, with the achieved e:
  //   vt_out = vt_in - mu (1 + e) |vn_in|,  omega_out R = 5/2 mu (1 + e) |vn_in|,
  //   rebound angle = atan(vt_out / (e |vn_in|)).
  // Theory assumes Coulomb's law on the whole contact: friction impulse = mu * net normal impulse. Two
  // conventions are needed for the model to obey that exactly, so this case uses both: the cap on the
  // total tangential force (else the tangential damper exceeds mu Fn at first touch), and clipping of
  // the attractive normal force (else the normal impulse includes an attractive tail while friction acts
  // only in the compressive part: the friction impulse then exceeds mu times the net impulse by 2-3 %).
  // The achieved e (about 0.55 for input 0.5 once clipped) enters the theory.
  CaseResults out;
  ContactLawOptions o;
  o.coulomb_cap = CoulombCap::kTotalTangential;
  o.clip_attractive_normal = true;
  for (double angle : {65.0, 70.0, 75.0, 80.0, 85.0}) {
    ImpactSetup s;
    s.angle_deg = angle;
    s.options = o;
    const ImpactRecord r = simulate_wall_impact(s);
    const double e = r.vn_out / -r.vn_in;
    const double impulse = s.friction * (1.0 + e) * -r.vn_in;
    const double vt = r.vt_in - impulse;
    std::ostringstream name;
    name << "oblique impact (Walton) " << angle << " deg";
    const std::string src = "Walton (1993) rigid-body impact, gross sliding";
    out.push_back({name.str(), "vt_out [m/s]", r.vt_out, vt, 0.01, false, src, describe(o)});
    out.push_back(
        {name.str(), "omega_out R [m/s]", r.omega_out * s.radius, 2.5 * impulse, 0.01, false, src, describe(o)});
    out.push_back({name.str(), "rebound angle [deg]", std::atan2(r.vt_out, r.vn_out) * 180.0 / M_PI,
                   std::atan2(vt, e * -r.vn_in) * 180.0 / M_PI, 0.01, false, src, describe(o)});
  }
  return out;
}

CaseResults oblique_liggghts_cases() {
  // Same impacts and conventions as tests/reference/liggghts/oblique_impact.in: LIGGGHTS 3.8 caps the
  // tangential spring against mu |Fn| (attractive Fn included) and does not clip Fn.
  CaseResults out;
  ContactLawOptions o;
  o.coulomb_cap = CoulombCap::kTangentialSpring;
  o.friction_load = FrictionLoad::kAbsoluteNormal;
  const std::string src = "LIGGGHTS 3.8 (tests/reference/liggghts)";
  for (const LiggghtsImpact& ref : liggghts_oblique_reference()) {
    ImpactSetup s;
    s.angle_deg = ref.theta_deg;
    s.options = o;
    const ImpactRecord r = simulate_wall_impact(s);
    std::ostringstream name;
    name << "oblique impact (LIGGGHTS) " << ref.theta_deg << " deg";
    out.push_back({name.str(), "vt_out [m/s]", r.vt_out, ref.vt_out, 0.02, false, src, describe(o)});
    out.push_back({name.str(), "vn_out [m/s]", r.vn_out, ref.vn_out, 0.02, false, src, describe(o)});
    out.push_back({name.str(), "omega_out [rad/s]", r.omega_out, ref.omega_out, 0.02, false, src, describe(o)});
  }
  return out;
}

}  // namespace spudsim
