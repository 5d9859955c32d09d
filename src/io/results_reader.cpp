#include "io/results_reader.h"

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace spudsim {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// An error the reader raised itself, its message already whole ("<path>: <where>: ..."): the guards pass
// it on unchanged, where they prefix the low-level errors of hdf5_handle.h with the file and the group.
class ReaderError : public Hdf5Error {
 public:
  using Hdf5Error::Hdf5Error;
};

std::string located(const std::string& path, const std::string& where) {
  return path + ": " + (where.empty() ? std::string() : where + ": ");
}

[[noreturn]] void fail(const std::string& path, const std::string& where, const std::string& message) {
  throw ReaderError(located(path, where) + message);
}

// Runs `read`, naming the file and the group `where` in any Hdf5Error it throws.
template <typename Read>
auto guarded(const std::string& path, const std::string& where, Read&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const ReaderError&) {
    throw;
  } catch (const Hdf5Error& e) {
    throw ReaderError(located(path, where) + e.what());
  }
}

// Groups named 0, 1, ... in numeric order (member_names sorts by name, so "10" would come before "2").
std::vector<std::string> numbered_members(hid_t group) {
  std::vector<std::string> names = member_names(group);
  std::sort(names.begin(), names.end(), [](const std::string& a, const std::string& b) {
    return a.size() != b.size() ? a.size() < b.size() : a < b;
  });
  return names;
}

bool has_attribute(hid_t object, const char* name) { return H5Aexists(object, name) > 0; }

std::string string_attribute(hid_t object, const char* name, const std::string& fallback = std::string()) {
  return has_attribute(object, name) ? read_string_attribute(object, name) : fallback;
}

std::optional<double> double_attribute(hid_t object, const char* name) {
  if (!has_attribute(object, name)) return std::nullopt;
  return read_double_attribute(object, name);
}

std::optional<std::uint64_t> uint64_attribute(hid_t object, const char* name) {
  if (!has_attribute(object, name)) return std::nullopt;
  return read_uint64_attribute(object, name);
}

std::vector<Vec3> to_vec3s(const std::vector<double>& v) {
  std::vector<Vec3> out(v.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
  return out;
}

// A dataset of rows of `width` values, refused (naming it) when its values do not fill whole rows.
std::vector<double> rows_of(const std::string& path, const std::string& where, hid_t group, const std::string& name,
                            std::size_t width) {
  std::vector<double> v = read_doubles(group, name);
  if (v.size() % width != 0)
    fail(path, where + "/" + name, std::to_string(v.size()) + " values, expected (n x " + std::to_string(width) + ")");
  return v;
}

std::vector<Vec3> vec3s(const std::string& path, const std::string& where, hid_t group, const std::string& name) {
  return to_vec3s(rows_of(path, where, group, name, 3));
}

// Quaternions stored w, x, y, z (results_writer.cpp), as stored: not renormalised.
std::vector<Quat> quats(const std::string& path, const std::string& where, hid_t group, const std::string& name) {
  const std::vector<double> v = rows_of(path, where, group, name, 4);
  std::vector<Quat> out;
  out.reserve(v.size() / 4);
  for (std::size_t i = 0; i + 3 < v.size(); i += 4) out.emplace_back(v[i], v[i + 1], v[i + 2], v[i + 3]);
  return out;
}

// `prefix`vertices and `prefix`triangles of `group` as a mesh, each triangle's indices checked against the
// vertices (int32 indices, exact as doubles).
TriangleMesh mesh_of(const std::string& path, const std::string& where, hid_t group, const std::string& prefix) {
  TriangleMesh mesh;
  mesh.vertices = vec3s(path, where, group, prefix + "vertices");
  const std::vector<double> t = read_doubles(group, prefix + "triangles");
  for (std::size_t i = 0; i + 2 < t.size(); i += 3) {
    const std::array<int, 3> tri = {int(t[i]), int(t[i + 1]), int(t[i + 2])};
    for (const int v : tri)
      if (v < 0 || std::size_t(v) >= mesh.vertices.size())
        fail(path, where + "/" + prefix + "triangles", "vertex index " + std::to_string(v) + " out of range");
    mesh.triangles.push_back(tri);
  }
  return mesh;
}

std::vector<int> to_ints(const std::vector<double>& v) {  // int32 datasets, exact as doubles
  std::vector<int> out;
  out.reserve(v.size());
  for (const double x : v) out.push_back(int(x));
  return out;
}

// /device/<name>, or an invalid H5Id where the file lacks it.
H5Id device_group(hid_t file, const std::string& name) {
  if (!link_exists(file, "device")) return H5Id();
  const H5Id device = open_group(file, "device");
  return link_exists(device.get(), name) ? open_group(device.get(), name) : H5Id();
}

// A /device column: empty where the group or the dataset is absent.
bool has_dataset(const H5Id& group, const std::string& name) { return group.valid() && link_exists(group.get(), name); }
std::vector<double> doubles_column(const H5Id& g, const std::string& name) {
  return has_dataset(g, name) ? read_doubles(g.get(), name) : std::vector<double>();
}
std::vector<int> ints_column(const H5Id& g, const std::string& name) { return to_ints(doubles_column(g, name)); }
std::vector<std::uint64_t> uint64s_column(const H5Id& g, const std::string& name) {
  return has_dataset(g, name) ? read_uint64s(g.get(), name) : std::vector<std::uint64_t>();
}

}  // namespace

