#pragma once
// A clump template: the immutable shape and mass properties shared by every particle of one type
// (a potato shape), as in DEME's LoadClumpType. Particle state lives in ParticleState, not here.
#include <string>
#include <vector>

#include "core/math_types.h"

namespace spudsim {

struct Sphere {
  Vec3 centre = Vec3::Zero();  // m
  double radius = 0.0;         // m, > 0
};

struct ClumpTemplate {
  std::string name;
  int material = 0;                       // index into the MaterialTable
  std::vector<Sphere> spheres;            // centres in the body frame: origin at the centre of mass, axes principal
  double mass = 0.0;                      // kg
  double volume = 0.0;                    // m^3, of the union of the spheres
  Vec3 principal_inertia = Vec3::Zero();  // kg m^2, diagonal of the inertia tensor in the body frame
  double bounding_radius = 0.0;           // m, max over spheres of |centre| + radius
  // The frame the spheres were given in, relative to the body frame: input_point = input_from_body * body
  // point. Lets a user place a clump by the frame they described it in.
  Pose input_from_body;

  // The pose of the body (centre of mass, principal axes) when the input frame is placed at `input`.
  Pose body_pose(const Pose& input) const {
    return Pose{input.to_world(input_from_body.position),
                (input.orientation * input_from_body.orientation).normalized()};
  }
};

// How the mass properties of overlapping spheres are integrated.
struct MassPropertiesOptions {
  // Grid cells per smallest sphere radius for the voxel integration used when spheres overlap; the
  // error falls roughly as the square of the cell size (see tests/core/clump_template_test.cpp).
  int cells_per_min_radius = 24;
  // At most this many point-in-sphere tests for the whole grid (about a second). A template with a tiny
  // sphere, or one far from the others, would ask for far more (a 1 mm sphere on a potato: 10^10 cells).
  // Past it the grid is coarsened to the largest sphere's radius / 32 and only the cells inside each
  // sphere's box are visited, so far-apart spheres cost nothing between them.
  double max_point_tests = 3.0e8;
};

// The largest extent a clump template may span (m). Nothing in a seed metering device is a kilometre across:
// a template that is came from a unit mistake, and its grid would not fit in memory or in an int.
constexpr double kMaxTemplateExtent = 1000.0;

// Builds a template from spheres given in any frame. Mass, centre of mass and inertia are exact for
// spheres that do not overlap (parallel-axis sums) and integrated on a grid over the union when they do.
// Throws std::invalid_argument for an empty list, a non-positive or non-finite radius, centre or density,
// spheres spanning more than kMaxTemplateExtent, or mass properties that come out non-finite.
ClumpTemplate make_clump_template(const std::string& name, const std::vector<Sphere>& spheres_in_input_frame,
                                  double density, int material, const MassPropertiesOptions& options = {});

// Mass properties of a union of spheres in the given frame (not moved to principal axes).
struct MassProperties {
  double volume = 0.0;                      // m^3
  Vec3 centre_of_mass = Vec3::Zero();       // m
  Mat3 inertia_per_density = Mat3::Zero();  // m^5, about the centre of mass; multiply by density
};
MassProperties union_mass_properties(const std::vector<Sphere>& spheres, const MassPropertiesOptions& options);

}  // namespace spudsim
