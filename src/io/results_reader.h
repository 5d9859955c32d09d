#pragma once
// The one reader of results files (layout: io/results_writer.h). Every read of results.h5 goes through
// ResultsReader, so the dataset names live only here and in the writer; callers get typed values.
//
// The file is opened read-only. Every error is an Hdf5Error whose message begins "<path>: " and, for a
// read inside a group, names the group ("<path>: /frames/000003: HDF5: cannot open dataset velocity").
//
// Absent parts of a file: a string attribute the file lacks reads as "", a number as std::nullopt (or NaN
// where so documented). The /device series and /impacts read as empty where the file lacks the group (a
// series says whether it was there: `present`), and a /device dataset the file lacks reads as empty
// (hand-made files, and files from before a series was added: bulk_density came later), so callers check
// the lengths they rely on. The datasets added within layout version 1 (results_writer.h's [*]: the
// templates' surfaces, the parts' moves, /sensor_zones, the frames' chain_joints) read as empty (or
// nullopt) where the file lacks them: files written before they came. A frame's clump fields and
// part poses, the templates' spheres and the parts' meshes are required: their absence is an error.
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/clump_template.h"
#include "core/kinematic_part.h"
#include "core/math_types.h"
#include "io/hdf5_handle.h"
#include "io/impact_results.h"

namespace spudsim {

// The results layout this spudsim writes and the newest it reads (the root attribute format_version).
inline constexpr std::uint64_t kResultsLayoutVersion = 1;

// The root attributes: the scene the run was made from and the run's settings.
struct ResultsHeader {
  std::uint64_t layout_version = 1;  // 1 where the file has none (written before the attribute came)
  std::string format;                // "spudsim-results"
  std::string spudsim_version;       // of the spudsim that wrote the file
  std::string scene_file;            // the scene's path as the run was given it (from where it ran)
  std::string scene_name;
  std::string scene_text;              // the scene file's text, unmodified
  std::vector<std::string> overrides;  // the run's --set overrides, in order
  std::optional<std::uint64_t> scene_hash;
  std::optional<std::uint64_t> seed;
  std::optional<double> dt;               // s
  std::optional<double> duration;         // s
  std::optional<double> output_interval;  // s
};

// /templates/<k>: one clump template.
struct ResultsTemplate {
  std::string name;             // the scene's template name; "template<k>" where the file has none
  std::string material;         // material name; "" where the file has none
  std::vector<Sphere> spheres;  // centres (m) in the principal body frame, radii (m)
  double mass = std::numeric_limits<double>::quiet_NaN();    // kg; NaN where the file has none
  double volume = std::numeric_limits<double>::quiet_NaN();  // m^3; NaN where the file has none
  Vec3 principal_inertia = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());  // kg m^2; NaN: none
  // m, the potato's surface in the same body frame (surface_vertices, surface_triangles; triangles checked
  // against the vertices); empty where the file has none (a template given as spheres, an older file).
  TriangleMesh surface;
};

// /parts/<k>: one kinematic part, its mesh in its own frame.
struct ResultsPart {
  std::string name;           // the scene's part name; "part<k>" where the file has none
  std::string material;       // material name; "" where the file has none
  TriangleMesh mesh;          // vertices (m) in the part frame; triangles checked against them
  std::optional<bool> moves;  // its motion is not static; nullopt where the file does not say (older files)
};

// /sensor_zones/<k>: one world box of a metering run's sensors.
struct ResultsZone {
  std::string name;  // activity_zone, clearing_zone or bulk_density_zone; "zone<k>" where the file has none
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();  // m, world
};

// Which clump fields ResultsReader::frame reads (a bit set; the fields left out stay empty).
enum FrameFields : unsigned {
  kFrameId = 1u << 0,
  kFrameTemplateId = 1u << 1,
  kFramePosition = 1u << 2,
  kFrameOrientation = 1u << 3,
  kFrameVelocity = 1u << 4,
  kFrameAngularVelocity = 1u << 5,
  kFrameAllFields = (1u << 6) - 1,
};

// /frames/NNNNNN: the clumps of one frame, one entry per clump (n) in each field read.
struct ClumpFrame {
  double time = 0.0;                   // s
  std::vector<std::uint64_t> id;       // persistent clump ids
  std::vector<int> template_id;        // index into ResultsReader::templates()
  std::vector<Vec3> position;          // m, centre of mass
  std::vector<Quat> orientation;       // principal body frame -> world, as stored (not renormalised)
  std::vector<Vec3> velocity;          // m/s
  std::vector<Vec3> angular_velocity;  // rad/s
};

// /frames/NNNNNN/parts: the parts at one frame, one entry per part (p, the order of ResultsReader::parts()).
struct PartsFrame {
  std::vector<Vec3> position;     // m, part frame origin in the world
  std::vector<Quat> orientation;  // part frame -> world, as stored
  std::vector<Vec3> force;        // N, summed over the last step's contacts
  std::vector<Vec3> torque;       // N m about the part position
};

// /device attributes of a metering run.
struct DeviceAttributes {
  std::optional<double> chain_speed;          // m/s
  std::optional<double> forward_speed;        // m/s
  std::optional<double> spacing;              // m of chain between spoon assemblies
  std::optional<double> theoretical_spacing;  // m on the ground
  std::optional<std::uint64_t> lost;          // potatoes that left the device other than through the outlet
};

