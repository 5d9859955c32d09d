#pragma once
// Small worlds shared by the verification cases, the unit tests and the benchmarks (one set of builders,
// as box2d's shared/benchmarks.c): a single material, a flat plate, one sphere or a three-sphere clump.
#include <memory>

#include "core/world.h"

namespace spudsim {

struct TestMaterial {
  double density = 1048.0;     // kg/m^3
  double youngs = 1.0e7;       // Pa
  double poisson = 0.3;        // -
  Interaction pair{0.5, 0.3, 0.0};
};

// A model with one material ("test") used by particles and walls alike, no parts, no templates.
Model single_material_model(const TestMaterial& material, double dt, const Vec3& gravity = Vec3::Zero());

// Adds a template of one sphere of radius r (m) centred at the origin; returns its index.
int add_sphere_template(Model& model, double radius);

// Adds a template of three equal spheres of radius r (m) in a horizontal equilateral triangle with
// centres `spacing` (m) apart (non-overlapping when spacing >= 2r): a body that cannot roll on a plate.
int add_tripod_template(Model& model, double radius, double spacing);

// Adds a flat square plate (side `size`, split into 2 * cells^2 triangles) in the plane z = 0 of `pose`.
int add_plate(Model& model, double size, int cells, const Pose& pose = {},
              std::shared_ptr<const PartMotion> motion = nullptr);

}  // namespace spudsim
