#pragma once
// Small worlds shared by the verification cases, the unit tests and the benchmarks (one set of builders,
// as box2d's shared/benchmarks.c): a single material, a flat plate, one sphere or a three-sphere clump.
#include <memory>

#include "core/world.h"

namespace spudsim {

struct TestMaterial {
  double density = 1048.0;  // kg/m^3
  double youngs = 1.0e7;    // Pa
  double poisson = 0.3;     // -
  Interaction pair{0.5, 0.3, 0.0};
};

// A model with one material ("test") used by particles and walls alike, no parts, no templates.
Model single_material_model(const TestMaterial& material, double dt, const Vec3& gravity = Vec3::Zero());

// Adds a template of one sphere of radius r (m) centred at the origin; returns its index.
int add_sphere_template(Model& model, double radius);

// Adds a template of three equal spheres of radius r (m) in a horizontal equilateral triangle with
// centres `spacing` (m) apart (non-overlapping when spacing >= 2r): a body that cannot roll on a plate.
int add_tripod_template(Model& model, double radius, double spacing);

// Adds the 10-sphere potato of bench/liggghts/heap_ms.in (bounding box 90 x 74 x 63 mm: two rows
// of 5 spheres along x at y = +-5.5 mm, x = -24 -12 0 12 24 mm, r = 21 28 31.5 28 21 mm), with material 0.
int add_reference_potato_template(Model& model);
std::vector<Sphere> reference_potato_spheres();  // in its input frame, m

// Adds a flat square plate (side `size`, split into 2 * cells^2 triangles) in the plane z = 0 of `pose`.
int add_plate(Model& model, double size, int cells, const Pose& pose = {},
              std::shared_ptr<const PartMotion> motion = nullptr);

// Two spheres of radius 20 mm, 60 mm apart on the x axis, approaching each other at `speed` (m/s) each,
// in a model with no gravity and dt 1e-5 s: a head-on impact of reduced mass m/2 at approach 2 speed.
std::unique_ptr<World> make_head_on_pair(double speed);

// `clumps` tripods (r = 10 mm, overlapping spheres) dropped into an open 0.1 x 0.1 x 0.5 m box, stacked
// 30 mm apart with varied tilts and spins; clump `stray` (if >= 0) is put far outside the box instead,
// touching nothing. For determinism and sink tests.
std::unique_ptr<World> make_tripod_pile(int clumps, int stray = -1);

}  // namespace spudsim
