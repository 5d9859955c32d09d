#include "render/results_frames.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "render/render_error.h"

namespace spudsim {

namespace {

std::vector<Vec3> vec3s(hid_t group, const std::string& name, std::size_t rows, const std::string& where) {
  const std::vector<double> v = read_doubles(group, name);
  if (v.size() != 3 * rows) throw RenderError(where + "/" + name + ": expected " + std::to_string(rows) + " x 3 values");
  std::vector<Vec3> out(rows);
  for (std::size_t i = 0; i < rows; ++i) out[i] = Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
  return out;
}

std::vector<Quat> quats(hid_t group, const std::string& name, std::size_t rows, const std::string& where) {
  const std::vector<double> v = read_doubles(group, name);
  if (v.size() != 4 * rows) throw RenderError(where + "/" + name + ": expected " + std::to_string(rows) + " x 4 values");
  std::vector<Quat> out(rows);
  for (std::size_t i = 0; i < rows; ++i) out[i] = Quat(v[4 * i], v[4 * i + 1], v[4 * i + 2], v[4 * i + 3]).normalized();
  return out;
}

std::string name_attribute(hid_t group, const std::string& fallback) {
  return H5Aexists(group, "name") > 0 ? read_string_attribute(group, "name") : fallback;
}

// Groups named 0, 1, ... in numeric order (member_names sorts by name, so "10" would come before "2").
std::vector<std::string> numbered_members(hid_t group) {
  std::vector<std::string> names = member_names(group);
  std::sort(names.begin(), names.end(), [](const std::string& a, const std::string& b) {
    return a.size() != b.size() ? a.size() < b.size() : a < b;
  });
  return names;
}

// /templates/<k>: each template's spheres in its principal body frame.
std::vector<TemplateShape> read_templates(hid_t file) {
  std::vector<TemplateShape> out;
  if (!link_exists(file, "templates")) return out;
  const H5Id templates = open_group(file, "templates");
  for (const std::string& k : numbered_members(templates.get())) {
    const H5Id t = open_group(templates.get(), k);
    TemplateShape shape;
    shape.name = name_attribute(t.get(), "template" + k);
    const std::vector<double> radius = read_doubles(t.get(), "radius");
    const std::vector<Vec3> offset = vec3s(t.get(), "offset", radius.size(), "/templates/" + k);
    for (std::size_t i = 0; i < radius.size(); ++i) shape.spheres.push_back({offset[i], radius[i]});
    out.push_back(std::move(shape));
  }
  return out;
}

// /parts/<k>: each part's mesh in its own frame, the triangles checked against the vertices.
std::vector<PartShape> read_parts(hid_t file) {
  std::vector<PartShape> out;
  if (!link_exists(file, "parts")) return out;
  const H5Id parts = open_group(file, "parts");
  for (const std::string& k : numbered_members(parts.get())) {
    const H5Id p = open_group(parts.get(), k);
    PartShape part;
    part.name = name_attribute(p.get(), "part" + k);
    const std::string where = "/parts/" + k;
    part.mesh.vertices = vec3s(p.get(), "vertices", std::size_t(dataset_dims(p.get(), "vertices").at(0)), where);
    const std::vector<double> t = read_doubles(p.get(), "triangles");   // int32 indices, exact as doubles
    for (std::size_t i = 0; i + 2 < t.size(); i += 3) {
      const std::array<int, 3> tri = {int(t[i]), int(t[i + 1]), int(t[i + 2])};
      for (const int v : tri)
        if (v < 0 || std::size_t(v) >= part.mesh.vertices.size())
          throw RenderError(where + "/triangles: vertex index " + std::to_string(v) + " out of range");
      part.mesh.triangles.push_back(tri);
    }
    out.push_back(std::move(part));
  }
  return out;
}

// The root attributes scene_file, scene_text and overrides ("" each where a file lacks one).
StoredScene read_stored_scene(hid_t file) {
  const auto text = [&](const char* name) {
    return H5Aexists(file, name) > 0 ? read_string_attribute(file, name) : std::string();
  };
  StoredScene s{text("scene_file"), text("scene_text"), {}};
  std::istringstream lines(text("overrides"));   // one override a line, as results_writer.cpp joins them
  for (std::string line; std::getline(lines, line);)
    if (!line.empty()) s.overrides.push_back(line);
  return s;
}

double median_spacing(const std::vector<double>& times) {
  if (times.size() < 2) return 0.0;
  std::vector<double> d;
  for (std::size_t i = 1; i < times.size(); ++i) d.push_back(times[i] - times[i - 1]);
  std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(d.size() / 2), d.end());
  return d[d.size() / 2];
}

}  // namespace

