#include "io/xdmf_heavy_data.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>

#include "io/hdf5_handle.h"

namespace spudsim {

namespace {

// One dataset of float32, int32 or int64 values, chunked as a whole and compressed where HDF5 has deflate.
void write_compressed(hid_t parent, const std::string& name, hid_t file_type, hid_t memory_type, const void* data,
                      const std::vector<hsize_t>& dims, const std::string& units) {
  const H5Id space(H5Screate_simple(int(dims.size()), dims.data(), nullptr), H5Sclose, "create a dataspace");
  const H5Id dcpl = untimed_creation(H5P_DATASET_CREATE);
  hsize_t count = 1;
  for (hsize_t d : dims) count *= d;
  // A chunk cannot be empty; an empty dataset is written contiguous.
  if (count > 0 && H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0) {
    if (H5Pset_chunk(dcpl.get(), int(dims.size()), dims.data()) < 0 || H5Pset_shuffle(dcpl.get()) < 0 ||
        H5Pset_deflate(dcpl.get(), 6) < 0)
      throw Hdf5Error("HDF5: cannot set compression for " + name);
  }
  const H5Id set(H5Dcreate2(parent, name.c_str(), file_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                 H5Dclose, "create dataset " + name);
  if (count > 0 && H5Dwrite(set.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    throw Hdf5Error("HDF5: cannot write dataset " + name);
  write_attribute(set.get(), "units", units);
}

void write_points(hid_t parent, const std::string& name, const std::vector<float>& xyz) {
  write_compressed(parent, name, H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, xyz.data(), {xyz.size() / 3, 3}, "m");
}

void write_floats(hid_t parent, const std::string& name, const std::vector<float>& v, const std::string& units) {
  write_compressed(parent, name, H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, v.data(), {v.size()}, units);
}

void append(std::vector<float>& xyz, const Vec3& p) {
  xyz.insert(xyz.end(), {float(p.x()), float(p.y()), float(p.z())});
}

// Part frame -> world. The stored quaternion is unit to rounding; normalised here so that the view does not
// scale a part by that rounding.
std::vector<float> world_vertices(const TriangleMesh& mesh, const Vec3& position, const Quat& orientation) {
  const Quat q = orientation.normalized();
  std::vector<float> xyz;
  xyz.reserve(3 * mesh.vertices.size());
  for (const Vec3& v : mesh.vertices) append(xyz, position + q * v);
  return xyz;
}

// <parent>/parts/<p>/vertices.
void write_part_vertices(hid_t parent, std::size_t p, const std::vector<float>& xyz) {
  const H5Id parts = link_exists(parent, "parts") ? open_group(parent, "parts") : create_group(parent, "parts");
  const H5Id part = create_group(parts.get(), std::to_string(p));
  write_points(part.get(), "vertices", xyz);
}

// The spheres of one frame, written under `frame_group`; returns their number.
std::size_t write_spheres(hid_t frame_group, const ClumpFrame& frame, const std::vector<ResultsTemplate>& templates,
                          const std::string& where) {
  const std::size_t n = frame.position.size();
  if (frame.id.size() != n || frame.template_id.size() != n || frame.orientation.size() != n ||
      frame.velocity.size() != n)
    throw Hdf5Error(where + ": clump datasets of different lengths");
  std::vector<float> centre, radius, speed;
  std::vector<std::int64_t> id;
  std::vector<std::int32_t> template_id;
  for (std::size_t c = 0; c < n; ++c) {
    const int t = frame.template_id[c];
    if (t < 0 || std::size_t(t) >= templates.size())
      throw Hdf5Error(where + ": template " + std::to_string(t) + " is not in /templates");
    const Quat q = frame.orientation[c].normalized();
    const float v = float(frame.velocity[c].norm());
    for (const Sphere& s : templates[std::size_t(t)].spheres) {
      append(centre, frame.position[c] + q * s.centre);
      radius.push_back(float(s.radius));
      speed.push_back(v);
      id.push_back(std::int64_t(frame.id[c]));
      template_id.push_back(t);
    }
  }
  if (radius.empty()) return 0;
  const H5Id g = create_group(frame_group, "spheres");
  write_points(g.get(), "centre", centre);
  write_floats(g.get(), "radius", radius, "m");
  write_floats(g.get(), "speed", speed, "m/s");
  write_compressed(g.get(), "id", H5T_STD_I64LE, H5T_NATIVE_INT64, id.data(), {id.size()}, "-");
  write_compressed(g.get(), "template_id", H5T_STD_I32LE, H5T_NATIVE_INT32, template_id.data(), {template_id.size()},
                   "-");
  return radius.size();
}

}  // namespace

std::string xdmf_sphere_dataset(const std::string& frame, const std::string& field) {
  return "/frames/" + frame + "/spheres/" + field;
}

std::string xdmf_part_vertices_dataset(std::size_t part, const XdmfHeavyFrame* frame) {
  const std::string tail = "parts/" + std::to_string(part) + "/vertices";
  return frame == nullptr ? "/" + tail : "/frames/" + frame->name + "/" + tail;
}

XdmfHeavyData write_xdmf_heavy_data(const ResultsReader& results, const std::string& path) {
  const std::string& source = results.path();
  const std::vector<ResultsTemplate> templates = results.templates();
  const std::vector<ResultsPart> parts = results.parts();
  XdmfHeavyData out;
  for (const ResultsPart& p : parts)
    out.parts.push_back({p.name, p.mesh.vertices.size(), p.mesh.triangles.size(), p.moves.value_or(true)});

  silence_hdf5_errors();
  const std::string temporary = path + ".tmp";
  try {
    const H5Id fcpl = untimed_creation(H5P_FILE_CREATE);
    // The HDF5 1.10 format: a dataset of one chunk needs no chunk index and a small group no symbol table,
    // which in the original format were 3.5 KB of metadata per dataset, more than its compressed values.
    const H5Id fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "create file access properties");
    if (H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V110, H5F_LIBVER_V110) < 0)
      throw Hdf5Error("HDF5: cannot ask for the 1.10 file format");
    const H5Id file(H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()), H5Fclose,
                    "create " + temporary);
    write_attribute(file.get(), "format", std::string("spudsim-xdmf-heavy-data"));
    write_attribute(file.get(), "results", std::filesystem::path(source).filename().string());
    const H5Id frames = create_group(file.get(), "frames");
    bool static_written = false;
    for (std::size_t k = 0; k < results.frame_count(); ++k) {
      if (!results.frame_complete(k)) continue;
      XdmfHeavyFrame f;
      f.results_index = k;
      f.name = results.frame_name(k);
      const std::string where = source + ": /frames/" + f.name;
      const ClumpFrame clumps =
          results.frame(k, kFrameId | kFrameTemplateId | kFramePosition | kFrameOrientation | kFrameVelocity);
      f.time = clumps.time;
      f.clumps = clumps.position.size();
      const H5Id g = create_group(frames.get(), f.name);
      f.spheres = write_spheres(g.get(), clumps, templates, where);
      out.index_length = std::max(out.index_length, std::max(f.spheres, f.clumps));

      const std::optional<PartsFrame> poses = results.frame_parts(k);
      if (poses && (poses->position.size() != parts.size() || poses->orientation.size() != parts.size()))
        throw Hdf5Error(where + "/parts: " + std::to_string(poses->position.size()) + " part poses for " +
                        std::to_string(parts.size()) + " parts in /parts");
      f.part_poses = poses.has_value() && !parts.empty();
      for (std::size_t p = 0; f.part_poses && p < parts.size(); ++p) {
        const std::vector<float> xyz = world_vertices(parts[p].mesh, poses->position[p], poses->orientation[p]);
        if (out.parts[p].moves)
          write_part_vertices(g.get(), p, xyz);
        else if (!static_written)
          write_part_vertices(file.get(), p, xyz);
      }
      static_written = static_written || f.part_poses;
      out.frames.push_back(std::move(f));
    }
    // A static part never posed (no frame has part poses) stays in its own frame: the mesh as stored.
    for (std::size_t p = 0; !static_written && p < parts.size(); ++p)
      if (!out.parts[p].moves)
        write_part_vertices(file.get(), p, world_vertices(parts[p].mesh, Vec3::Zero(), Quat::Identity()));
    if (out.index_length > 0) {
      std::vector<std::int32_t> index(out.index_length);
      for (std::size_t i = 0; i < index.size(); ++i) index[i] = std::int32_t(i);
      write_compressed(file.get(), "index", H5T_STD_I32LE, H5T_NATIVE_INT32, index.data(), {index.size()}, "-");
    }
    if (H5Fflush(file.get(), H5F_SCOPE_GLOBAL) < 0) throw Hdf5Error("HDF5: cannot flush " + temporary);
  } catch (const Hdf5Error& e) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    // The reader's errors name the results file; hdf5_handle's ("HDF5: cannot ...") name no file.
    if (std::string(e.what()).rfind("HDF5:", 0) == 0) throw Hdf5Error(path + ": " + e.what());
    throw;
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) throw Hdf5Error(path + ": cannot replace it with " + temporary + ": " + error.message());
  return out;
}

}  // namespace spudsim
