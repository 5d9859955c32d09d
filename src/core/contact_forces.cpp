#include "core/contact_forces.h"

#include <algorithm>
#include <cstdint>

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

void sphere_sphere_effect(const ContactForceInputs& in, const SphereSphereContact& c, const SphereArrays& spheres,
                          const FrictionFactors* factors, const ParticleState& p, Vec3 xi, PairEffect& e) {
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

  const ContactForce f = hertz_mindlin(k, coeff, in.options, in.dt, xi);
  e.displacement = xi;
  e.force_on_a = f.force_on_a;
  e.torque_a = lever_a.cross(f.force_on_a);
  e.torque_b = lever_b.cross(f.force_on_a);
  if (in.options.rolling_model == RollingModel::kEdemOwnAngularVelocity) {
    // Eq 6 with each body's own omega: every contact's torque is along -omega_hat of that body, so only
    // the magnitudes are summed and the integrator applies them against the rotation.
    e.resistance_a = coeff.rolling_friction * f.normal_spring * lever_a.norm();
    e.resistance_b = coeff.rolling_friction * f.normal_spring * lever_b.norm();
  } else {
    const Vec3 w = p.angular_velocity[a] - p.angular_velocity[b];
    const double w_norm = w.norm();
    const Vec3 axis = w_norm > 0.0 ? Vec3(w / w_norm) : Vec3::UnitZ();
    e.rolling_torque = relative_rolling_torque(
        coeff.rolling_friction, f.normal_spring, k.effective_radius, w,
        inverse_inertia_about(ta, p.orientation[a], axis) + inverse_inertia_about(tb, p.orientation[b], axis), in.dt);
  }
}

// Adds one contact's effect to its two clumps (and its history to `next`), in the order of the original
// fused loop, so that the serial and the threaded paths form every sum alike.
void add_pair_effect(const SphereSphereContact& c, const PairEffect& e, const SphereArrays& spheres, bool edem,
                     ParticleState& p, std::vector<PairHistory>& next) {
  const int a = spheres.body[c.sphere_a], b = spheres.body[c.sphere_b];
  next.push_back(PairHistory{c.key(), e.displacement});
  p.force[a] += e.force_on_a;
  p.force[b] -= e.force_on_a;
  p.torque[a] += e.torque_a;
  p.torque[b] -= e.torque_b;
  if (edem) {
    p.rolling_resistance[a] += e.resistance_a;
    p.rolling_resistance[b] += e.resistance_b;
  } else {
    p.rolling_torque[a] += e.rolling_torque;
    p.rolling_torque[b] -= e.rolling_torque;
  }
}

void sphere_sphere_forces(const ContactForceInputs& in, const ContactList& contacts, const SphereArrays& spheres,
                          const FrictionFactors* factors, ParticleState& p, ContactHistory& history, ThreadPool& pool,
                          std::vector<PairEffect>& effects) {
  const std::vector<SphereSphereContact>& list = contacts.sphere_sphere;
  const std::vector<PairHistory>& old = history.pairs;
  const bool edem = in.options.rolling_model == RollingModel::kEdemOwnAngularVelocity;
  std::vector<PairHistory> next;
  next.reserve(list.size());
  if (pool.size() == 1) {  // one thread: each effect added as it is found, no buffer to fill and read back
    std::size_t cursor = 0;
    PairEffect e;
    for (const SphereSphereContact& c : list) {
      sphere_sphere_effect(in, c, spheres, factors, p, take_pair_history(old, cursor, c.key()), e);
      add_pair_effect(c, e, spheres, edem, p, next);
    }
    history.pairs.swap(next);
    return;
  }
  effects.resize(list.size());
  pool.for_chunks(list.size(), [&](std::size_t begin, std::size_t end, int) {
    if (begin == end) return;
    // Both lists are sorted by key: a merge-join from where this chunk's first key would be.
    std::size_t cursor =
        std::size_t(std::lower_bound(old.begin(), old.end(), list[begin].key(),
                                     [](const PairHistory& h, std::uint64_t key) { return h.key < key; }) -
                    old.begin());
    for (std::size_t k = begin; k < end; ++k)
      sphere_sphere_effect(in, list[k], spheres, factors, p, take_pair_history(old, cursor, list[k].key()), effects[k]);
  });
  for (std::size_t k = 0; k < list.size(); ++k)  // in contact order: the sums do not depend on threads
    add_pair_effect(list[k], effects[k], spheres, edem, p, next);
  history.pairs.swap(next);
}

