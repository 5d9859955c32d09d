#include "io/mesh_loader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>

#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <vector>

#include "io/bounded_read.h"
#include "io/hash.h"
#include "io/mesh_reader_process.h"

namespace spudsim {

namespace {

// Bounds on what a mesh file may hold. The largest shipped mesh has about 10^4 vertices; a machine part
// has no use for more than 10^7, and a file claiming more is corrupt (or would exhaust memory).
constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t(1) << 30;  // 1 GiB
constexpr unsigned kMaxVerticesPerMesh = 10'000'000;
constexpr unsigned kMaxNodeDepth = 256;
// A vertex farther than this from the file's origin (after units) is corrupt or in a wrong unit: a
// machine is metres across, and float coordinates this far off have lost millimetre resolution anyway.
constexpr double kMaxVertexDistance = 1.0e4;  // m

std::string vertex_text(const aiVector3D& v) {
  return "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + ")";
}

// Assimp's readers can leave a truncated or inconsistent file half-read (a face index past the vertices, a
// vertex array shorter than announced). Its post-processing steps trust those arrays and can crash, so the
// raw scene is checked here first, with the file named in every message.
void validate_raw_scene(const aiScene& scene, const std::string& path, double scale) {
  if (scene.mNumMeshes > 0 && scene.mMeshes == nullptr) throw MeshError("mesh file " + path + " is corrupt");
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh* mesh = scene.mMeshes[m];
    if (mesh == nullptr) throw MeshError("mesh file " + path + " is corrupt: mesh " + std::to_string(m) + " missing");
    const std::string where = "mesh file " + path + ", mesh " + std::to_string(m);
    if (mesh->mNumVertices > kMaxVerticesPerMesh)
      throw MeshError(where + " announces " + std::to_string(mesh->mNumVertices) + " vertices; at most " +
                      std::to_string(kMaxVerticesPerMesh) + " are read");
    if (mesh->mNumVertices > 0 && mesh->mVertices == nullptr) throw MeshError(where + " has no vertex data");
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw MeshError(where + ": vertex " + std::to_string(v) + " is not finite " + vertex_text(p));
      const double distance = scale * std::sqrt(double(p.x) * p.x + double(p.y) * p.y + double(p.z) * p.z);
      if (!(distance <= kMaxVertexDistance))
        throw MeshError(where + ": vertex " + std::to_string(v) + " " + vertex_text(p) + " lies " +
                        std::to_string(distance) + " m from the origin (more than 10 km: corrupt, or a wrong unit)");
    }
    if (mesh->mNumFaces > 0 && mesh->mFaces == nullptr) throw MeshError(where + " has no face data");
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices > 0 && face.mIndices == nullptr)
        throw MeshError(where + ": face " + std::to_string(f) + " has no indices");
      for (unsigned i = 0; i < face.mNumIndices; ++i)
        if (face.mIndices[i] >= mesh->mNumVertices)
          throw MeshError(where + ": face " + std::to_string(f) + " refers to vertex " +
                          std::to_string(face.mIndices[i]) + ", but the mesh has " +
                          std::to_string(mesh->mNumVertices) + " vertices");
    }
  }
}

void validate_nodes(const aiScene& scene, const aiNode& node, unsigned depth, const std::string& path) {
  if (depth > kMaxNodeDepth) throw MeshError("mesh file " + path + " nests its nodes deeper than 256 levels");
  if (node.mNumMeshes > 0 && node.mMeshes == nullptr) throw MeshError("mesh file " + path + " is corrupt");
  for (unsigned m = 0; m < node.mNumMeshes; ++m)
    if (node.mMeshes[m] >= scene.mNumMeshes)
      throw MeshError("mesh file " + path + " refers to mesh " + std::to_string(node.mMeshes[m]) + " of " +
                      std::to_string(scene.mNumMeshes));
  if (node.mNumChildren > 0 && node.mChildren == nullptr) throw MeshError("mesh file " + path + " is corrupt");
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    if (node.mChildren[c] == nullptr) throw MeshError("mesh file " + path + " is corrupt");
    validate_nodes(scene, *node.mChildren[c], depth + 1, path);
  }
}

