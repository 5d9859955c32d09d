#include "core/timestep.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace spudsim {

double rayleigh_time(const Material& m, double radius) {
  return M_PI * radius * std::sqrt(m.density / m.shear_modulus) / (0.1631 * m.poisson_ratio + 0.8766);
}

double rayleigh_time(const MaterialTable& materials, const std::vector<ClumpTemplate>& templates) {
  double t = std::numeric_limits<double>::infinity();
  for (const ClumpTemplate& c : templates)
    for (const Sphere& s : c.spheres) t = std::min(t, rayleigh_time(materials.material(c.material), s.radius));
  return t;
}

void check_timestep(double dt, double rayleigh, double max_fraction) {
  if (!(dt > 0.0)) throw std::invalid_argument("dt must be > 0 s");
  if (dt > max_fraction * rayleigh) {
    std::ostringstream msg;
    msg << "dt = " << dt << " s is " << 100.0 * dt / rayleigh << " % of the Rayleigh time " << rayleigh
        << " s; the stable limit is " << 100.0 * max_fraction
        << " % (lower dt, or raise max_rayleigh_fraction knowingly)";
    throw std::invalid_argument(msg.str());
  }
}

}  // namespace spudsim
