#include "io/frame_spheres.h"

#include "io/results_reader.h"

namespace spudsim {

FrameSpheres read_frame_spheres(const std::string& results_path, int index) {
  try {
    const ResultsReader reader(results_path);  // "<results>: no such file", "not an HDF5 file", ...
    if (!reader.has_frames() || !reader.has_templates())
      throw FrameReadError(results_path + ": no /frames or /templates (not a spudsim results file)");
    const std::vector<ResultsTemplate> templates = reader.templates();
    const std::size_t frames = reader.frame_count();  // time order
    if (frames == 0) throw FrameReadError(results_path + ": no frames");
    const long long k = index < 0 ? (long long)frames + index : index;
    if (k < 0 || k >= (long long)frames)
      throw FrameReadError(results_path + ": frame " + std::to_string(index) + " out of range (" +
                           std::to_string(frames) + " frames)");
    const std::string& name = reader.frame_name(std::size_t(k));
    const ClumpFrame frame =
        reader.frame(std::size_t(k), kFrameId | kFrameTemplateId | kFramePosition | kFrameOrientation);
    FrameSpheres out;
    out.time = frame.time;
    const std::size_t n = frame.id.size();
    out.clumps = n;
    if (frame.template_id.size() != n || frame.position.size() != n || frame.orientation.size() != n)
      throw FrameReadError(results_path + ": frame " + name + ": datasets of different lengths");
    for (std::size_t c = 0; c < n; ++c) {
      const int t = frame.template_id[c];
      if (t < 0 || std::size_t(t) >= templates.size())
        throw FrameReadError(results_path + ": frame " + name + ": template " + std::to_string(t) +
                             " is not in /templates");
      const Vec3& position = frame.position[c];
      const Quat& orientation = frame.orientation[c];
      for (const Sphere& s : templates[std::size_t(t)].spheres)
        out.spheres.push_back({position + orientation * s.centre, s.radius, frame.id[c]});
    }
    return out;
  } catch (const Hdf5Error& e) {
    throw FrameReadError(e.what());  // the reader's messages name the file
  }
}

}  // namespace spudsim
