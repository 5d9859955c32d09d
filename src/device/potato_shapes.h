#pragma once
// The three potato shape types of the reference paper (Shi et al., "Potato model": round : oval :
// irregular = 238 : 233 : 29 of 500 measured seeds, mean L x W x T = 89.5 x 74 x 63 mm, shape index
// f = L^2 / (W T) x 100, Eq. 16) as closed triangle meshes, and the exact mass properties, closedness
// and inside tests of closed meshes that the multi-sphere fill (device/sphere_fill.h) builds on.
#include <array>
#include <string>
#include <vector>

#include "core/kinematic_part.h"
#include "core/math_types.h"

namespace spudsim {

enum class PotatoShape { kRound, kOval, kIrregular };
// "round", "oval", "irregular".
const char* potato_shape_name(PotatoShape shape);
// Every shape, in the paper's order (round, oval, irregular).
constexpr std::array<PotatoShape, 3> kPotatoShapes = {PotatoShape::kRound, PotatoShape::kOval, PotatoShape::kIrregular};

// Maximum extents of a potato (the paper's L, W, T: calliper maxima), m.
struct PotatoDimensions {
  double length = 0.0;     // m, along x
  double width = 0.0;      // m, along y
  double thickness = 0.0;  // m, along z (the paper's "height")
};

// Counts of each shape among the paper's 500 measured seeds: round, oval, irregular = 238, 233, 29.
constexpr std::array<int, 3> kPaperShapeMix = {238, 233, 29};

// The dimensions chosen for each shape (the paper gives only the mean over all 500). Chosen so that the
// count-weighted mean over kPaperShapeMix is the paper's 89.5 x 74 x 63 mm (within 0.03 mm) and each
// shape index lies in its class (see potato_shapes.cpp for each value and its reason).
PotatoDimensions paper_shape_dimensions(PotatoShape shape);

// f = L^2 / (W T) x 100 (paper Eq. 16); dimensionless, independent of the unit.
double shape_index(const PotatoDimensions& d);

// Shape-index classes used to choose the dimensions (f <= 160 round, 160 < f <= 240 oval, f > 240 long;
// see potato_shapes.cpp for the source and its caveat). The irregular type is told by its outline, not by
// f: its range is the one its documented dimensions were chosen in.
struct ShapeIndexRange {
  double lo = 0.0, hi = 0.0;  // lo < f <= hi
};
ShapeIndexRange shape_index_class(PotatoShape shape);

// A closed, outward-wound, watertight mesh of the shape whose axis-aligned bounding box is exactly
// [-L/2, L/2] x [-W/2, W/2] x [-T/2, T/2] (centred at the origin; the centroid of the egg-shaped and
// irregular types is not at the origin: see mesh_mass_properties). A UV sphere with its poles on the x
// axis: 2 * resolution latitude bands and 4 * resolution longitude segments, so
// 8 r (2 r - 1) triangles and 4 r (2 r - 1) + 2 vertices (r = 10: 1520 triangles, 762 vertices).
// round: ellipsoid; oval: egg-shaped ellipsoid, the +x end fuller; irregular: ellipsoid with fixed
// smooth Gaussian bumps and one dent (no RNG). Every shape but the plain ellipsoid is then scaled per
// axis so that its vertices' bounding box is exactly L x W x T.
// Throws std::invalid_argument for a non-positive or non-finite dimension or resolution < 2.
TriangleMesh make_potato_mesh(PotatoShape shape, const PotatoDimensions& dimensions, int resolution);

// Exact mass properties of the solid bounded by a closed mesh (divergence theorem: signed tetrahedra
// from a reference point). Exact for the polyhedron, to rounding.
struct MeshMassProperties {
  double volume = 0.0;                      // m^3, > 0 for an outward-wound mesh
  Vec3 centroid = Vec3::Zero();             // m
  Mat3 inertia_per_density = Mat3::Zero();  // m^5, about the centroid; multiply by density (kg/m^3)
};
// Throws std::invalid_argument (naming the defect) unless the mesh is a closed manifold.
MeshMassProperties mesh_mass_properties(const TriangleMesh& mesh);

// Eigenvalues of a symmetric inertia tensor, ascending.
Vec3 principal_moments(const Mat3& inertia);

// "" when every edge of the mesh is shared by exactly two triangles, traversed in opposite directions
// (so the mesh is closed and consistently wound) and every index is valid and no triangle repeats a
// vertex; otherwise the first defect found, e.g. "edge (3, 7) is used by 1 triangle(s) in that direction
// and 0 in the other".
std::string manifold_defect(const TriangleMesh& mesh);
bool is_closed_manifold(const TriangleMesh& mesh);

// Whether `point` is inside a closed mesh: the winding number of a ray along +x, with every edge and
// vertex predicate evaluated once per undirected edge and symbolically perturbed where it is zero, so
// rays through edges and vertices count each crossing exactly once. Exact for points not on the surface
// (up to rounding of the orientation predicates within ~1e-16 relative of the surface).
bool point_in_mesh(const TriangleMesh& mesh, const Vec3& point);

// Where the line {(x, y, z): x real} crosses the mesh, with the predicates of point_in_mesh: the x of
// each crossing and +1 where the surface's outward normal has a +x component (the line leaves the
// solid going +x), -1 where it enters; unsorted. The winding number at (x, y, z) is the sum of the signs
// of the crossings beyond x. Used to voxelise a column at a time.
struct LineCrossing {
  double x = 0.0;  // m
  int sign = 0;    // +1 leaving, -1 entering (going +x)
};
std::vector<LineCrossing> crossings_along_x(const TriangleMesh& mesh, double y, double z);

// Wavefront OBJ: `comment` (each line prefixed "# "), a "# unit: mm" line, vertices in mm ("v x y z",
// 6 decimals, i.e. 1 nm), faces 1-based ("f a b c", the mesh's winding). Load it with unit mm
// (load_mesh(path, 1e-3)). Throws std::runtime_error if the file cannot be written.
void write_obj(const std::string& path, const TriangleMesh& mesh, const std::string& comment);

// Writes potato_round.obj, potato_oval.obj and potato_irregular.obj (paper_shape_dimensions, the given
// resolution) into `folder` (created if missing), each with a header naming the shape, dimensions, shape
// index and how it was made. The committed models/potatoes/ files are resolution 10.
void write_potato_models(const std::string& folder, int resolution);

}  // namespace spudsim
