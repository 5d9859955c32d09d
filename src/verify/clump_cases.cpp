#include "verify/clump_cases.h"

#include <cmath>

#include "core/clump_template.h"

namespace spudsim {

namespace {
double sphere_volume(double r) { return 4.0 / 3.0 * M_PI * r * r * r; }
}  // namespace

CaseResults clump_mass_cases() {
  CaseResults out;
  const double rho = 1048.0;
  {
    // Two disjoint spheres (r 10 and 20 mm, centres 50 mm apart on x): exact parallel-axis sums.
    const double r1 = 0.01, r2 = 0.02, d = 0.05;
    const ClumpTemplate t = make_clump_template("pair", {{Vec3(0, 0, 0), r1}, {Vec3(d, 0, 0), r2}}, rho, 0);
    const double m1 = rho * sphere_volume(r1), m2 = rho * sphere_volume(r2);
    const double about_axis = 0.4 * (m1 * r1 * r1 + m2 * r2 * r2);
    const double transverse = about_axis + m1 * m2 / (m1 + m2) * d * d;
    const std::string src = "solid spheres + parallel axes (exact)";
    out.push_back({"disjoint two-sphere clump", "mass [kg]", t.mass, m1 + m2, 1e-12, false, src, ""});
    out.push_back({"disjoint two-sphere clump", "I about the line of centres [kg m^2]", t.principal_inertia.minCoeff(),
                   about_axis, 1e-12, false, src, ""});
    out.push_back({"disjoint two-sphere clump", "transverse I [kg m^2]", t.principal_inertia.maxCoeff(), transverse,
                   1e-12, false, src, ""});
  }
  {
    // Two equal spheres overlapping by half a radius: the union's volume is exact (a lens removed),
    // V = 2 (4/3 pi r^3) - pi (4 r + d) (2 r - d)^2 / 12, and the centre of mass lies midway.
    const double r = 0.02, d = 1.5 * r;
    const ClumpTemplate t = make_clump_template("lens", {{Vec3(0, 0, 0), r}, {Vec3(d, 0, 0), r}}, rho, 0);
    const double lens = M_PI * (4.0 * r + d) * (2.0 * r - d) * (2.0 * r - d) / 12.0;
    out.push_back({"overlapping two-sphere clump (grid 24 cells/r)", "volume [m^3]", t.volume,
                   2.0 * sphere_volume(r) - lens, 0.002, false, "sphere union minus lens (exact)", ""});
    out.push_back({"overlapping two-sphere clump (grid 24 cells/r)", "centre of mass x [m]",
                   t.input_from_body.position.x(), 0.5 * d, 1e-4 * r, true, "symmetry", ""});
    // Inertia against a finer grid (64 cells per radius).
    MassPropertiesOptions fine;
    fine.cells_per_min_radius = 64;
    const ClumpTemplate ref = make_clump_template("lens fine", {{Vec3(0, 0, 0), r}, {Vec3(d, 0, 0), r}}, rho, 0, fine);
    out.push_back({"overlapping two-sphere clump (grid 24 cells/r)", "transverse I [kg m^2]",
                   t.principal_inertia.maxCoeff(), ref.principal_inertia.maxCoeff(), 0.003, false,
                   "grid of 64 cells per radius", ""});
    out.push_back({"overlapping two-sphere clump (grid 24 cells/r)", "axial I [kg m^2]", t.principal_inertia.minCoeff(),
                   ref.principal_inertia.minCoeff(), 0.003, false, "grid of 64 cells per radius", ""});
  }
  return out;
}

}  // namespace spudsim
