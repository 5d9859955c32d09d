#pragma once
// Closest point on a triangle to a point, with the feature (face, edge, vertex) it lies on.
#include "core/math_types.h"

namespace spudsim {

enum class TriangleFeature { kFace, kEdge, kVertex };

struct ClosestPoint {
  Vec3 point;
  TriangleFeature feature = TriangleFeature::kFace;
};

// Ericson, Real-Time Collision Detection, 5.1.5 (Voronoi regions of the triangle).
ClosestPoint closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace spudsim
