#include "io/results_writer.h"

#include "device/chain_joints.h"
#include "io/device_results.h"
#include "io/impact_results.h"
#include "io/results_reader.h"
#include "io/template_surfaces.h"

#include <cstdio>
#include <iterator>

#include "io/version.h"

namespace spudsim {

namespace {

// File access with the HDF5 1.8 format as the oldest: its dense attribute storage lets the scene_text
// attribute exceed the 64 KiB limit of the original format (a scene listing many clumps).
H5Id file_access() {
  H5Id fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "create file access properties");
  H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V18, H5F_LIBVER_LATEST);
  return fapl;
}

std::string frame_name(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "%06zu", index);
  return name;
}

std::vector<double> flatten(const std::vector<Vec3>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const Vec3& x : v) out.insert(out.end(), {x.x(), x.y(), x.z()});
  return out;
}

std::vector<double> flatten(const std::vector<Quat>& v) {
  std::vector<double> out;
  out.reserve(4 * v.size());
  for (const Quat& q : v) out.insert(out.end(), {q.w(), q.x(), q.y(), q.z()});  // w first, as documented
  return out;
}

void write_vec3s(hid_t parent, const std::string& name, const std::vector<Vec3>& v, const std::string& units) {
  const std::vector<double> flat = flatten(v);
  write_doubles(parent, name, flat.data(), {v.size(), 3}, units);
}

void write_quats(hid_t parent, const std::string& name, const std::vector<Quat>& v) {
  const std::vector<double> flat = flatten(v);
  write_doubles(parent, name, flat.data(), {v.size(), 4}, "-");
  H5Id set(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), H5Dclose, "open dataset " + name);
  write_attribute(set.get(), "layout", std::string("w, x, y, z: unit quaternion, body frame -> world"));
}

// A per-clump field of a frame, one row per clump, as its dataset type.
void write_clump_field(hid_t frame, const ClumpField& f, const std::vector<int>& v) {
  const std::vector<std::int32_t> narrow(v.begin(), v.end());
  write_int32s(frame, f.name, narrow.data(), {v.size()}, f.unit);
}
void write_clump_field(hid_t frame, const ClumpField& f, const std::vector<std::uint64_t>& v) {
  write_uint64s(frame, f.name, v.data(), {v.size()}, f.unit);
}
void write_clump_field(hid_t frame, const ClumpField& f, const std::vector<double>& v) {
  write_doubles(frame, f.name, v.data(), {v.size()}, f.unit);
}
void write_clump_field(hid_t frame, const ClumpField& f, const std::vector<Vec3>& v) {
  write_vec3s(frame, f.name, v, f.unit);
}
void write_clump_field(hid_t frame, const ClumpField& f, const std::vector<Quat>& v) { write_quats(frame, f.name, v); }

void write_header(hid_t file, const Scene& scene) {
  std::string overrides;
  for (const std::string& o : scene.overrides) overrides += o + "\n";
  write_attribute(file, "format", std::string("spudsim-results"));
  write_attribute(file, "format_version", kResultsLayoutVersion);
  write_attribute(file, "scene_file", scene.file);
  write_attribute(file, "scene_name", scene.name);
  write_attribute(file, "scene_text", scene.text);
  write_attribute(file, "overrides", overrides);
  write_attribute(file, "spudsim_version", std::string(kVersion));
  write_attribute(file, "scene_hash", scene.hash);
  write_attribute(file, "dt", scene.model.dt);
  write_attribute(file, "seed", scene.run.seed);
  write_attribute(file, "duration", scene.run.duration);
  write_attribute(file, "output_interval", scene.run.output_interval);
}

void write_mesh(hid_t parent, const std::string& prefix, const TriangleMesh& mesh) {
  write_vec3s(parent, prefix + "vertices", mesh.vertices, "m");
  std::vector<std::int32_t> triangles;
  for (const auto& t : mesh.triangles) triangles.insert(triangles.end(), t.begin(), t.end());
  write_int32s(parent, prefix + "triangles", triangles.data(), {mesh.triangles.size(), 3}, "-");
}

