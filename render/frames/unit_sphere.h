#pragma once
// A tessellated unit sphere (an icosahedron subdivided, its vertices pushed out to radius 1): every
// potato sphere is this mesh scaled and moved, and each vertex's normal is its position. Subdivision
// level s gives 20 * 4^s triangles: 2 (320) is smooth at the 20-60 pixels a potato sphere covers in a
// 1280 x 720 frame of the device.
#include <array>
#include <vector>

#include "core/math_types.h"

namespace spudsim {

struct UnitSphere {
  std::vector<Vec3> vertices;                 // |v| = 1; also the outward normals
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside
};

UnitSphere unit_sphere(int subdivisions);

}  // namespace spudsim