void sphere_wall_effect(const ContactForceInputs& in, const SphereWallContact& c, const SphereArrays& spheres,
                        const FrictionFactors* factors, const ParticleState& p, const std::vector<PartState>& parts,
                        Vec3 xi, WallEffect& e) {
  const int body = spheres.body[c.sphere];
  const ClumpTemplate& t = in.templates[p.template_id[body]];
  const KinematicPart& part = in.parts[c.part];
  const PartState& ps = parts[c.part];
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
  e.displacement = xi;
  e.force_on_sphere = f.force_on_a;
  e.torque = lever.cross(f.force_on_a);
  e.part_torque = (c.point - ps.pose.position).cross(f.force_on_a);
  if (in.options.rolling_model == RollingModel::kEdemOwnAngularVelocity) {
    e.resistance = coeff.rolling_friction * f.normal_spring * lever.norm();  // Eq 6
  } else {
    const Vec3 w = p.angular_velocity[body] - ps.twist.angular;
    const double w_norm = w.norm();
    const Vec3 axis = w_norm > 0.0 ? Vec3(w / w_norm) : Vec3::UnitZ();
    e.rolling_torque = relative_rolling_torque(coeff.rolling_friction, f.normal_spring, k.effective_radius, w,
                                               inverse_inertia_about(t, p.orientation[body], axis), in.dt);
  }
}

// The contacts of one (sphere, part) key, list[begin, end): each inherits the previous step's history of
// that key whose normal is closest (within 60 degrees) to its own, each history at most once.
void sphere_wall_group(const ContactForceInputs& in, const std::vector<SphereWallContact>& list, std::size_t begin,
                       std::size_t end, const std::vector<WallHistory>& old, std::size_t& cursor,
                       const SphereArrays& spheres, const FrictionFactors* factors, const ParticleState& p,
                       const std::vector<PartState>& parts, std::vector<bool>& used, std::vector<WallEffect>& effects) {
  const std::uint64_t key = list[begin].key();
  while (cursor < old.size() && old[cursor].key < key) ++cursor;
  std::size_t old_end = cursor;
  while (old_end < old.size() && old[old_end].key == key) ++old_end;
  used.assign(old_end - cursor, false);
  for (std::size_t ci = begin; ci < end; ++ci) {
    const SphereWallContact& c = list[ci];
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
    sphere_wall_effect(in, c, spheres, factors, p, parts, xi, effects[ci]);
  }
}

void sphere_wall_forces(const ContactForceInputs& in, const ContactList& contacts, const SphereArrays& spheres,
                        const FrictionFactors* factors, ParticleState& p, std::vector<PartState>& parts,
                        ContactHistory& history, ThreadPool& pool, std::vector<WallEffect>& effects) {
  const std::vector<WallHistory>& old = history.walls;
  const auto& list = contacts.sphere_wall;
  effects.resize(list.size());
  pool.for_chunks(list.size(), [&](std::size_t begin, std::size_t end, int) {
    // A chunk takes the key groups that start in it, whole (a group may run past its end).
    while (begin > 0 && begin < end && list[begin].key() == list[begin - 1].key()) ++begin;
    if (begin >= end) return;
    std::size_t cursor =
        std::size_t(std::lower_bound(old.begin(), old.end(), list[begin].key(),
                                     [](const WallHistory& h, std::uint64_t key) { return h.key < key; }) -
                    old.begin());
    std::vector<bool> used;
    for (std::size_t group = begin; group < end;) {
      std::size_t group_end = group;
      while (group_end < list.size() && list[group_end].key() == list[group].key()) ++group_end;
      sphere_wall_group(in, list, group, group_end, old, cursor, spheres, factors, p, parts, used, effects);
      group = group_end;
    }
  });
  std::vector<WallHistory> next;
  next.reserve(list.size());
  const bool edem = in.options.rolling_model == RollingModel::kEdemOwnAngularVelocity;
  for (std::size_t k = 0; k < list.size(); ++k) {  // in contact order: the sums do not depend on threads
    const SphereWallContact& c = list[k];
    const WallEffect& e = effects[k];
    const int body = spheres.body[c.sphere];
    PartState& ps = parts[c.part];
    next.push_back(WallHistory{c.key(), c.normal, e.displacement});
    p.force[body] += e.force_on_sphere;
    p.torque[body] += e.torque;
    ps.force -= e.force_on_sphere;
    ps.torque -= e.part_torque;
    if (edem)
      p.rolling_resistance[body] += e.resistance;
    else
      p.rolling_torque[body] += e.rolling_torque;
  }
  history.walls.swap(next);
}

}  // namespace

void compute_contact_forces(const ContactForceInputs& in, const ContactList& contacts, const SphereArrays& spheres,
                            ParticleState& particles, std::vector<PartState>& part_states, ContactHistory& history,
                            ThreadPool& pool, ContactForceScratch& scratch) {
  reset_accumulators(in, particles, part_states);
  // Off by default (nullptr): every contact uses its pair's coefficients as they are.
  sphere_sphere_forces(in, contacts, spheres, in.friction_factors, particles, history, pool, scratch.pairs);
  sphere_wall_forces(in, contacts, spheres, in.friction_factors, particles, part_states, history, pool, scratch.walls);
}

void compute_contact_forces(const ContactForceInputs& in, const ContactList& contacts, const SphereArrays& spheres,
                            ParticleState& particles, std::vector<PartState>& part_states, ContactHistory& history) {
  ThreadPool serial(1);
  ContactForceScratch scratch;
  compute_contact_forces(in, contacts, spheres, particles, part_states, history, serial, scratch);
}

}  // namespace spudsim
