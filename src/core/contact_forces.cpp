#include "core/contact_forces.h"

#include <algorithm>

namespace spudsim {

PairTable make_pair_table(const MaterialTable& materials) {
  PairTable t;
  t.materials = materials.size();
  t.entries.resize(t.materials * t.materials);
  for (std::size_t a = 0; a < t.materials; ++a)
    for (std::size_t b = 0; b < t.materials; ++b)
      if (materials.has_interaction(a, b))
        t.entries[a * t.materials + b] =
            PairCoefficients::from(materials.material(a), materials.material(b), materials.interaction(a, b));
  return t;
}

namespace {

// Inverse inertia of a clump about the unit world axis `axis` (1/(kg m^2)): axis . R I^-1 R^T axis.
double inverse_inertia_about(const ClumpTemplate& t, const Quat& orientation, const Vec3& axis) {
  const Vec3 body = orientation.conjugate() * axis;
  return body.cwiseQuotient(t.principal_inertia).dot(body);
}

// Eq 6, LIGGGHTS variant: -mu_r F_n^s R* w_hat on body a (and the opposite on b) with w the relative
// angular velocity. The torque is constant while w != 0, so on a nearly still pair it would flip the
// relative rotation every step; it is limited per contact to the size that brings w to zero within the
// step, using the pair's inverse inertia about w (inverse_inertia_sum = 1/I_a + 1/I_b, or 1/I_a at a wall).
Vec3 relative_rolling_torque(double rolling_friction, double normal_spring, double effective_radius,
                             const Vec3& relative_omega, double inverse_inertia_sum, double dt) {
  const Vec3 t = rolling_resistance_torque(rolling_friction, normal_spring, effective_radius, relative_omega);
  const double size = t.norm();
  const double stopping = relative_omega.norm() / (inverse_inertia_sum * dt);
  return size > stopping ? Vec3(t * (stopping / size)) : t;
}

void reset_accumulators(const ContactForceInputs& in, ParticleState& p, std::vector<PartState>& parts) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.force[i] = in.templates[p.template_id[i]].mass * in.gravity;  // Eq 4: + m g
    p.torque[i].setZero();
    p.rolling_torque[i].setZero();
    p.rolling_resistance[i] = 0.0;
  }
  for (PartState& s : parts) {
    s.force.setZero();
    s.torque.setZero();
  }
}

// The history of `key` from the previous step, or zero: a merge-join, since both lists are sorted.
Vec3 take_pair_history(const std::vector<PairHistory>& old, std::size_t& cursor, std::uint64_t key) {
  while (cursor < old.size() && old[cursor].key < key) ++cursor;
  return (cursor < old.size() && old[cursor].key == key) ? old[cursor].displacement : Vec3::Zero();
}

// The pair's coefficients with the friction factors of the clumps in contact (b < 0: a wall).
PairCoefficients varied(const PairCoefficients& pair, const FrictionFactors& f, int a, int b) {
  PairCoefficients c = pair;
  c.static_friction *= b < 0 ? f.static_factor[a] : 0.5 * (f.static_factor[a] + f.static_factor[b]);
  c.rolling_friction *= b < 0 ? f.rolling_factor[a] : 0.5 * (f.rolling_factor[a] + f.rolling_factor[b]);
  return c;
}

void sphere_sphere_forces(const ContactForceInputs& in, const ContactList& contacts, const SphereArrays& spheres,
                          const FrictionFactors* factors, ParticleState& p, ContactHistory& history) {
  std::vector<PairHistory> next;
  next.reserve(contacts.sphere_sphere.size());
  std::size_t cursor = 0;
  for (const SphereSphereContact& c : contacts.sphere_sphere) {
    const int a = spheres.body[c.sphere_a], b = spheres.body[c.sphere_b];
    const ClumpTemplate& ta = in.templates[p.template_id[a]];
    const ClumpTemplate& tb = in.templates[p.template_id[b]];
    const Vec3 lever_a = c.point - p.position[a];
    const Vec3 lever_b = c.point - p.position[b];
    ContactKinematics k;
    k.overlap = c.overlap;
    k.normal = c.normal;
    k.relative_velocity =
        (p.velocity[a] + p.angular_velocity[a].cross(lever_a)) - (p.velocity[b] + p.angular_velocity[b].cross(lever_b));
    const double ra = spheres.radius[c.sphere_a], rb = spheres.radius[c.sphere_b];
    k.effective_radius = ra * rb / (ra + rb);                    // Eq 5
    k.effective_mass = ta.mass * tb.mass / (ta.mass + tb.mass);  // Eq 15
    const PairCoefficients coeff =
        factors ? varied(in.pairs.at(ta.material, tb.material), *factors, a, b) : in.pairs.at(ta.material, tb.material);

    Vec3 xi = take_pair_history(history.pairs, cursor, c.key());
    const ContactForce f = hertz_mindlin(k, coeff, in.options, in.dt, xi);
    next.push_back(PairHistory{c.key(), xi});

    p.force[a] += f.force_on_a;
    p.force[b] -= f.force_on_a;
    p.torque[a] += lever_a.cross(f.force_on_a);
    p.torque[b] -= lever_b.cross(f.force_on_a);
    if (in.options.rolling_model == RollingModel::kEdemOwnAngularVelocity) {
      // Eq 6 with each body's own omega: every contact's torque is along -omega_hat of that body, so only
      // the magnitudes are summed here and the integrator applies them against the rotation.
      p.rolling_resistance[a] += coeff.rolling_friction * f.normal_spring * lever_a.norm();
      p.rolling_resistance[b] += coeff.rolling_friction * f.normal_spring * lever_b.norm();
    } else {
      const Vec3 w = p.angular_velocity[a] - p.angular_velocity[b];
      const double w_norm = w.norm();
      const Vec3 axis = w_norm > 0.0 ? Vec3(w / w_norm) : Vec3::UnitZ();
      const Vec3 t = relative_rolling_torque(
          coeff.rolling_friction, f.normal_spring, k.effective_radius, w,
          inverse_inertia_about(ta, p.orientation[a], axis) + inverse_inertia_about(tb, p.orientation[b], axis), in.dt);
      p.rolling_torque[a] += t;
      p.rolling_torque[b] -= t;
    }
  }
  history.pairs.swap(next);
}

