#include "core/clump_template.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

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

// Midpoint-rule integration over a grid covering the union. Accumulates about a provisional origin
// (the box centre) to keep the sums well conditioned, then shifts to the centre of mass.
MassProperties voxel_union(const std::vector<Sphere>& spheres, const MassPropertiesOptions& options) {
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  double min_radius = 1e300;
  for (const Sphere& s : spheres) {
    lo = lo.cwiseMin(s.centre - Vec3::Constant(s.radius));
    hi = hi.cwiseMax(s.centre + Vec3::Constant(s.radius));
    min_radius = std::min(min_radius, s.radius);
  }
  const double h = min_radius / options.cells_per_min_radius;
  const Vec3 mid = 0.5 * (lo + hi);
  const Eigen::Vector3i cells = ((hi - lo) / h).array().ceil().cast<int>();
  const Vec3 start = mid - 0.5 * h * cells.cast<double>() + Vec3::Constant(0.5 * h);
  const double cell_volume = h * h * h;

  double volume = 0.0;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();  // integral of r r^T about `mid`
  for (int i = 0; i < cells.x(); ++i) {
    for (int j = 0; j < cells.y(); ++j) {
      for (int k = 0; k < cells.z(); ++k) {
        const Vec3 p = start + h * Vec3(i, j, k);
        bool inside = false;
        for (const Sphere& s : spheres)
          if ((p - s.centre).squaredNorm() <= s.radius * s.radius) {
            inside = true;
            break;
          }
        if (!inside) continue;
        const Vec3 r = p - mid;
        volume += cell_volume;
        first += cell_volume * r;
        second += cell_volume * (r * r.transpose() + (h * h / 12.0) * Mat3::Identity());  // + cell's own
      }
    }
  }
  MassProperties mp;
  mp.volume = volume;
  const Vec3 c = first / volume;
  mp.centre_of_mass = mid + c;
  const Mat3 second_about_com = second - volume * c * c.transpose();
  mp.inertia_per_density = second_about_com.trace() * Mat3::Identity() - second_about_com;
  return mp;
}

}  // namespace

MassProperties union_mass_properties(const std::vector<Sphere>& spheres, const MassPropertiesOptions& options) {
  return any_overlap(spheres) ? voxel_union(spheres, options) : disjoint_spheres(spheres);
}

ClumpTemplate make_clump_template(const std::string& name, const std::vector<Sphere>& spheres_in_input_frame,
                                  double density, int material, const MassPropertiesOptions& options) {
  if (spheres_in_input_frame.empty())
    throw std::invalid_argument("clump template '" + name + "': needs at least one sphere");
  for (std::size_t i = 0; i < spheres_in_input_frame.size(); ++i)
    if (!(spheres_in_input_frame[i].radius > 0.0))
      throw std::invalid_argument("clump template '" + name + "': sphere " + std::to_string(i) + " has radius " +
                                  std::to_string(spheres_in_input_frame[i].radius) + ", expected > 0");
  if (!(density > 0.0)) throw std::invalid_argument("clump template '" + name + "': density must be > 0");
  if (options.cells_per_min_radius < 2)
    throw std::invalid_argument("clump template '" + name + "': cells_per_min_radius must be >= 2");

  const MassProperties mp = union_mass_properties(spheres_in_input_frame, options);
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
