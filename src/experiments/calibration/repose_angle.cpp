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

struct Point {
  double s, top;
};  // s: horizontal distance from the axis

// The envelope line's angle (degrees) through the highest point per bin of s, each at its own s (not the
// bin's centre, which would add a saw-tooth of up to a bin width), over [fit_from, fit_to] x half_base.
double envelope_angle(const std::vector<Point>& points, double half_base, const ReposeSettings& settings,
                      int* bins_used) {
  const int bins = std::max(1, int(std::ceil(half_base / settings.bin_width)));
  std::vector<int> highest(std::size_t(bins), -1);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const std::size_t b = std::size_t(std::min(bins - 1, int(points[k].s / settings.bin_width)));
    if (highest[b] < 0 || points[k].top > points[std::size_t(highest[b])].top) highest[b] = int(k);
  }
  std::vector<double> x, y;
  for (const int k : highest) {
    if (k < 0) continue;
    const Point& q = points[std::size_t(k)];
    if (q.s < settings.fit_from * half_base || q.s > settings.fit_to * half_base) continue;
    x.push_back(q.s);
    y.push_back(q.top);
  }
  *bins_used = int(x.size());
  return x.size() >= 3 ? degrees(std::atan(-fit_line(x, y).slope)) : kNaN;
}

}  // namespace

ReposeMeasurement measure_repose(const std::vector<HeapSphere>& spheres, const ReposeSettings& settings) {
  check(spheres, settings);
  ReposeMeasurement m;
  std::vector<HeapSphere> heap;
  for (const HeapSphere& s : spheres) {
    if (s.centre.z() > settings.ceiling_z)
      ++m.excluded;
    else
      heap.push_back(s);
  }
  if (heap.empty()) throw std::invalid_argument("repose angle: every sphere lies above the ceiling");
  m.height = -std::numeric_limits<double>::infinity();
  for (const HeapSphere& s : heap) m.height = std::max(m.height, s.centre.z() + s.radius - settings.floor_z);
  if (!(m.height > 0.0)) throw std::invalid_argument("repose angle: no sphere reaches above the floor");

  const std::array<const char*, 4> names = {"+x", "-x", "+y", "-y"};
  const std::array<Vec3, 4> along = {Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitY()};
  const Vec3 axis(settings.axis_x, settings.axis_y, 0.0);
  for (int d = 0; d < 4; ++d) {
    ProfileAngle& p = m.profiles[std::size_t(d)];
    p.direction = names[std::size_t(d)];
    const Vec3 across = Vec3::UnitZ().cross(along[std::size_t(d)]);
    std::vector<Point> slab;
    for (const HeapSphere& sphere : heap) {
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
    p.envelope_deg = envelope_angle(slab, p.half_base, settings, &p.envelope_bins);
  }
  // Every azimuth at once, out to the mean half base.
  std::vector<Point> all;
  double half_base = 0.0;
  int sides = 0;
  for (const HeapSphere& sphere : heap) {
    const Vec3 r = sphere.centre - axis;
    all.push_back({std::hypot(r.x(), r.y()), sphere.centre.z() + sphere.radius - settings.floor_z});
  }
  for (const ProfileAngle& p : m.profiles)
    if (p.spheres > 0) {
      half_base += p.half_base;
      ++sides;
    }
  int bins = 0;
  m.envelope_all_deg = sides > 0 ? envelope_angle(all, half_base / sides, settings, &bins) : kNaN;
  m.paper_mean_deg = mean_of_finite(m.profiles, &ProfileAngle::paper_deg);
  m.envelope_mean_deg = mean_of_finite(m.profiles, &ProfileAngle::envelope_deg);
  return m;
}

}  // namespace spudsim