std::size_t ply_type_bytes(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" || type == "float32")
    return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

// A PLY's text header announces its elements and their counts. Assimp's PLY reader trusts it: a binary
// body shorter than announced crashed its post-processing, a damaged keyword crashed the reader itself,
// and an ASCII header without end_header made it loop for ever. So the header is parsed strictly here
// first, and a binary body is checked against the smallest size the header implies (lists taken empty).
void check_ply_header(const std::string& path, const std::string& content) {
  const std::uintmax_t file_bytes = content.size();
  std::istringstream in(content);
  std::string line;
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
  const bool have_line = bool(std::getline(in, line));
  // Assimp reads a file as PLY by its extension or by a leading "ply": either way the header is checked.
  if (extension != ".ply" && (!have_line || line.rfind("ply", 0) != 0)) return;
  if (!have_line || (line != "ply" && line != "ply\r"))
    throw MeshError("mesh file " + path + ": a PLY file begins with the line 'ply'");
  const auto malformed = [&](int number, const std::string& why) {
    throw MeshError("mesh file " + path + ": its PLY header is malformed at line " + std::to_string(number) + " ('" +
                    line.substr(0, 80) + "'): " + why);
  };
  bool binary = false, have_format = false, in_element = false;
  std::size_t header_bytes = line.size() + 1;
  long double needed = 0, element_count = 0, record_bytes = 0;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    header_bytes += line.size() + 1;
    if (number > 10000 || header_bytes > (std::size_t(1) << 20)) malformed(number, "no end_header in its first 1 MiB");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string word, extra;
    words >> word;
    if (word == "comment" || word == "obj_info") continue;
    if (word == "format") {
      std::string format, version;
      words >> format >> version;
      if ((format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian") ||
          version != "1.0" || (words >> extra))
        malformed(number, "expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
      binary = format != "ascii";
      have_format = true;
    } else if (word == "element") {
      if (in_element) needed += element_count * record_bytes;
      std::string name, count;
      words >> name >> count;
      if (name.empty() || count.empty() || count.find_first_not_of("0123456789") != std::string::npos ||
          count.size() > 12 || (words >> extra))
        malformed(number, "expected 'element NAME COUNT' with a whole COUNT");
      element_count = std::stold(count);
      record_bytes = 0;
      in_element = true;
    } else if (word == "property") {
      if (!in_element) malformed(number, "a property before any element");
      std::string type, name;
      words >> type;
      if (type == "list") {
        std::string item_type;
        words >> type >> item_type;  // the count's type: an empty list is just its count
        if (ply_type_bytes(item_type) == 0) malformed(number, "unknown list item type");
      }
      words >> name;
      if (ply_type_bytes(type) == 0 || name.empty() || (words >> extra))
        malformed(number, "expected 'property TYPE NAME' or 'property list COUNT_TYPE ITEM_TYPE NAME'");
      record_bytes += ply_type_bytes(type);
    } else if (word == "end_header") {
      if (!have_format) malformed(number, "end_header before any format line");
      if (in_element) needed += element_count * record_bytes;
      if (!binary) return;
      const long double body = (long double)(file_bytes) - (long double)(header_bytes);
      if (body < needed)
        throw MeshError("mesh file " + path + " is truncated: its PLY header announces at least " +
                        std::to_string((unsigned long long)(needed)) + " bytes of data, but " +
                        std::to_string((long long)(body)) + " bytes follow the header");
      return;
    } else {
      malformed(number, "expected format, element, property, comment, obj_info or end_header");
    }
  }
  line.clear();
  malformed(number + 1, "the file ends before end_header");
}

void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, double scale, TriangleMesh& out) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    const int first = int(out.vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      out.vertices.emplace_back(scale * double(p.x), scale * double(p.y), scale * double(p.z));
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by the file: no surface to touch
      out.triangles.push_back(
          {first + int(face.mIndices[0]), first + int(face.mIndices[1]), first + int(face.mIndices[2])});
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) collect(scene, *node.mChildren[c], transform, scale, out);
}

}  // namespace

