#include "app/scene_preview.h"

#include <chrono>
#include <filesystem>
#include <sstream>

#include "io/scene.h"
#include "render/frames/png_writer.h"
#include "render/frames/world_snapshot.h"
#include "render/render_error.h"
#include "run/simulation.h"

namespace spudsim {

namespace {

Eigen::AlignedBox3d aligned(const Box3& b) { return Eigen::AlignedBox3d(b.lo, b.hi); }

}  // namespace

std::vector<ZoneBox> sensor_zones(const SensorSpec& spec) {
  // Saturated colours outside the templates' muted palette (colour_map.h), so a wire never reads as a
  // potato of some template, and apart from the grey parts.
  return {{"activity zone", aligned(spec.activity_zone), {0.0, 0.62, 0.0}},
          {"clearing zone", aligned(spec.clearing_zone), {0.85, 0.0, 0.75}},
          {"bulk density zone", aligned(spec.bulk_density_zone), {0.0, 0.75, 0.9}}};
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

  const SceneExtras extras = scene_extras(scene, world_geometry(sim.world().model()), potatoes, on_message);
  const ResultsGeometry& geometry = extras.geometry;
  const FrameState frame = world_frame(sim.world());
  PreviewResult out;
  out.parts = geometry.parts.size();
  out.clumps = frame.position.size();
  if (sim.sensors() != nullptr) out.zones = sensor_zones(sim.sensors()->spec());
  std::vector<Polyline> lines = extras.chain_at(frame.time, style.draw);  // first: the zones' wires are drawn over it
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
  out.path = (std::filesystem::path(request.out_dir) / preview_file_name()).string();
  write_png(out.path, renderer.render(frame, camera, bounds, style, lines));
  std::ostringstream m;
  m << "preview of " << scene_path << ": " << out.parts << " parts, " << out.clumps << " clumps, " << out.zones.size()
    << " zones -> " << out.path << " ("
    << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s)";
  on_message(m.str());
  return out;
}

}  // namespace spudsim
