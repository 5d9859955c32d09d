#pragma once
// `spudsim render --preview SCENE.yaml`: a scene drawn as it stands at t = 0, before anything runs, so a
// user checks a set-up in seconds: the parts (the device's spoons at their t = 0 places), the clumps the
// scene places and its t = 0 fill pass inserts (Simulation::from_scene, never stepped), coloured by
// template with a legend (as their surfaces with --potatoes mesh), and a metering scene's chain at t = 0
// and sensor zones (activity, clearing, bulk density) as coloured wireframe boxes named in the legend.
#include <Eigen/Geometry>

#include <functional>
#include <string>
#include <vector>

#include "device/metering_sensors.h"
#include "render/frames/render_job.h"

namespace spudsim {

struct ZoneBox {
  std::string name;         // legend text
  Eigen::AlignedBox3d box;  // m, world
  Rgb colour;
};

// The zones of a metering scene's sensors, each in its own colour.
std::vector<ZoneBox> sensor_zones(const SensorSpec& spec);

// The 12 edges of `box` as polylines (the bottom and top loops and the four uprights), in `colour`.
std::vector<Polyline> box_edges(const Eigen::AlignedBox3d& box, const Rgb& colour);

// "preview.png".
const char* preview_file_name();

struct PreviewResult {
  std::string path;  // the PNG written
  std::size_t parts = 0, clumps = 0;
  std::vector<ZoneBox> zones;  // drawn (none without a `device:` section)
};

// Loads `scene` (SceneError, FillError and the World's checks come back as RenderError naming the file),
// draws it at t = 0 with request's view, camera, size and part opacity (request.results, times and
// colour are not used) and writes request.out_dir/preview.png, and nothing else.
PreviewResult render_preview(const std::string& scene, const RenderRequest& request,
                             const std::function<void(const std::string&)>& on_message);

}  // namespace spudsim
