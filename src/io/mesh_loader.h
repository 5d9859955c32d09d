#pragma once
// Triangle meshes of machine parts from STL, OBJ or PLY files (assimp), in metres.
#include <stdexcept>
#include <string>

#include "core/kinematic_part.h"

namespace spudsim {

// A mesh file that is missing, unreadable or holds no triangles. The message names the path and why.
class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Bounds {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();  // m
};
Bounds bounding_box(const TriangleMesh& mesh);

struct LoadedMesh {
  TriangleMesh mesh;  // m, in the file's frame times metres_per_unit
  Bounds bounds;      // m, of the vertices read
};

// Reads every mesh of the file (node transforms applied) into one triangle list, with
// aiProcess_Triangulate | aiProcess_JoinIdenticalVertices. Normals, colours and texture coordinates are
// dropped first, so vertices are joined by position alone (an STL repeats each corner once per face with
// that face's normal). metres_per_unit: 1 for m, 1e-3 for mm, times any scale. Assimp stores vertices as
// float: positions carry a relative error of about 6e-8 of their magnitude.
// Before assimp's post-processing the raw arrays are checked (finite vertices within 10 km, face indices in
// range, a binary PLY as long as its header says), and assimp runs in a child process
// (io/mesh_reader_process.h), so a file that crashes or hangs assimp's reader is a MeshError naming it
// rather than the end of the caller.
LoadedMesh load_mesh(const std::string& path, double metres_per_unit);

}  // namespace spudsim
