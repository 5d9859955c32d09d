#pragma once
// Filling a closed mesh with N overlapping spheres, as EDEM and LIGGGHTS users build multi-sphere clumps
// from a CAD shape: voxelise the interior, take each interior voxel's distance to the surface as the
// radius of the largest sphere centred there that stays inside (an inscribed sphere), and choose N of
// them greedily, each the one that covers the most interior voxels not yet covered (greedy maximum
// coverage, evaluated lazily: gains only fall as spheres are added).
//
// The trade-off: a union of inscribed spheres always under-fills the solid (the tips and the rims
// between spheres stay empty), so with radius_scale = 1 the fill's volume and inertia are low, and never a
// sphere protrudes. radius_scale > 1 inflates every sphere (volume error toward 0, protrusion
// (radius_scale - 1) x radius, reported). Or keep the spheres inscribed and give the clump the density
// rho x density_scale (= mesh_volume / fill_volume), so that its mass is rho x mesh volume; the inertia
// error with that density is reported too.
#include <vector>

#include "core/clump_template.h"
#include "core/kinematic_part.h"
#include "core/math_types.h"

namespace spudsim {

struct SphereFillOptions {
  // m, edge of the voxels; 0 picks the mesh's smallest bounding-box extent / 40 (1.5 mm for a
  // 63 mm-thick potato). Time grows as 1 / cell^3; the coverage objective and the candidate centres
  // are only as fine as the cell.
  double cell = 0.0;
  // Each sphere's radius is radius_scale x (distance from its centre to the surface). 1: inscribed, no
  // protrusion. > 1: protrudes by up to (radius_scale - 1) x radius; must be > 0.
  double radius_scale = 1.0;
  // Integration of the union of the chosen spheres (union_mass_properties) for the report.
  MassPropertiesOptions mass_options{};
  // At most this many cells of that integration along the fill's longest side: cells_per_min_radius is
  // lowered to fit (never below 4), so a small sphere does not make the report slow.
  int max_mass_grid = 200;
};

struct SphereFillReport {
  double mesh_volume = 0.0;                    // m^3, exact for the mesh (mesh_mass_properties)
  double fill_volume = 0.0;                    // m^3, of the union of the spheres (union_mass_properties)
  double volume_error = 0.0;                   // (fill_volume - mesh_volume) / mesh_volume, signed (< 0: under-filled)
  Vec3 mesh_principal_inertia = Vec3::Zero();  // m^5, per unit density, about the centroid, ascending
  Vec3 fill_principal_inertia = Vec3::Zero();  // m^5, per unit density, about the fill's centre of mass, ascending
  double max_inertia_error = 0.0;              // max over the 3 principal moments of |fill - mesh| / mesh, same density
  // Multiply the material density by this (mesh_volume / fill_volume) for the clump's mass to equal
  // density x mesh volume; max_inertia_error_mass_matched is the inertia error at that density.
  double density_scale = 1.0;
  double max_inertia_error_mass_matched = 0.0;
  double centroid_offset = 0.0;  // m, |fill centre of mass - mesh centroid|
  // m, max over spheres of how far a sphere reaches outside the surface (exact distance to the mesh;
  // 0 to rounding with radius_scale = 1).
  double max_protrusion = 0.0;
  double cell = 0.0;              // m, the voxel edge used
  int interior_voxels = 0;        // voxels whose centre is inside the mesh
  int candidates = 0;             // sphere centres considered (interior voxels not dominated by a neighbour)
  double covered_fraction = 0.0;  // of the interior voxels, covered by the chosen spheres
  double min_radius = 0.0;        // m, smallest chosen sphere (sets the Rayleigh time step)
};

struct SphereFill {
  std::vector<Sphere> spheres;  // in the mesh's frame, in the order chosen (largest gain first)
  SphereFillReport report;
};

// Fills a closed, outward-wound mesh with sphere_count spheres (fewer only if every interior voxel is
// covered sooner). Deterministic: no RNG, ties go to the lowest voxel index (x fastest, then y, z).
// Throws std::invalid_argument, naming the problem, for sphere_count < 1, a mesh that is not a closed
// manifold or is inward-wound, a negative or non-finite cell, a cell that leaves no interior voxel or
// more than 2e6 voxels, radius_scale <= 0 or max_mass_grid < 8.
SphereFill fill_with_spheres(const TriangleMesh& mesh, int sphere_count, const SphereFillOptions& options = {});

}  // namespace spudsim