// /device/passages: one entry per passage of a spoon past the stage boundaries.
struct PassageSeries {
  bool present = false;  // the file has this group (else every column is empty)
  std::vector<int> assembly;
  std::vector<int> lap;
  std::vector<double> collect_time;      // s
  std::vector<std::array<int, 4>> held;  // seeds after stages I..IV; -1: not counted
  std::vector<int> complete;             // 1 when stage IV is final
};

// /device/deliveries: one entry per potato through the outlet plane.
struct DeliverySeries {
  bool present = false;  // the file has this group (else every column is empty)
  std::vector<std::uint64_t> id;
  std::vector<int> passage;          // -1: not seen in a carrying cell
  std::vector<double> time;          // s, at the outlet plane
  std::vector<Vec3> position;        // m, at the outlet plane
  std::vector<Vec3> velocity;        // m/s, at the outlet plane
  std::vector<double> landing_time;  // s
  std::vector<double> ground_x;      // m
};

// /device/activity: one entry per sample of the activity zone.
struct ActivitySeries {
  bool present = false;                    // the file has this group (else every column is empty)
  std::vector<double> time;                // s
  std::vector<int> count;                  // potatoes in the zone
  std::vector<double> mean_speed;          // m/s
  std::vector<double> mean_angular_speed;  // rad/s
  std::vector<double> bulk_density;        // kg/m^3 in the bulk density zone
};

// /device/clearing: one entry per sample of the clearing zone.
struct ClearingSeries {
  bool present = false;      // the file has this group (else every column is empty)
  std::vector<double> time;  // s
  std::vector<int> entries;  // potatoes entering since the previous sample
};

// /device/loads: one entry per sample; force and torque sample-major, [i * parts + p].
struct LoadSeries {
  bool present = false;              // the file has this group (else every column is empty)
  std::vector<double> time;          // s
  std::size_t parts = 0;             // parts per sample in force and torque (0 with no samples)
  std::vector<Vec3> force;           // N
  std::vector<Vec3> torque;          // N m about each part's position
  std::vector<double> drive_torque;  // N m
  std::vector<double> drive_power;   // W
};

class ResultsReader {
 public:
  // Opens `path` read-only. Throws Hdf5Error "<path>: no such file", "<path>: not a file", "<path>: not
  // an HDF5 file", "<path>: not a spudsim results file (format '...')" (a root attribute format of another
  // value), or "<path>: results layout version N; this spudsim reads up to 1".
  explicit ResultsReader(const std::string& path);

  const std::string& path() const { return path_; }
  std::uint64_t layout_version() const { return layout_version_; }  // 1 where the file has none
  ResultsHeader header() const;

  bool has_templates() const;
  std::vector<ResultsTemplate> templates() const;  // in k order (empty without /templates)
  std::vector<ResultsPart> parts() const;          // in k order (empty without /parts)
  std::vector<std::string> part_names() const;     // parts()' names, without reading the meshes
  std::vector<ResultsZone> sensor_zones() const;   // in k order (empty without /sensor_zones)

  // Frames: every group under /frames in time order (none without /frames), an incomplete last one
  // (a run killed while writing it) included.
  bool has_frames() const { return has_frames_; }
  std::size_t frame_count() const { return frame_names_.size(); }
  const std::string& frame_name(std::size_t k) const { return frame_names_.at(k); }  // "000042"
  bool frame_complete(std::size_t k) const;       // it holds `step`, which the writer writes last
  double frame_time(std::size_t k) const;         // s
  std::size_t frame_clumps(std::size_t k) const;  // n, from the dims of position (no values read)
  ClumpFrame frame(std::size_t k, unsigned fields = kFrameAllFields) const;
  std::optional<PartsFrame> frame_parts(std::size_t k) const;  // nullopt: the frame has no parts group
  // m, the chain's link joints at frame k's time, link 0 first; empty where the frame has none (not a
  // metering run, or a file written before they were kept).
  std::vector<Vec3> frame_chain_joints(std::size_t k) const;
  // Where one clump field of frame k lies in the file, "/frames/NNNNNN/position" (`field` one bit), for a
  // sidecar that points into it (results.xdmf).
  std::string frame_dataset(std::size_t k, FrameFields field) const;
  // Where part k's triangles (parts()' order) lie in the file, "/parts/3/triangles", for the same sidecar.
  std::string part_triangles_dataset(std::size_t k) const;

  // /device (metering runs).
  bool has_device() const;
  DeviceAttributes device_attributes() const;
  PassageSeries passages() const;
  DeliverySeries deliveries() const;
  ActivitySeries activity() const;
  ClearingSeries clearing() const;
  LoadSeries loads() const;  // throws unless force is a (samples x parts x 3) dataset

  // /impacts: one row per clump seen in contact, in the file's order; speed_floor NaN where the file has
  // none. Throws where a column's length differs from that of impacts.
  bool has_impacts() const;
  ImpactReport impacts() const;

 private:
  std::string path_;
  H5Id file_;
  H5Id frames_;
  bool has_frames_ = false;
  std::vector<std::string> frame_names_;
  std::uint64_t layout_version_ = 1;
};

}  // namespace spudsim
