#include "core/clump_template.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <mutex>
#include <stdexcept>
#include <utility>

namespace spudsim {

namespace {

bool any_overlap(const std::vector<Sphere>& s) {
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j)
      if ((s[i].centre - s[j].centre).norm() < s[i].radius + s[j].radius) return true;
  return false;
}

// Inertia (per unit density) of a point-mass distribution about the origin: integral of (r^2 I - r r^T).
Mat3 point_inertia(const Vec3& r, double volume) {
  return volume * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
}

MassProperties disjoint_spheres(const std::vector<Sphere>& spheres) {
  MassProperties mp;
  for (const Sphere& s : spheres) {
    const double v = 4.0 / 3.0 * M_PI * std::pow(s.radius, 3);
    mp.volume += v;
    mp.centre_of_mass += v * s.centre;
  }
  mp.centre_of_mass /= mp.volume;
  for (const Sphere& s : spheres) {
    const double v = 4.0 / 3.0 * M_PI * std::pow(s.radius, 3);
    const Mat3 own = (0.4 * v * s.radius * s.radius) * Mat3::Identity();             // solid sphere: 2/5 m r^2
    mp.inertia_per_density += own + point_inertia(s.centre - mp.centre_of_mass, v);  // parallel axes
  }
  return mp;
}

struct UnionSums {
  double volume = 0.0;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();  // integral of r r^T about the provisional origin
};

void add_cell(const Vec3& r, double h, UnionSums& sums) {
  const double cell_volume = h * h * h;
  sums.volume += cell_volume;
  sums.first += cell_volume * r;
  sums.second += cell_volume * (r * r.transpose() + (h * h / 12.0) * Mat3::Identity());  // + cell's own
}

MassProperties from_sums(const UnionSums& sums, const Vec3& mid) {
  MassProperties mp;
  mp.volume = sums.volume;
  const Vec3 c = sums.first / sums.volume;
  mp.centre_of_mass = mid + c;
  const Mat3 second_about_com = sums.second - sums.volume * c * c.transpose();
  mp.inertia_per_density = second_about_com.trace() * Mat3::Identity() - second_about_com;
  return mp;
}

bool inside_any(const Vec3& p, const std::vector<Sphere>& spheres) {
  for (const Sphere& s : spheres)
    if ((p - s.centre).squaredNorm() <= s.radius * s.radius) return true;
  return false;
}

// Midpoint-rule integration over a grid covering the union. Accumulates about a provisional origin
// (the box centre) to keep the sums well conditioned, then shifts to the centre of mass.
MassProperties voxel_union(const std::vector<Sphere>& spheres, const MassPropertiesOptions& options) {
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  double min_radius = 1e300, max_radius = 0.0;
  for (const Sphere& s : spheres) {
    lo = lo.cwiseMin(s.centre - Vec3::Constant(s.radius));
    hi = hi.cwiseMax(s.centre + Vec3::Constant(s.radius));
    min_radius = std::min(min_radius, s.radius);
    max_radius = std::max(max_radius, s.radius);
  }
  const Vec3 mid = 0.5 * (lo + hi);
  double h = min_radius / options.cells_per_min_radius;
  const Vec3 dense = ((hi - lo) / h).array().ceil();
  if (dense.prod() * double(spheres.size()) <= options.max_point_tests) {
    // The dense grid: every template of a real potato lands here.
    const Eigen::Vector3i cells = dense.cast<int>();
    const Vec3 start = mid - 0.5 * h * cells.cast<double>() + Vec3::Constant(0.5 * h);
    UnionSums sums;
    for (int i = 0; i < cells.x(); ++i)
      for (int j = 0; j < cells.y(); ++j)
        for (int k = 0; k < cells.z(); ++k) {
          const Vec3 p = start + h * Vec3(i, j, k);
          if (inside_any(p, spheres)) add_cell(p - mid, h, sums);
        }
    return from_sums(sums, mid);
  }
  // The bounded grid (see MassPropertiesOptions::max_point_tests): cells inside sphere s that lie in no
  // earlier sphere, so each cell of the union counts once; the earlier spheres tested are only those
  // whose boxes meet s's. A sphere smaller than the cell still counts its own centre cell at least.
  h = std::max(h, max_radius / 32.0);
  UnionSums sums;
  for (std::size_t a = 0; a < spheres.size(); ++a) {
    const Sphere& s = spheres[a];
    std::vector<Sphere> earlier;
    for (std::size_t b = 0; b < a; ++b)
      if ((spheres[b].centre - s.centre).norm() < spheres[b].radius + s.radius) earlier.push_back(spheres[b]);
    // Lattice points mid + h (n + 1/2), n integer (int64: far spheres lie many cells from mid).
    const Vec3 rel = s.centre - mid;
    const Eigen::Matrix<long long, 3, 1> n0 = ((rel.array() - s.radius) / h - 0.5).floor().cast<long long>();
    const Eigen::Matrix<long long, 3, 1> n1 = ((rel.array() + s.radius) / h - 0.5).ceil().cast<long long>();
    bool counted = false;
    for (long long i = n0.x(); i <= n1.x(); ++i)
      for (long long j = n0.y(); j <= n1.y(); ++j)
        for (long long k = n0.z(); k <= n1.z(); ++k) {
          const Vec3 r = h * (Vec3(double(i), double(j), double(k)) + Vec3::Constant(0.5));
          if ((mid + r - s.centre).squaredNorm() > s.radius * s.radius || inside_any(mid + r, earlier)) continue;
          add_cell(r, h, sums);
          counted = true;
        }
    if (!counted && !inside_any(s.centre, earlier)) {  // unresolved by the grid: its exact volume at its centre
      const double v = 4.0 / 3.0 * M_PI * std::pow(s.radius, 3);
      const Vec3 r = s.centre - mid;
      sums.volume += v;
      sums.first += v * r;
      sums.second += v * (r * r.transpose()) + (0.2 * v * s.radius * s.radius) * Mat3::Identity();
    }
  }
  return from_sums(sums, mid);
}

}  // namespace