ResultsReader::ResultsReader(const std::string& path) : path_(path) {
  std::error_code ec;
  if (!fs::exists(path_, ec)) throw Hdf5Error(path_ + ": no such file");
  if (!fs::is_regular_file(path_, ec)) throw Hdf5Error(path_ + ": not a file");
  silence_hdf5_errors();
  if (H5Fis_hdf5(path_.c_str()) <= 0) throw Hdf5Error(path_ + ": not an HDF5 file");
  guarded(path_, "", [&] {
    file_ = H5Id(H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open it read-only");
    // Files made by hand (tests) carry no format attribute; one that names another format is foreign.
    const std::string format = string_attribute(file_.get(), "format");
    if (!format.empty() && format != "spudsim-results")
      fail(path_, "", "not a spudsim results file (format '" + format + "')");
    // Files written before the attribute came have the layout of version 1.
    layout_version_ = uint64_attribute(file_.get(), "format_version").value_or(1);
    if (layout_version_ > kResultsLayoutVersion)
      fail(path_, "",
           "results layout version " + std::to_string(layout_version_) + "; this spudsim reads up to " +
               std::to_string(kResultsLayoutVersion));
    has_frames_ = link_exists(file_.get(), "frames");
    if (has_frames_) {
      frames_ = open_group(file_.get(), "frames");
      frame_names_ = member_names(frames_.get());  // NNNNNN, zero-padded: name order is time order
    }
  });
}

ResultsHeader ResultsReader::header() const {
  return guarded(path_, "", [&] {
    const hid_t f = file_.get();
    ResultsHeader h;
    h.layout_version = layout_version_;
    h.format = string_attribute(f, "format");
    h.spudsim_version = string_attribute(f, "spudsim_version");
    h.scene_file = string_attribute(f, "scene_file");
    h.scene_name = string_attribute(f, "scene_name");
    h.scene_text = string_attribute(f, "scene_text");
    std::istringstream lines(string_attribute(f, "overrides"));  // one a line, as results_writer.cpp joins them
    for (std::string line; std::getline(lines, line);)
      if (!line.empty()) h.overrides.push_back(line);
    h.scene_hash = uint64_attribute(f, "scene_hash");
    h.seed = uint64_attribute(f, "seed");
    h.dt = double_attribute(f, "dt");
    h.duration = double_attribute(f, "duration");
    h.output_interval = double_attribute(f, "output_interval");
    return h;
  });
}

bool ResultsReader::has_templates() const { return link_exists(file_.get(), "templates"); }

std::vector<ResultsTemplate> ResultsReader::templates() const {
  return guarded(path_, "/templates", [&] {
    std::vector<ResultsTemplate> out;
    if (!has_templates()) return out;
    const H5Id group = open_group(file_.get(), "templates");
    for (const std::string& k : numbered_members(group.get())) {
      const std::string where = "/templates/" + k;
      out.push_back(guarded(path_, where, [&] {
        const H5Id t = open_group(group.get(), k);
        ResultsTemplate r;
        r.name = string_attribute(t.get(), "name", "template" + k);
        r.material = string_attribute(t.get(), "material");
        const std::vector<double> radius = read_doubles(t.get(), "radius");
        const std::vector<double> offset = read_doubles(t.get(), "offset");
        if (offset.size() != 3 * radius.size())
          fail(path_, where + "/offset", "expected " + std::to_string(radius.size()) + " x 3 values");
        const std::vector<Vec3> centre = to_vec3s(offset);
        for (std::size_t i = 0; i < radius.size(); ++i) r.spheres.push_back({centre[i], radius[i]});
        const auto scalar = [&](const char* name) {
          const std::vector<double> v =
              link_exists(t.get(), name) ? read_doubles(t.get(), name) : std::vector<double>();
          return v.empty() ? kNaN : v[0];
        };
        r.mass = scalar("mass");
        r.volume = scalar("volume");
        if (link_exists(t.get(), "principal_inertia")) {
          const std::vector<double> v = read_doubles(t.get(), "principal_inertia");
          if (v.size() == 3) r.principal_inertia = Vec3(v[0], v[1], v[2]);
        }
        if (link_exists(t.get(), "surface_vertices")) r.surface = mesh_of(path_, where, t.get(), "surface_");
        return r;
      }));
    }
    return out;
  });
}

std::vector<ResultsPart> ResultsReader::parts() const {
  return guarded(path_, "/parts", [&] {
    std::vector<ResultsPart> out;
    if (!link_exists(file_.get(), "parts")) return out;
    const H5Id group = open_group(file_.get(), "parts");
    for (const std::string& k : numbered_members(group.get())) {
      const std::string where = "/parts/" + k;
      out.push_back(guarded(path_, where, [&] {
        const H5Id p = open_group(group.get(), k);
        ResultsPart r;
        r.name = string_attribute(p.get(), "name", "part" + k);
        r.material = string_attribute(p.get(), "material");
        r.mesh = mesh_of(path_, where, p.get(), "");
        if (link_exists(p.get(), "moves")) {
          const std::vector<double> v = read_doubles(p.get(), "moves");
          if (v.size() != 1) fail(path_, where + "/moves", "expected one value");
          r.moves = v[0] != 0.0;
        }
        return r;
      }));
    }
    return out;
  });
}

std::vector<std::string> ResultsReader::part_names() const {
  return guarded(path_, "/parts", [&] {
    std::vector<std::string> out;
    if (!link_exists(file_.get(), "parts")) return out;
    const H5Id group = open_group(file_.get(), "parts");
    for (const std::string& k : numbered_members(group.get())) {
      const H5Id p = open_group(group.get(), k);
      out.push_back(string_attribute(p.get(), "name", "part" + k));
    }
    return out;
  });
}

std::vector<ResultsZone> ResultsReader::sensor_zones() const {
  return guarded(path_, "/sensor_zones", [&] {
    std::vector<ResultsZone> out;
    if (!link_exists(file_.get(), "sensor_zones")) return out;
    const H5Id group = open_group(file_.get(), "sensor_zones");
    for (const std::string& k : numbered_members(group.get())) {
      const std::string where = "/sensor_zones/" + k;
      out.push_back(guarded(path_, where, [&] {
        const H5Id z = open_group(group.get(), k);
        ResultsZone r;
        r.name = string_attribute(z.get(), "name", "zone" + k);
        const std::vector<Vec3> lo = vec3s(path_, where, z.get(), "lo"), hi = vec3s(path_, where, z.get(), "hi");
        if (lo.size() != 1) fail(path_, where + "/lo", "expected 3 values");
        if (hi.size() != 1) fail(path_, where + "/hi", "expected 3 values");
        r.lo = lo[0];
        r.hi = hi[0];
        return r;
      }));
    }
    return out;
  });
}

bool ResultsReader::frame_complete(std::size_t k) const {
  const std::string& name = frame_name(k);
  return guarded(path_, "/frames/" + name, [&] {
    const H5Id g = open_group(frames_.get(), name);
    return link_exists(g.get(), "step");
  });
}

double ResultsReader::frame_time(std::size_t k) const {
  const std::string& name = frame_name(k);
  const std::string where = "/frames/" + name;
  return guarded(path_, where, [&] {
    const H5Id g = open_group(frames_.get(), name);
    const std::vector<double> t = read_doubles(g.get(), "time");
    if (t.empty()) fail(path_, where, "a frame without its time");
    return t[0];
  });
}

std::size_t ResultsReader::frame_clumps(std::size_t k) const {
  const std::string& name = frame_name(k);
  const std::string where = "/frames/" + name;
  return guarded(path_, where, [&] {
    const H5Id g = open_group(frames_.get(), name);
    const std::vector<hsize_t> dims = dataset_dims(g.get(), "position");
    if (dims.empty()) fail(path_, where + "/position", "expected an (n x 3) dataset");
    return std::size_t(dims[0]);
  });
}

ClumpFrame ResultsReader::frame(std::size_t k, unsigned fields) const {
  const std::string& name = frame_name(k);
  const std::string where = "/frames/" + name;
  return guarded(path_, where, [&] {
    const H5Id g = open_group(frames_.get(), name);
    ClumpFrame f;
    const std::vector<double> t = read_doubles(g.get(), "time");
    if (t.empty()) fail(path_, where, "a frame without its time");
    f.time = t[0];
    if (fields & kFrameId) f.id = read_uint64s(g.get(), "id");
    if (fields & kFrameTemplateId) f.template_id = to_ints(read_doubles(g.get(), "template_id"));
    if (fields & kFramePosition) f.position = vec3s(path_, where, g.get(), "position");
    if (fields & kFrameOrientation) f.orientation = quats(path_, where, g.get(), "orientation");
    if (fields & kFrameVelocity) f.velocity = vec3s(path_, where, g.get(), "velocity");
    if (fields & kFrameAngularVelocity) f.angular_velocity = vec3s(path_, where, g.get(), "angular_velocity");
    return f;
  });
}

std::optional<PartsFrame> ResultsReader::frame_parts(std::size_t k) const {
  const std::string& name = frame_name(k);
  const std::string where = "/frames/" + name + "/parts";
  return guarded(path_, where, [&]() -> std::optional<PartsFrame> {
    const H5Id g = open_group(frames_.get(), name);
    if (!link_exists(g.get(), "parts")) return std::nullopt;
    const H5Id parts = open_group(g.get(), "parts");
    PartsFrame p;
    p.position = vec3s(path_, where, parts.get(), "position");
    p.orientation = quats(path_, where, parts.get(), "orientation");
    p.force = vec3s(path_, where, parts.get(), "force");
    p.torque = vec3s(path_, where, parts.get(), "torque");
    return p;
  });
}

std::vector<Vec3> ResultsReader::frame_chain_joints(std::size_t k) const {
  const std::string& name = frame_name(k);
  const std::string where = "/frames/" + name;
  return guarded(path_, where, [&] {
    const H5Id g = open_group(frames_.get(), name);
    return link_exists(g.get(), "chain_joints") ? vec3s(path_, where, g.get(), "chain_joints") : std::vector<Vec3>();
  });
}

std::string ResultsReader::frame_dataset(std::size_t k, FrameFields field) const {
  const char* name = nullptr;
  switch (field) {
    case kFrameId:
      name = "id";
      break;
    case kFrameTemplateId:
      name = "template_id";
      break;
    case kFramePosition:
      name = "position";
      break;
    case kFrameOrientation:
      name = "orientation";
      break;
    case kFrameVelocity:
      name = "velocity";
      break;
    case kFrameAngularVelocity:
      name = "angular_velocity";
      break;
    default:
      throw std::invalid_argument("ResultsReader::frame_dataset: expected a single field");
  }
  return "/frames/" + frame_name(k) + "/" + name;
}

std::string ResultsReader::part_triangles_dataset(std::size_t k) const {
  return guarded(path_, "/parts", [&] {
    const std::vector<std::string> names = numbered_members(open_group(file_.get(), "parts").get());
    if (k >= names.size()) fail(path_, "/parts", "no part " + std::to_string(k));
    return "/parts/" + names[k] + "/triangles";
  });
}

bool ResultsReader::has_device() const { return link_exists(file_.get(), "device"); }

DeviceAttributes ResultsReader::device_attributes() const {
  return guarded(path_, "/device", [&] {
    DeviceAttributes a;
    if (!has_device()) return a;
    const H5Id d = open_group(file_.get(), "device");
    a.chain_speed = double_attribute(d.get(), "chain_speed");
    a.forward_speed = double_attribute(d.get(), "forward_speed");
    a.spacing = double_attribute(d.get(), "spacing");
    a.theoretical_spacing = double_attribute(d.get(), "theoretical_spacing");
    a.lost = uint64_attribute(d.get(), "lost");
    return a;
  });
}

PassageSeries ResultsReader::passages() const {
  const std::string where = "/device/passages";
  return guarded(path_, where, [&] {
    const H5Id g = device_group(file_.get(), "passages");
    PassageSeries s;
    s.present = g.valid();
    s.assembly = ints_column(g, "assembly");
    s.lap = ints_column(g, "lap");
    s.collect_time = doubles_column(g, "collect_time");
    const std::vector<int> held = ints_column(g, "held");
    if (held.size() % 4 != 0) fail(path_, where + "/held", std::to_string(held.size()) + " values, expected (n x 4)");
    for (std::size_t i = 0; i < held.size(); i += 4) s.held.push_back({held[i], held[i + 1], held[i + 2], held[i + 3]});
    s.complete = ints_column(g, "complete");
    return s;
  });
}

DeliverySeries ResultsReader::deliveries() const {
  const std::string where = "/device/deliveries";
  return guarded(path_, where, [&] {
    const H5Id g = device_group(file_.get(), "deliveries");
    DeliverySeries s;
    s.present = g.valid();
    s.id = uint64s_column(g, "id");
    s.passage = ints_column(g, "passage");
    s.time = doubles_column(g, "time");
    if (has_dataset(g, "position")) s.position = vec3s(path_, where, g.get(), "position");
    if (has_dataset(g, "velocity")) s.velocity = vec3s(path_, where, g.get(), "velocity");
    s.landing_time = doubles_column(g, "landing_time");
    s.ground_x = doubles_column(g, "ground_x");
    return s;
  });
}

ActivitySeries ResultsReader::activity() const {
  return guarded(path_, "/device/activity", [&] {
    const H5Id g = device_group(file_.get(), "activity");
    ActivitySeries s;
    s.present = g.valid();
    s.time = doubles_column(g, "time");
    s.count = ints_column(g, "count");
    s.mean_speed = doubles_column(g, "mean_speed");
    s.mean_angular_speed = doubles_column(g, "mean_angular_speed");
    s.bulk_density = doubles_column(g, "bulk_density");
    return s;
  });
}

ClearingSeries ResultsReader::clearing() const {
  return guarded(path_, "/device/clearing", [&] {
    const H5Id g = device_group(file_.get(), "clearing");
    ClearingSeries s;
    s.present = g.valid();
    s.time = doubles_column(g, "time");
    s.entries = ints_column(g, "entries");
    return s;
  });
}

LoadSeries ResultsReader::loads() const {
  const std::string where = "/device/loads";
  return guarded(path_, where, [&] {
    const H5Id g = device_group(file_.get(), "loads");
    LoadSeries s;
    s.present = g.valid();
    s.time = doubles_column(g, "time");
    if (has_dataset(g, "force")) {
      const std::vector<hsize_t> dims = dataset_dims(g.get(), "force");
      if (dims.size() != 3 || dims[2] != 3) fail(path_, where + "/force", "expected a (samples x parts x 3) dataset");
      s.parts = std::size_t(dims[1]);
      s.force = vec3s(path_, where, g.get(), "force");
    }
    if (has_dataset(g, "torque")) s.torque = vec3s(path_, where, g.get(), "torque");
    s.drive_torque = doubles_column(g, "drive_torque");
    s.drive_power = doubles_column(g, "drive_power");
    return s;
  });
}

bool ResultsReader::has_impacts() const { return link_exists(file_.get(), "impacts"); }

ImpactReport ResultsReader::impacts() const {
  return guarded(path_, "/impacts", [&] {
    ImpactReport r;
    r.speed_floor = kNaN;
    if (!has_impacts()) return r;
    const H5Id g = open_group(file_.get(), "impacts");
    if (const auto floor = double_attribute(g.get(), "speed_floor")) r.speed_floor = *floor;
    const std::vector<int> impacts = ints_column(g, "impacts");
    const std::size_t n = impacts.size();
    const auto checked = [&](auto v, const char* name) {
      if (v.size() != n)
        fail(path_, std::string("/impacts/") + name,
             std::to_string(v.size()) + " values, expected " + std::to_string(n));
      return v;
    };
    const auto id = checked(uint64s_column(g, "id"), "id");
    const auto part_impacts = checked(ints_column(g, "part_impacts"), "part_impacts");
    const auto max_energy = checked(doubles_column(g, "max_energy"), "max_energy");
    const auto total_energy = checked(doubles_column(g, "total_energy"), "total_energy");
    const auto part_energy = checked(doubles_column(g, "part_energy"), "part_energy");
    const auto max_speed = checked(doubles_column(g, "max_speed"), "max_speed");
    for (std::size_t i = 0; i < n; ++i)
      r.totals.push_back(
          {id[i], impacts[i], part_impacts[i], max_energy[i], total_energy[i], part_energy[i], max_speed[i]});
    return r;
  });
}

}  // namespace spudsim
