#pragma once
// Read-only access to a results file (layout: src/io/results_writer.h, read through io/results_reader.h):
// the clump templates and part meshes once, the time of every frame, and any one frame on demand. This is
// all the renderer sees of a run; it never touches a World, and the file is opened read-only, so rendering
// cannot alter it.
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
  // m, the potato's surface in the same body frame (template_surfaces.h), drawn instead of the spheres
  // when not empty (--potatoes mesh); the file holds none, so it is empty as read.
  TriangleMesh surface;
};

struct PartShape {
  std::string name;    // the scene's part name
  TriangleMesh mesh;   // m, in the part's own frame
  bool moves = false;  // its pose differs between the first and the last frame (the spoons)
};

// The scene the run was made from, as the file's root attributes keep it (results_writer.cpp): what
// results_scene.h rebuilds the chain and the potatoes' surfaces from. Empty text: a file without them.
struct StoredScene {
  std::string file;                    // scene_file: the path as the run was given it (from where it ran)
  std::string text;                    // scene_text: the file's text, unmodified
  std::vector<std::string> overrides;  // the run's --set overrides, in order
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
};

class ResultsFrames {
 public:
  // Opens `path` read-only and reads the templates, parts and frame times; an incomplete last frame (no
  // `step`: the run was killed while writing it) is left out. Throws RenderError naming the file: missing,
  // not HDF5, a newer results layout, no /frames (not a spudsim results file), no complete frame, or a
  // malformed group.
  explicit ResultsFrames(const std::string& path);

  const std::string& path() const { return path_; }
  const ResultsGeometry& geometry() const { return geometry_; }
  const StoredScene& scene() const { return scene_; }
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
  StoredScene scene_;
};

// World-space box around everything drawn in `frame`: every part's vertices at its pose and every
// clump sphere (or surface vertex, where a template has a surface). Empty (isEmpty()) for a frame with neither.
Eigen::AlignedBox3d frame_bounds(const ResultsGeometry& geometry, const FrameState& frame);

}  // namespace spudsim
