#include "experiments/calibration/repose_angle.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "experiments/calibration/line_fit.h"

namespace spudsim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
double degrees(double radians) { return radians * 180.0 / M_PI; }

void check(const std::vector<HeapSphere>& spheres, const ReposeSettings& s) {
  if (spheres.empty()) throw std::invalid_argument("repose angle: no spheres to measure");
  for (std::size_t i = 0; i < spheres.size(); ++i)
    if (!spheres[i].centre.allFinite() || !(spheres[i].radius >= 0.0) || !std::isfinite(spheres[i].radius))
      throw std::invalid_argument("repose angle: sphere " + std::to_string(i) +
                                  " has a non-finite centre or a radius that is not a finite number >= 0");
  if (!(s.slab_half_width > 0.0)) throw std::invalid_argument("repose angle: slab_half_width must be > 0 m");
  if (!(s.bin_width > 0.0)) throw std::invalid_argument("repose angle: bin_width must be > 0 m");
  if (!(s.fit_from >= 0.0 && s.fit_from < s.fit_to && s.fit_to <= 1.0))
    throw std::invalid_argument("repose angle: expected 0 <= fit_from < fit_to <= 1");
}

double mean_of_finite(const std::array<ProfileAngle, 4>& p, double ProfileAngle::*field) {
  double sum = 0.0;
  int n = 0;
  for (const ProfileAngle& a : p)
    if (std::isfinite(a.*field)) {
      sum += a.*field;
      ++n;
    }
  return n > 0 ? sum / n : kNaN;
}

}  // namespace

ReposeMeasurement measure_repose(const std::vector<HeapSphere>& spheres, const ReposeSettings& settings) {
  check(spheres, settings);
  ReposeMeasurement m;
  m.height = -std::numeric_limits<double>::infinity();
  for (const HeapSphere& s : spheres) m.height = std::max(m.height, s.centre.z() + s.radius - settings.floor_z);
  if (!(m.height > 0.0)) throw std::invalid_argument("repose angle: no sphere reaches above the floor");

  const std::array<const char*, 4> names = {"+x", "-x", "+y", "-y"};
  const std::array<Vec3, 4> along = {Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitY()};
  const Vec3 axis(settings.axis_x, settings.axis_y, 0.0);
  for (int d = 0; d < 4; ++d) {
    ProfileAngle& p = m.profiles[std::size_t(d)];
    p.direction = names[std::size_t(d)];
    const Vec3 across = Vec3::UnitZ().cross(along[std::size_t(d)]);
    struct Point { double s, top; };   // s: horizontal distance from the axis
    std::vector<Point> slab;
    for (const HeapSphere& sphere : spheres) {
      const Vec3 r = sphere.centre - axis;
      const double s = r.dot(along[std::size_t(d)]);
      if (s < 0.0 || std::abs(r.dot(across)) > settings.slab_half_width) continue;
      // The envelope uses the horizontal distance from the axis, not s: on a cone a sphere off the
      // profile plane lies on the same line in (distance, top), but below it in (s, top).
      slab.push_back({std::hypot(r.x(), r.y()), sphere.centre.z() + sphere.radius - settings.floor_z});
      p.half_base = std::max(p.half_base, s + sphere.radius);
    }
    p.spheres = int(slab.size());
    p.paper_deg = p.spheres > 0 && p.half_base > 0.0 ? degrees(std::atan(m.height / p.half_base)) : kNaN;
    p.envelope_deg = kNaN;
    if (slab.empty()) continue;

    // The highest sphere top per bin of s, each at its own s (not the bin's centre, which would add a
    // saw-tooth of up to a bin width to the profile), over the fitted range of the half base.
    const int bins = std::max(1, int(std::ceil(p.half_base / settings.bin_width)));
    std::vector<int> highest(std::size_t(bins), -1);
    for (std::size_t k = 0; k < slab.size(); ++k) {
      const std::size_t b = std::size_t(std::min(bins - 1, int(slab[k].s / settings.bin_width)));
      if (highest[b] < 0 || slab[k].top > slab[std::size_t(highest[b])].top) highest[b] = int(k);
    }
    std::vector<double> x, y;
    for (const int k : highest) {
      if (k < 0) continue;
      const Point& q = slab[std::size_t(k)];
      if (q.s < settings.fit_from * p.half_base || q.s > settings.fit_to * p.half_base) continue;
      x.push_back(q.s);
      y.push_back(q.top);
    }
    p.envelope_bins = int(x.size());
    if (x.size() >= 3) p.envelope_deg = degrees(std::atan(-fit_line(x, y).slope));
  }
  m.paper_mean_deg = mean_of_finite(m.profiles, &ProfileAngle::paper_deg);
  m.envelope_mean_deg = mean_of_finite(m.profiles, &ProfileAngle::envelope_deg);
  return m;
}

}  // namespace spudsim