void write_templates(hid_t file, const Scene& scene) {
  const Model& model = scene.model;
  const std::vector<TemplateSurface> surfaces = template_surfaces(scene);
  const H5Id group = create_group(file, "templates");
  for (std::size_t k = 0; k < model.templates.size(); ++k) {
    const ClumpTemplate& t = model.templates[k];
    const H5Id g = create_group(group.get(), std::to_string(k));
    write_attribute(g.get(), "name", t.name);
    write_attribute(g.get(), "material", model.materials.material(std::size_t(t.material)).name);
    std::vector<double> radius;
    std::vector<Vec3> offset;
    for (const Sphere& s : t.spheres) {
      radius.push_back(s.radius);
      offset.push_back(s.centre);
    }
    write_doubles(g.get(), "radius", radius.data(), {radius.size()}, "m");
    write_vec3s(g.get(), "offset", offset, "m");
    write_doubles(g.get(), "mass", &t.mass, {}, "kg");
    write_doubles(g.get(), "volume", &t.volume, {}, "m^3");
    write_doubles(g.get(), "principal_inertia", t.principal_inertia.data(), {3}, "kg m^2");
    if (!surfaces[k].mesh.triangles.empty()) write_mesh(g.get(), "surface_", surfaces[k].mesh);
  }
}

void write_parts(hid_t file, const Model& model) {
  const H5Id group = create_group(file, "parts");
  for (std::size_t k = 0; k < model.parts.size(); ++k) {
    const KinematicPart& p = model.parts[k];
    const H5Id g = create_group(group.get(), std::to_string(k));
    write_attribute(g.get(), "name", p.name);
    write_attribute(g.get(), "material", model.materials.material(std::size_t(p.material)).name);
    write_mesh(g.get(), "", p.mesh);
    const std::int32_t moves = dynamic_cast<const StaticMotion*>(p.motion.get()) == nullptr ? 1 : 0;
    write_int32s(g.get(), "moves", &moves, {}, "-");
  }
}

// A metering scene's sensor zones, in the order the layout comment gives.
void write_sensor_zones(hid_t file, const SensorSpec& sensors) {
  const std::pair<const char*, const Box3*> zones[] = {{"activity_zone", &sensors.activity_zone},
                                                       {"clearing_zone", &sensors.clearing_zone},
                                                       {"bulk_density_zone", &sensors.bulk_density_zone}};
  const H5Id group = create_group(file, "sensor_zones");
  for (std::size_t k = 0; k < std::size(zones); ++k) {
    const H5Id g = create_group(group.get(), std::to_string(k));
    write_attribute(g.get(), "name", std::string(zones[k].first));
    write_doubles(g.get(), "lo", zones[k].second->lo.data(), {3}, "m");
    write_doubles(g.get(), "hi", zones[k].second->hi.data(), {3}, "m");
  }
}

}  // namespace

ResultsWriter::ResultsWriter(std::string path, H5Id file, std::size_t frames, std::optional<MeteringDevice> device)
    : path_(std::move(path)), file_(std::move(file)), frames_(frames), device_(std::move(device)) {
  frames_group_ =
      link_exists(file_.get(), "frames") ? open_group(file_.get(), "frames") : create_group(file_.get(), "frames");
}

ResultsWriter ResultsWriter::create(const std::string& path, const Scene& scene) {
  silence_hdf5_errors();
  const H5Id fapl = file_access();
  const H5Id fcpl = untimed_creation(H5P_FILE_CREATE);  // the root group's timestamps too
  H5Id file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()), H5Fclose, "create " + path);
  write_header(file.get(), scene);
  write_templates(file.get(), scene);
  write_parts(file.get(), scene.model);
  if (scene.device) write_sensor_zones(file.get(), scene.sensors);
  ResultsWriter w(path, std::move(file), 0, scene.device);
  H5Fflush(w.file_.get(), H5F_SCOPE_GLOBAL);
  return w;
}

