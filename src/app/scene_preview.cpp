#include "app/scene_preview.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <sstream>

#include "io/results_writer.h"
#include "io/scene.h"
#include "render/frames/png_writer.h"
#include "render/render_error.h"
#include "run/simulation.h"

namespace spudsim {

namespace fs = std::filesystem;

namespace {

// A folder of our own under the system's temporary one, removed with everything in it on leaving.
class TemporaryFolder {
 public:
  TemporaryFolder() {
    static std::atomic<int> count{0};
    path_ =
        fs::temp_directory_path() / ("spudsim_preview_" + std::to_string(::getpid()) + "_" + std::to_string(count++));
    std::error_code ignored;  // a folder that cannot be made fails the snapshot's write, which says so
    fs::create_directories(path_, ignored);
  }
  ~TemporaryFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// The legend's colour of a zone by its name in the file; a zone of another name (a file written by other
// code) in grey.
Rgb zone_colour(const std::string& name) {
  // Saturated colours outside the templates' muted palette (colour_map.h), so a wire never reads as a
  // potato of some template, and apart from the grey parts.
  if (name == "activity_zone") return {0.0, 0.62, 0.0};
  if (name == "clearing_zone") return {0.85, 0.0, 0.75};
  if (name == "bulk_density_zone") return {0.0, 0.75, 0.9};
  return {0.3, 0.3, 0.3};
}

}  // namespace

std::vector<ZoneBox> sensor_zones(const std::vector<ResultsZone>& zones) {
  std::vector<ZoneBox> out;
  for (const ResultsZone& z : zones) {
    std::string legend = z.name;
    for (char& c : legend)
      if (c == '_') c = ' ';
    out.push_back({legend, Eigen::AlignedBox3d(z.lo, z.hi), zone_colour(z.name)});
  }
  return out;
}

std::vector<Polyline> box_edges(const Eigen::AlignedBox3d& box, const Rgb& colour) {
  const Vec3 a = box.min(), b = box.max();
  const auto corner = [&](bool x, bool y, bool z) {
    return Vec3(x ? b.x() : a.x(), y ? b.y() : a.y(), z ? b.z() : a.z());
  };
  std::vector<Polyline> out;
  for (const bool top : {false, true})
    out.push_back(
        {{corner(0, 0, top), corner(1, 0, top), corner(1, 1, top), corner(0, 1, top), corner(0, 0, top)}, {}});
  for (const bool x : {false, true})
    for (const bool y : {false, true}) out.push_back({{corner(x, y, false), corner(x, y, true)}, {}});
  for (Polyline& l : out) l.colours.assign(l.points.size(), colour);
  return out;
}

const char* preview_file_name() { return "preview.png"; }

PreviewResult render_preview(const std::string& scene_path, const RenderRequest& request,
                             const std::function<void(const std::string&)>& on_message) {
  const auto start = std::chrono::steady_clock::now();
  RenderRequest look = request;
  look.colour = "shape";  // at t = 0 nearly everything is at rest: the templates tell more than speeds
  RenderStyle style = request_style(look);
  parse_view(request.view);
  const PotatoLook potatoes = parse_potato_look(request.potatoes);
  // Every failure of loading or starting the scene as a RenderError naming the file (SceneError's
  // message names it already; FillError's and the World's time-step check do not).
  const auto named = [&](const std::exception& e) {
    const std::string what = e.what();
    return RenderError(what.find(scene_path) == std::string::npos ? scene_path + ": " + what : what);
  };
  const Scene scene = [&] {
    try {
      return load_scene(scene_path);
    } catch (const std::exception& e) {
      throw named(e);
    }
  }();
  const Simulation sim = [&] {  // refers to `scene`, which outlives it
    try {
      return Simulation::from_scene(scene);
    } catch (const std::exception& e) {
      throw named(e);
    }
  }();

  // The t = 0 state as a results file of one frame, read back as any run's.
  const TemporaryFolder folder;
  const std::string snapshot = (folder.path() / "preview.h5").string();
  try {
    ResultsWriter writer = ResultsWriter::create(snapshot, scene);
    writer.write_frame(sim.world());
  } catch (const Hdf5Error& e) {
    throw RenderError(scene_path + ": cannot write its t = 0 snapshot: " + e.what());
  }
  const ResultsFrames results(snapshot);
  const SceneExtras extras = scene_extras(results, potatoes, on_message);
  const ResultsGeometry& geometry = extras.geometry;
  const FrameState frame = results.frame(0);
  PreviewResult out;
  out.parts = geometry.parts.size();
  out.clumps = frame.position.size();
  out.zones = sensor_zones(results.zones());
  std::vector<Polyline> lines = extras.chain_at(frame, style.draw);  // first: the zones' wires are drawn over it
  Eigen::AlignedBox3d bounds = frame_bounds(geometry, frame);
  for (const ZoneBox& z : out.zones) {
    const std::vector<Polyline> edges = box_edges(z.box, z.colour);
    lines.insert(lines.end(), edges.begin(), edges.end());
    bounds.extend(z.box);
    style.legend.push_back({z.name, z.colour});
  }
  if (bounds.isEmpty()) throw RenderError(scene_path + ": the scene has no parts, no clumps and no zones to draw");
  const Camera camera = request_camera(request, bounds);
  make_output_folder(request.out_dir);
  style.label = "preview, t = 0";
  const FrameRenderer renderer(request.width, request.height, geometry);
  out.path = (fs::path(request.out_dir) / preview_file_name()).string();
  write_png(out.path, renderer.render(frame, camera, bounds, style, lines));
  std::ostringstream m;
  m << "preview of " << scene_path << ": " << out.parts << " parts, " << out.clumps << " clumps, " << out.zones.size()
    << " zones -> " << out.path << " ("
    << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s)";
  on_message(m.str());
  return out;
}

}  // namespace spudsim