MassProperties union_mass_properties(const std::vector<Sphere>& spheres, const MassPropertiesOptions& options) {
  if (!any_overlap(spheres)) return disjoint_spheres(spheres);
  // The grid integration of a potato takes a good part of a second, and a process that loads many scenes
  // (a sweep's plan, a calibration, the fuzzer) integrates the same templates again and again: the results
  // are kept, keyed by every bit of the spheres and options (a pure function, so nothing changes).
  std::uint64_t key = 1469598103934665603ull;
  const auto mix = [&key](const void* data, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) key = (key ^ p[i]) * 1099511628211ull;
  };
  for (const Sphere& s : spheres) {
    mix(s.centre.data(), 3 * sizeof(double));
    mix(&s.radius, sizeof s.radius);
  }
  mix(&options.cells_per_min_radius, sizeof options.cells_per_min_radius);
  mix(&options.max_point_tests, sizeof options.max_point_tests);
  static std::mutex mutex;
  static std::map<std::uint64_t, std::pair<std::vector<Sphere>, MassProperties>> integrated;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    const auto it = integrated.find(key);
    if (it != integrated.end() && it->second.first.size() == spheres.size() &&
        std::equal(spheres.begin(), spheres.end(), it->second.first.begin(),
                   [](const Sphere& a, const Sphere& b) { return a.centre == b.centre && a.radius == b.radius; }))
      return it->second.second;
  }
  const MassProperties mp = voxel_union(spheres, options);
  const std::lock_guard<std::mutex> lock(mutex);
  if (integrated.size() >= 256) integrated.clear();
  integrated[key] = {spheres, mp};
  return mp;
}

ClumpTemplate make_clump_template(const std::string& name, const std::vector<Sphere>& spheres_in_input_frame,
                                  double density, int material, const MassPropertiesOptions& options) {
  if (spheres_in_input_frame.empty())
    throw std::invalid_argument("clump template '" + name + "': needs at least one sphere");
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (std::size_t i = 0; i < spheres_in_input_frame.size(); ++i) {
    const Sphere& s = spheres_in_input_frame[i];
    if (!(s.radius > 0.0) || !std::isfinite(s.radius))
      throw std::invalid_argument("clump template '" + name + "': sphere " + std::to_string(i) + " has radius " +
                                  std::to_string(s.radius) + ", expected a finite value > 0");
    if (!s.centre.allFinite())
      throw std::invalid_argument("clump template '" + name + "': sphere " + std::to_string(i) +
                                  " has a non-finite centre");
    lo = lo.cwiseMin(s.centre - Vec3::Constant(s.radius));
    hi = hi.cwiseMax(s.centre + Vec3::Constant(s.radius));
  }
  const double extent = (hi - lo).maxCoeff();
  if (!(extent <= kMaxTemplateExtent))
    throw std::invalid_argument(
        "clump template '" + name + "': its spheres span " + std::to_string(extent) +
        " m, more than 1 km (a unit mistake? sphere centres and radii are in the template's unit)");
  if (!(density > 0.0) || !std::isfinite(density))
    throw std::invalid_argument("clump template '" + name + "': density must be a finite value > 0");
  if (options.cells_per_min_radius < 2)
    throw std::invalid_argument("clump template '" + name + "': cells_per_min_radius must be >= 2");

  const MassProperties mp = union_mass_properties(spheres_in_input_frame, options);
  if (!(mp.volume > 0.0) || !std::isfinite(mp.volume) || !mp.inertia_per_density.allFinite() ||
      !mp.centre_of_mass.allFinite())
    throw std::invalid_argument("clump template '" + name + "': its mass properties cannot be computed (volume " +
                                std::to_string(mp.volume) + " m^3)");
  Eigen::SelfAdjointEigenSolver<Mat3> eig(mp.inertia_per_density);
  Mat3 axes = eig.eigenvectors();                          // columns: principal axes in the input frame
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);  // keep it a rotation

  ClumpTemplate t;
  t.name = name;
  t.material = material;
  t.volume = mp.volume;
  t.mass = density * mp.volume;
  t.principal_inertia = density * eig.eigenvalues();
  t.input_from_body.position = mp.centre_of_mass;
  t.input_from_body.orientation = Quat(axes).normalized();
  for (const Sphere& s : spheres_in_input_frame) {
    const Vec3 body = t.input_from_body.to_local(s.centre);
    t.spheres.push_back(Sphere{body, s.radius});
    t.bounding_radius = std::max(t.bounding_radius, body.norm() + s.radius);
  }
  return t;
}

}  // namespace spudsim