ResultsWriter ResultsWriter::reopen(const std::string& path, const Scene& scene, std::uint64_t step) {
  silence_hdf5_errors();
  const H5Id fapl = file_access();
  H5Id file(H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl.get()), H5Fclose, "open " + path + " to continue it");
  if (read_uint64_attribute(file.get(), "scene_hash") != scene.hash)
    throw Hdf5Error(path + " holds results of a different scene (scene hash differs); choose another --out");
  // The file keeps its format_version (none: version 1); frames of this layout are not added to a newer one.
  if (H5Aexists(file.get(), "format_version") > 0) {
    const std::uint64_t version = read_uint64_attribute(file.get(), "format_version");
    if (version > kResultsLayoutVersion)
      throw Hdf5Error(path + ": results layout version " + std::to_string(version) + "; this spudsim reads up to " +
                      std::to_string(kResultsLayoutVersion));
  }
  std::size_t kept = 0;
  if (link_exists(file.get(), "frames")) {
    const H5Id frames = open_group(file.get(), "frames");
    for (const std::string& name : member_names(frames.get())) {  // in name = time order
      const H5Id frame = open_group(frames.get(), name);
      if (link_exists(frame.get(), "step") && read_uint64s(frame.get(), "step").at(0) <= step) {
        ++kept;
      } else if (H5Ldelete(frames.get(), name.c_str(), H5P_DEFAULT) < 0) {
        throw Hdf5Error("HDF5: cannot delete frame " + name + " of " + path);
      }
    }
  }
  return ResultsWriter(path, std::move(file), kept, scene.device);
}

void ResultsWriter::write_frame(const World& world) {
  if (!file_.valid()) throw Hdf5Error("results file " + path_ + " is closed");
  const ParticleState& p = world.particles();
  const H5Id frame = create_group(frames_group_.get(), frame_name(frames_));
  const double time = world.time();
  const std::uint64_t step = world.step_count();
  write_doubles(frame.get(), "time", &time, {}, "s");
  for_each_clump_field([&](const ClumpField& f, auto member) {
    if (f.in_frames) write_clump_field(frame.get(), f, p.*member);
  });

  const H5Id parts = create_group(frame.get(), "parts");
  std::vector<Vec3> position, force, torque;
  std::vector<Quat> orientation;
  for (const PartState& s : world.parts()) {
    position.push_back(s.pose.position);
    orientation.push_back(s.pose.orientation);
    force.push_back(s.force);
    torque.push_back(s.torque);
  }
  write_vec3s(parts.get(), "position", position, "m");
  write_quats(parts.get(), "orientation", orientation);
  write_vec3s(parts.get(), "force", force, "N");
  write_vec3s(parts.get(), "torque", torque, "N m");
  if (device_) write_vec3s(frame.get(), "chain_joints", chain_joints(*device_, time), "m");
  // Written last: a frame holding `step` is complete; reopen() drops any frame without it.
  write_uint64s(frame.get(), "step", &step, {}, "-");
  ++frames_;
  if (H5Fflush(file_.get(), H5F_SCOPE_GLOBAL) < 0) throw Hdf5Error("HDF5: cannot flush " + path_);
}

void ResultsWriter::write_device(const MeteringSensors& sensors) {
  if (!file_.valid()) throw Hdf5Error("HDF5: " + path_ + " is closed");
  write_device_group(file_.get(), sensors);
  H5Fflush(file_.get(), H5F_SCOPE_GLOBAL);
}

void ResultsWriter::write_impacts(const ImpactReport& impacts) {
  if (!file_.valid()) throw Hdf5Error("HDF5: " + path_ + " is closed");
  write_impacts_group(file_.get(), impacts);
  H5Fflush(file_.get(), H5F_SCOPE_GLOBAL);
}

void ResultsWriter::close() {
  frames_group_.reset();
  file_.reset();
}

}  // namespace spudsim
