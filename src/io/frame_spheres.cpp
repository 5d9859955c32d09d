#include "io/frame_spheres.h"

#include <filesystem>
#include <map>

#include "io/hdf5_handle.h"

namespace spudsim {

FrameSpheres read_frame_spheres(const std::string& results_path, int index) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(results_path, ec)) throw FrameReadError(results_path + ": no such file");
  silence_hdf5_errors();
  if (H5Fis_hdf5(results_path.c_str()) <= 0) throw FrameReadError(results_path + ": not an HDF5 file");
  try {
    const H5Id file(H5Fopen(results_path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open " + results_path);
    if (!link_exists(file.get(), "frames") || !link_exists(file.get(), "templates"))
      throw FrameReadError(results_path + ": no /frames or /templates (not a spudsim results file)");
    struct Shape { std::vector<double> radius, offset; };
    std::map<std::uint64_t, Shape> shapes;
    const H5Id templates = open_group(file.get(), "templates");
    for (const std::string& name : member_names(templates.get())) {
      const H5Id t = open_group(templates.get(), name);
      shapes[std::stoull(name)] = {read_doubles(t.get(), "radius"), read_doubles(t.get(), "offset")};
    }
    const H5Id frames = open_group(file.get(), "frames");
    const std::vector<std::string> names = member_names(frames.get());   // zero-padded: time order
    if (names.empty()) throw FrameReadError(results_path + ": no frames");
    const long long k = index < 0 ? (long long)names.size() + index : index;
    if (k < 0 || k >= (long long)names.size())
      throw FrameReadError(results_path + ": frame " + std::to_string(index) + " out of range (" +
                           std::to_string(names.size()) + " frames)");
    const H5Id frame = open_group(frames.get(), names[std::size_t(k)]);
    FrameSpheres out;
    out.time = read_doubles(frame.get(), "time").at(0);
    const std::vector<std::uint64_t> ids = read_uint64s(frame.get(), "id");
    const std::vector<double> template_ids = read_doubles(frame.get(), "template_id");   // int32, read converted
    const std::vector<double> x = read_doubles(frame.get(), "position");
    const std::vector<double> q = read_doubles(frame.get(), "orientation");
    out.clumps = ids.size();
    if (template_ids.size() != ids.size() || x.size() != 3 * ids.size() || q.size() != 4 * ids.size())
      throw FrameReadError(results_path + ": frame " + names[std::size_t(k)] + ": datasets of different lengths");
    for (std::size_t c = 0; c < ids.size(); ++c) {
      const auto shape = shapes.find(std::uint64_t(template_ids[c]));
      if (shape == shapes.end())
        throw FrameReadError(results_path + ": frame " + names[std::size_t(k)] + ": template " +
                             std::to_string(std::uint64_t(template_ids[c])) + " is not in /templates");
      const Vec3 position(x[3 * c], x[3 * c + 1], x[3 * c + 2]);
      const Quat orientation(q[4 * c], q[4 * c + 1], q[4 * c + 2], q[4 * c + 3]);
      const Shape& s = shape->second;
      for (std::size_t i = 0; i < s.radius.size(); ++i) {
        const Vec3 offset(s.offset[3 * i], s.offset[3 * i + 1], s.offset[3 * i + 2]);
        out.spheres.push_back({position + orientation * offset, s.radius[i], ids[c]});
      }
    }
    return out;
  } catch (const Hdf5Error& e) {
    throw FrameReadError(results_path + ": " + e.what());
  }
}

}  // namespace spudsim
