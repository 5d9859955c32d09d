#pragma once
// `spudsim render --preview SCENE.yaml`: a scene drawn as it stands at t = 0, before anything runs, so a
// user checks a set-up in seconds: the parts (the device's spoons at their t = 0 places), the clumps the
// scene places and its t = 0 fill pass inserts (Simulation::from_scene, never stepped), coloured by
// template with a legend (as their surfaces with --potatoes mesh), and a metering scene's chain at t = 0
// and sensor zones (activity, clearing, bulk density) as coloured wireframe boxes named in the legend.
// The state at t = 0 goes into a results snapshot first (ResultsWriter: a results file of that one frame,
// in a temporary folder removed afterwards), which render/ then draws as it draws any frame of a run:
// surfaces, chain and zones all from the file.
#include <Eigen/Geometry>

#include <functional>
#include <string>
#include <vector>

#include "io/results_reader.h"
#include "render/frames/render_job.h"

namespace spudsim {

struct ZoneBox {
  std::string name;         // legend text
  Eigen::AlignedBox3d box;  // m, world
  Rgb colour;
};

// A results file's sensor zones (/sensor_zones), each in its own colour, named for the legend
// ("activity zone" for activity_zone).
std::vector<ZoneBox> sensor_zones(const std::vector<ResultsZone>& zones);

// The 12 edges of `box` as polylines (the bottom and top loops and the four uprights), in `colour`.
std::vector<Polyline> box_edges(const Eigen::AlignedBox3d& box, const Rgb& colour);

// "preview.png".
const char* preview_file_name();

struct PreviewResult {
  std::string path;  // the PNG written
  std::size_t parts = 0, clumps = 0;
  std::vector<ZoneBox> zones;  // drawn, from the snapshot (none without a `device:` section)
};

// Loads `scene` (SceneError, FillError and the World's checks come back as RenderError naming the file),
// writes its t = 0 snapshot to a temporary folder, draws it with request's view, camera, size, part opacity
// and potatoes (request.results, times and colour are not used) and writes request.out_dir/preview.png,
// and nothing else.
PreviewResult render_preview(const std::string& scene, const RenderRequest& request,
                             const std::function<void(const std::string&)>& on_message);

}  // namespace spudsim
