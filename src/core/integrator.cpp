#include "core/integrator.h"

#include <algorithm>

namespace spudsim {

Vec3 angular_velocity_from_momentum(const ClumpTemplate& t, const Quat& orientation, const Vec3& momentum) {
  const Vec3 body = orientation.conjugate() * momentum;
  return orientation * Vec3(body.cwiseQuotient(t.principal_inertia));
}

Vec3 angular_momentum_from_velocity(const ClumpTemplate& t, const Quat& orientation, const Vec3& omega) {
  const Vec3 body = orientation.conjugate() * omega;
  return orientation * Vec3(body.cwiseProduct(t.principal_inertia));
}

namespace {

void integrate_range(const std::vector<ClumpTemplate>& templates, double dt, ParticleState& p, std::size_t begin,
                     std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) {
    const ClumpTemplate& t = templates[p.template_id[i]];
    p.velocity[i] += (dt / t.mass) * p.force[i];  // Eq 8
    p.position[i] += dt * p.velocity[i];

    Vec3& L = p.angular_momentum[i];
    L += dt * p.torque[i];                                                      // Eq 9, world frame
    const Vec3 omega = angular_velocity_from_momentum(t, p.orientation[i], L);  // omega_trial
    Vec3 rolling = p.rolling_torque[i];
    const double omega_norm = omega.norm();
    if (p.rolling_resistance[i] > 0.0 && omega_norm > 0.0) rolling -= (p.rolling_resistance[i] / omega_norm) * omega;
    const Vec3 rolling_delta = angular_velocity_from_momentum(t, p.orientation[i], dt * rolling);
    double scale = 1.0;
    const double delta2 = rolling_delta.squaredNorm();
    const double along = omega.dot(rolling_delta);
    if (delta2 > 0.0 && along < 0.0) scale = std::min(1.0, -along / delta2);  // limiter, see header
    L += (scale * dt) * rolling;

    const Vec3 omega_new = angular_velocity_from_momentum(t, p.orientation[i], L);
    p.orientation[i] = (quat_from_rotation_vector(dt * omega_new) * p.orientation[i]).normalized();
    p.angular_velocity[i] = angular_velocity_from_momentum(t, p.orientation[i], L);
  }
}

}  // namespace

void integrate_clumps(const std::vector<ClumpTemplate>& templates, double dt, ParticleState& p) {
  integrate_range(templates, dt, p, 0, p.size());
}

void integrate_clumps(const std::vector<ClumpTemplate>& templates, double dt, ParticleState& p, ThreadPool& pool) {
  pool.for_chunks(p.size(),
                  [&](std::size_t begin, std::size_t end, int) { integrate_range(templates, dt, p, begin, end); });
}

}  // namespace spudsim