Bounds bounding_box(const TriangleMesh& mesh) {
  Bounds b;
  if (mesh.vertices.empty()) return b;
  b.lo = b.hi = mesh.vertices.front();
  for (const Vec3& v : mesh.vertices) {
    b.lo = b.lo.cwiseMin(v);
    b.hi = b.hi.cwiseMax(v);
  }
  return b;
}

namespace {

// Assimp itself, in the process that calls it: read raw, check, post-process, collect.
TriangleMesh read_with_assimp(const std::string& path, double metres_per_unit) {
  Assimp::Importer importer;
  // Read without post-processing, check the raw arrays, then post-process: see validate_raw_scene.
  const aiScene* raw = importer.ReadFile(path, 0);
  if (raw == nullptr) throw MeshError("cannot read mesh file " + path + ": " + importer.GetErrorString());
  if ((raw->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0 || raw->mRootNode == nullptr)
    throw MeshError("mesh file " + path + " is incomplete or corrupt");
  validate_raw_scene(*raw, path, metres_per_unit);
  validate_nodes(*raw, *raw->mRootNode, 0, path);
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                                          aiComponent_COLORS | aiComponent_TEXCOORDS);
  const aiScene* scene =
      importer.ApplyPostProcessing(aiProcess_RemoveComponent | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr) throw MeshError("cannot process mesh file " + path + ": " + importer.GetErrorString());
  TriangleMesh mesh;
  collect(*scene, *scene->mRootNode, aiMatrix4x4(), metres_per_unit, mesh);
  return mesh;
}

constexpr int kMeshReadSeconds = 120;  // a 1 GiB file reads in well under that

}  // namespace

LoadedMesh load_mesh(const std::string& path, double metres_per_unit) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw MeshError("mesh file not found: " + path);
  std::string why;
  const std::optional<std::string> bytes = read_file_bounded(path, kMaxMeshFileBytes, why);
  if (!bytes) throw MeshError("mesh file " + path + ": cannot read it: " + why);
  const std::string& content = *bytes;
  if (!std::isfinite(metres_per_unit) || metres_per_unit <= 0)
    throw MeshError("mesh file " + path + ": unit times scale must be a positive finite number");
  check_ply_header(path, content);
  // A process that loads many scenes (a sweep's plan, a calibration, the fuzzer) reads the same meshes
  // again and again, each time through the reading process: the meshes read in this process are kept, keyed
  // by the file's bytes (not its name, so an edited file is read again) and the unit.
  Fnv1a key;
  key.text(content);
  key.bytes(&metres_per_unit, sizeof metres_per_unit);
  static std::mutex mutex;
  static std::map<std::uint64_t, LoadedMesh> loaded;
  static std::size_t loaded_bytes = 0;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (const auto it = loaded.find(key.value()); it != loaded.end()) return it->second;
  }
  LoadedMesh out;
  out.mesh = read_in_child(path, metres_per_unit, read_with_assimp, kMeshReadSeconds);  // assimp isolated
  if (out.mesh.triangles.empty()) throw MeshError("mesh file " + path + " holds no triangles");
  out.bounds = bounding_box(out.mesh);
  const std::lock_guard<std::mutex> lock(mutex);
  const std::size_t size = out.mesh.vertices.size() * sizeof(Vec3) + out.mesh.triangles.size() * 12;
  if (loaded_bytes + size > (std::size_t(256) << 20)) {  // at most 256 MB kept
    loaded.clear();
    loaded_bytes = 0;
  }
  loaded.emplace(key.value(), out);
  loaded_bytes += size;
  return out;
}

}  // namespace spudsim
