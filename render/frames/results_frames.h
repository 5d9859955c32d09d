#pragma once
// Read-only access to a results file (layout: src/io/results_writer.h, read through io/results_reader.h):
// the clump templates, their surfaces, the part meshes and a metering run's sensor zones once, the time of
// every frame, and any one frame on demand (with the chain's joints where the file keeps them). This is
// all the renderer sees of a run; it never touches a World or the run's scene, and the file is opened
// read-only, so rendering cannot alter it.
#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <vector>

#include "core/clump_template.h"
#include "core/kinematic_part.h"
#include "core/math_types.h"
#include "io/results_reader.h"

namespace spudsim {

struct TemplateShape {
  std::string name;             // the scene's template name
  std::vector<Sphere> spheres;  // centres (m) in the principal body frame, radii (m)
  // m, the potato's surface in the same body frame, drawn instead of the spheres when not empty
  // (--potatoes mesh: scene_extras.h puts ResultsFrames::surfaces() here); empty in geometry() as read.
  TriangleMesh surface;
};

struct PartShape {
  std::string name;   // the scene's part name
  TriangleMesh mesh;  // m, in the part's own frame
  // Its motion is not static, as the file's /parts/<k>/moves says (the spoons; drawn darker); in a file
  // without it, whether its pose differs between the first and the last frame.
  bool moves = false;
};

// What stays fixed through a run: /templates/<k> and /parts/<k>, indexed by k.
struct ResultsGeometry {
  std::vector<TemplateShape> templates;
  std::vector<PartShape> parts;
};

// One saved frame, /frames/NNNNNN. Per-clump vectors have one entry per clump in the frame (n), parts
// one per part (p, the same order as ResultsGeometry::parts).
struct FrameState {
  double time = 0.0;              // s
  std::vector<std::uint64_t> id;  // seed ids
  std::vector<int> template_id;   // index into ResultsGeometry::templates
  std::vector<Vec3> position;     // m, centre of mass
  std::vector<Quat> orientation;  // principal body frame -> world
  std::vector<Vec3> velocity;     // m/s
  std::vector<Pose> parts;        // part frame -> world
  // m, the chain's link joints in link order (a metering run); empty where the frame holds none.
  std::vector<Vec3> chain_joints;
};

class ResultsFrames {
 public:
  // Opens `path` read-only and reads the templates, parts, zones and frame times; an incomplete last frame (no
  // `step`: the run was killed while writing it) is left out. Throws RenderError naming the file: missing,
  // not HDF5, a newer results layout, no /frames (not a spudsim results file), no complete frame, or a
  // malformed group.
  explicit ResultsFrames(const std::string& path);

  const std::string& path() const { return path_; }
  const ResultsGeometry& geometry() const { return geometry_; }
  // m, each template's surface in its body frame (/templates/<k>/surface_*), one per geometry().templates
  // entry; empty where the file has none (a template given as spheres; every one in an older file).
  const std::vector<TriangleMesh>& surfaces() const { return surfaces_; }
  // A metering run's sensor zones (/sensor_zones), in the file's order; empty without them.
  const std::vector<ResultsZone>& zones() const { return zones_; }
  // A metering run's file: it has sensor zones, chain joints or a /device group (a finished run written
  // before the zones and joints were kept has only the last).
  bool metering() const { return metering_; }
  // The first or the last frame holds the chain's joints (files written before they were kept hold none).
  bool has_chain_joints() const { return has_chain_joints_; }
  const std::vector<double>& times() const { return times_; }  // s, one per frame, in frame order
  // s: the file's output_interval attribute; without it, the median spacing of the frame times (0 with
  // a single frame).
  double output_interval() const { return interval_; }
  // Frame `index` (< times().size()), checked against the geometry. Throws RenderError naming the frame.
  FrameState frame(std::size_t index) const;

 private:
  std::string path_;
  ResultsReader reader_;
  std::vector<std::size_t> frames_;  // the complete frames' indices in reader_, in time order
  std::vector<double> times_;
  double interval_ = 0.0;
  ResultsGeometry geometry_;
  std::vector<TriangleMesh> surfaces_;
  std::vector<ResultsZone> zones_;
  bool metering_ = false;
  bool has_chain_joints_ = false;
};

// World-space box around everything drawn in `frame`: every part's vertices at its pose and every
// clump sphere (or surface vertex, where a template has a surface). Empty (isEmpty()) for a frame with neither.
Eigen::AlignedBox3d frame_bounds(const ResultsGeometry& geometry, const FrameState& frame);

}  // namespace spudsim
