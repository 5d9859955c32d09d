// `parts:` section: kinematic machine parts, their meshes, initial poses and prescribed motions.
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <set>

#include "io/mesh_loader.h"
#include "io/scene_sections.h"

namespace spudsim {

Quat read_rotation_deg(const Field& rotation) {
  rotation.allow_only({"axis", "angle"});
  const Field axis_field = rotation.at("axis");
  const Vec3 axis = axis_field.vec3();
  if (!(axis.norm() > 0.0)) axis_field.fail("expected a non-zero rotation axis");
  const double angle = rotation.at("angle").number() * M_PI / 180.0;  // deg -> rad
  return Quat(Eigen::AngleAxisd(angle, axis.normalized()));
}

namespace {

TriangleMesh read_box(const Field& box) {
  const Box3 b = read_box3(box);
  return make_box_mesh(b.lo, b.hi);
}

TriangleMesh read_tube(const Field& tube) {
  tube.allow_only({"radius", "height", "segments"});
  const double radius = tube.at("radius").positive();  // m
  const double height = tube.at("height").positive();  // m
  int segments = 64;
  if (const auto s = tube.get("segments")) {
    const double n = s->number();
    if (!(n >= 3 && n <= 4096 && n == std::floor(n))) s->fail("expected a whole number in [3, 4096], got " + s->text());
    segments = int(n);
  }
  return make_tube_mesh(radius, height, segments);
}

TriangleMesh read_rectangle(const Field& rectangle) {
  rectangle.allow_only({"size", "cells"});
  const Field size = rectangle.at("size");
  const std::vector<Field> s = size.items();
  if (s.size() != 2) size.fail("expected [size_x, size_y] in m");
  const double sx = s[0].positive(), sy = s[1].positive();
  int nx = 1, ny = 1;
  if (const auto cells = rectangle.get("cells")) {
    const std::vector<Field> c = cells->items();
    if (c.size() != 2) cells->fail("expected [nx, ny], whole numbers >= 1");
    const long long cx = c[0].integer(), cy = c[1].integer();
    if (cx < 1 || cy < 1 || cx > 100000 || cy > 100000) cells->fail("expected [nx, ny], whole numbers in [1, 100000]");
    // Two triangles a cell, about 100 bytes each with their vertices: 10^6 cells is 100 MB already.
    if (cx * cy > 1000000)
      cells->fail("asks for " + std::to_string(cx * cy) + " cells; at most 1000000 (nx * ny) are allowed");
    nx = int(cx);
    ny = int(cy);
  }
  return make_rectangle_mesh(sx, sy, nx, ny);
}

Pose read_pose(const Field& pose) {
  pose.allow_only({"position", "rotation_deg"});
  Pose p;
  if (const auto position = pose.get("position")) p.position = position->vec3();
  if (const auto rotation = pose.get("rotation_deg")) p.orientation = read_rotation_deg(*rotation);
  return p;
}

std::shared_ptr<const PartMotion> read_motion(const Field& motion, const Pose& start) {
  switch (motion.at("type").choice({"static", "linear", "rotating"})) {
    case 0:
      motion.allow_only({"type"});
      return std::make_shared<StaticMotion>(start);
    case 1: {
      motion.allow_only({"type", "velocity", "from", "until"});
      const double from = motion.has("from") ? motion.at("from").non_negative() : 0.0;  // s
      double until = std::numeric_limits<double>::infinity();
      if (const auto u = motion.get("until")) {
        until = u->non_negative();  // s
        if (until < from) u->fail("expected until >= from (" + std::to_string(from) + " s)");
      }
      return std::make_shared<LinearMotion>(start, motion.at("velocity").vec3(), from, until);
    }
    default: {
      motion.allow_only({"type", "pivot", "axis", "rate"});
      const Field axis = motion.at("axis");
      if (!(axis.vec3().norm() > 0.0)) axis.fail("expected a non-zero rotation axis");
      return std::make_shared<RotatingMotion>(start, motion.at("pivot").vec3(), axis.vec3(),
                                              motion.at("rate").number());  // rad/s
    }
  }
}

}  // namespace

TriangleMesh read_mesh_field(const Field& mesh, const std::string& scene_dir, MeshReport& report) {
  mesh.allow_only({"file", "unit", "scale", "box", "rectangle", "tube"});
  const int kinds = int(mesh.has("file")) + int(mesh.has("box")) + int(mesh.has("rectangle")) + int(mesh.has("tube"));
  if (kinds != 1) mesh.fail("expected exactly one of file, box, rectangle or tube");
  if (!mesh.has("file") && (mesh.has("unit") || mesh.has("scale")))
    mesh.fail("unit and scale apply to a mesh file only (box, rectangle and tube are in m)");
  if (const auto box = mesh.get("box")) {
    report.source = "box";
    return read_box(*box);
  }
  if (const auto tube = mesh.get("tube")) {
    report.source = "tube";
    return read_tube(*tube);
  }
  if (const auto rectangle = mesh.get("rectangle")) {
    report.source = "rectangle";
    return read_rectangle(*rectangle);
  }
  const Field file = mesh.at("file");
  std::filesystem::path path(file.text());
  if (path.is_relative()) path = std::filesystem::path(scene_dir) / path;
  const double unit = mesh.has("unit") ? read_length_unit(mesh.at("unit")) : 1.0;
  const double scale = mesh.has("scale") ? mesh.at("scale").positive() : 1.0;
  report.source = path.string();
  try {
    return load_mesh(path.string(), unit * scale).mesh;
  } catch (const MeshError& e) {
    file.fail(e.what());
  }
}

void read_parts(const Field& parts, const std::string& scene_dir, Model& model, std::vector<MeshReport>& meshes) {
  std::vector<int> clump_materials;
  for (const ClumpTemplate& t : model.templates) clump_materials.push_back(t.material);
  std::set<std::string> names;
  for (const Field& f : parts.items()) {
    f.allow_only({"name", "material", "mesh", "pose", "motion"});
    KinematicPart part;
    const Field name = f.at("name");
    part.name = name.text();
    if (part.name.empty() || !names.insert(part.name).second) name.fail("expected a unique, non-empty part name");
    const Field material = f.at("material");
    part.material = read_material_name(material, model.materials);
    require_interactions(material, part.material, clump_materials, model.materials);

    MeshReport report;
    report.part = part.name;
    part.mesh = read_mesh_field(f.at("mesh"), scene_dir, report);
    const Bounds b = bounding_box(part.mesh);
    report.vertices = part.mesh.vertices.size();
    report.triangles = part.mesh.triangles.size();
    report.lo = b.lo;
    report.hi = b.hi;

    const Pose start = f.has("pose") ? read_pose(f.at("pose")) : Pose{};
    part.motion = f.has("motion") ? read_motion(f.at("motion"), start) : std::make_shared<StaticMotion>(start);
    model.parts.push_back(std::move(part));
    meshes.push_back(report);
  }
}

}  // namespace spudsim