void sphere_wall_forces(const ContactForceInputs& in, const ContactList& contacts, const SphereArrays& spheres,
                        const FrictionFactors* factors, ParticleState& p, std::vector<PartState>& parts,
                        ContactHistory& history) {
  std::vector<WallHistory> next;
  next.reserve(contacts.sphere_wall.size());
  const std::vector<WallHistory>& old = history.walls;
  std::size_t cursor = 0;
  std::vector<bool> used;
  const auto& list = contacts.sphere_wall;
  for (std::size_t begin = 0; begin < list.size();) {
    const std::uint64_t key = list[begin].key();
    std::size_t end = begin;
    while (end < list.size() && list[end].key() == key) ++end;
    while (cursor < old.size() && old[cursor].key < key) ++cursor;
    std::size_t old_end = cursor;
    while (old_end < old.size() && old[old_end].key == key) ++old_end;
    used.assign(old_end - cursor, false);

    for (std::size_t ci = begin; ci < end; ++ci) {
      const SphereWallContact& c = list[ci];
      // Inherit the history whose normal is closest (within 60 degrees) to this contact's.
      Vec3 xi = Vec3::Zero();
      int best = -1;
      double best_dot = 0.5;
      for (std::size_t h = cursor; h < old_end; ++h) {
        const double d = old[h].normal.dot(c.normal);
        if (!used[h - cursor] && d > best_dot) {
          best_dot = d;
          best = int(h);
        }
      }
      if (best >= 0) {
        used[best - cursor] = true;
        xi = old[best].displacement;
      }

      const int body = spheres.body[c.sphere];
      const ClumpTemplate& t = in.templates[p.template_id[body]];
      const KinematicPart& part = in.parts[c.part];
      PartState& ps = parts[c.part];
      const Vec3 lever = c.point - p.position[body];
      ContactKinematics k;
      k.overlap = c.overlap;
      k.normal = c.normal;
      k.relative_velocity = p.velocity[body] + p.angular_velocity[body].cross(lever) - ps.twist.velocity_at(c.point);
      k.effective_radius = spheres.radius[c.sphere];  // wall: infinite radius
      k.effective_mass = t.mass;                      // kinematic wall: infinite mass
      const PairCoefficients coeff = factors ? varied(in.pairs.at(t.material, part.material), *factors, body, -1)
                                             : in.pairs.at(t.material, part.material);
      const ContactForce f = hertz_mindlin(k, coeff, in.options, in.dt, xi);
      next.push_back(WallHistory{key, c.normal, xi});

      p.force[body] += f.force_on_a;
      p.torque[body] += lever.cross(f.force_on_a);
      ps.force -= f.force_on_a;
      ps.torque -= (c.point - ps.pose.position).cross(f.force_on_a);
      if (in.options.rolling_model == RollingModel::kEdemOwnAngularVelocity) {
        p.rolling_resistance[body] += coeff.rolling_friction * f.normal_spring * lever.norm();  // Eq 6
      } else {
        const Vec3 w = p.angular_velocity[body] - ps.twist.angular;
        const double w_norm = w.norm();
        const Vec3 axis = w_norm > 0.0 ? Vec3(w / w_norm) : Vec3::UnitZ();
        p.rolling_torque[body] +=
            relative_rolling_torque(coeff.rolling_friction, f.normal_spring, k.effective_radius, w,
                                    inverse_inertia_about(t, p.orientation[body], axis), in.dt);
      }
    }
    begin = end;
  }
  history.walls.swap(next);
}

}  // namespace

void compute_contact_forces(const ContactForceInputs& in, const ContactList& contacts, const SphereArrays& spheres,
                            ParticleState& particles, std::vector<PartState>& part_states, ContactHistory& history) {
  reset_accumulators(in, particles, part_states);
  // Off by default (nullptr): every contact uses its pair's coefficients as they are.
  sphere_sphere_forces(in, contacts, spheres, in.friction_factors, particles, history);
  sphere_wall_forces(in, contacts, spheres, in.friction_factors, particles, part_states, history);
}

}  // namespace spudsim