ResultsFrames::ResultsFrames(const std::string& path) : path_(path) {
  if (!std::filesystem::exists(path)) throw RenderError(path + ": no such file");
  silence_hdf5_errors();
  if (H5Fis_hdf5(path.c_str()) <= 0) throw RenderError(path + ": not an HDF5 file");
  try {
    file_ = H5Id(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open " + path + " read-only");
    if (!link_exists(file_.get(), "frames")) throw RenderError(path + ": no /frames group (not a spudsim results file)");
    frames_ = open_group(file_.get(), "frames");
    // NNNNNN, zero-padded: name order is frame order. A frame is complete once it holds `step`, written
    // last (results_writer.cpp); one without it (a run killed while writing it) is passed over.
    for (const std::string& name : member_names(frames_.get())) {
      const H5Id frame = open_group(frames_.get(), name);
      if (!link_exists(frame.get(), "step")) continue;
      names_.push_back(name);
      times_.push_back(read_doubles(frame.get(), "time").at(0));
    }
    if (names_.empty()) throw RenderError(path + ": no frames saved");
    geometry_.templates = read_templates(file_.get());
    geometry_.parts = read_parts(file_.get());
    scene_ = read_stored_scene(file_.get());
    const FrameState first = frame(0), last = frame(names_.size() - 1);
    for (std::size_t k = 0; k < geometry_.parts.size(); ++k)
      geometry_.parts[k].moves = !(first.parts[k].position == last.parts[k].position &&
                                   first.parts[k].orientation.coeffs() == last.parts[k].orientation.coeffs());
    interval_ = H5Aexists(file_.get(), "output_interval") > 0 ? read_double_attribute(file_.get(), "output_interval")
                                                               : median_spacing(times_);
  } catch (const Hdf5Error& e) {
    throw RenderError(path + ": " + e.what());
  } catch (const std::out_of_range&) {
    throw RenderError(path + ": a frame without its time");
  }
}

FrameState ResultsFrames::frame(std::size_t index) const {
  const std::string where = path_ + ": /frames/" + names_.at(index);
  try {
    const H5Id g = open_group(frames_.get(), names_[index]);
    FrameState f;
    f.time = times_[index];
    f.id = read_uint64s(g.get(), "id");
    const std::size_t n = f.id.size();
    for (const double k : read_doubles(g.get(), "template_id")) {
      if (k < 0 || std::size_t(k) >= geometry_.templates.size())
        throw RenderError(where + "/template_id: " + std::to_string(int(k)) + " names no /templates entry");
      f.template_id.push_back(int(k));
    }
    if (f.template_id.size() != n) throw RenderError(where + "/template_id: expected " + std::to_string(n) + " values");
    f.position = vec3s(g.get(), "position", n, where);
    f.orientation = quats(g.get(), "orientation", n, where);
    f.velocity = vec3s(g.get(), "velocity", n, where);
    if (link_exists(g.get(), "parts")) {
      const H5Id parts = open_group(g.get(), "parts");
      const std::size_t p = geometry_.parts.size();
      const std::vector<Vec3> position = vec3s(parts.get(), "position", p, where + "/parts");
      const std::vector<Quat> orientation = quats(parts.get(), "orientation", p, where + "/parts");
      for (std::size_t k = 0; k < p; ++k) f.parts.push_back({position[k], orientation[k]});
    } else {
      f.parts.assign(geometry_.parts.size(), Pose{});   // a file of static parts only: the parts' own frames
    }
    return f;
  } catch (const Hdf5Error& e) {
    throw RenderError(where + ": " + e.what());
  }
}

Eigen::AlignedBox3d frame_bounds(const ResultsGeometry& geometry, const FrameState& frame) {
  Eigen::AlignedBox3d box;   // empty
  for (std::size_t k = 0; k < geometry.parts.size() && k < frame.parts.size(); ++k)
    for (const Vec3& v : geometry.parts[k].mesh.vertices) box.extend(frame.parts[k].to_world(v));
  for (std::size_t i = 0; i < frame.position.size(); ++i) {
    const Pose pose{frame.position[i], frame.orientation[i]};
    const TemplateShape& shape = geometry.templates[std::size_t(frame.template_id[i])];
    for (const Vec3& v : shape.surface.vertices) box.extend(pose.to_world(v));
    for (const Sphere& s : shape.spheres) {
      const Vec3 c = pose.to_world(s.centre);
      box.extend(c - Vec3::Constant(s.radius));
      box.extend(c + Vec3::Constant(s.radius));
    }
  }
  return box;
}

}  // namespace spudsim
