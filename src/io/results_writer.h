#pragma once
// Results files (HDF5): the scene, the templates and part meshes once, then one group per output frame.
//
// Layout (every dataset has a "units" string attribute; "-" means dimensionless):
//   /                      attributes: format "spudsim-results", format_version (below),
//                          scene_file, scene_name, scene_text (the file as read), overrides (the --set list,
//                          one per line), spudsim_version, scene_hash, dt (s), seed, duration (s),
//                          output_interval (s)
//   /templates/<k>         k = template id; attributes name, material; datasets radius (s) m,
//                          offset (s x 3) m in the principal body frame, mass kg, volume m^3,
//                          principal_inertia (3) kg m^2; and where the template has a surface (a `mesh:` or
//                          `shape:` template: the mesh it was filled from, io/template_surfaces.h)
//                          surface_vertices (v x 3) m in the same principal body frame and
//                          surface_triangles (t x 3) vertex indices [*]
//   /parts/<k>             k = part index; attributes name, material; vertices (v x 3) m in the part frame,
//                          triangles (t x 3) vertex indices, moves (int32 scalar) 1 when the part's motion
//                          is not static, else 0 [*]
//   /sensor_zones/<k>      metering runs (a `device:` section), k = 0, 1, 2: the sensors' world boxes;
//                          attribute name (activity_zone, clearing_zone, bulk_density_zone, the scene's
//                          keys, in that order), datasets lo (3) m and hi (3) m [*]
//   /frames/NNNNNN         frames numbered 000000, 000001, ... in time order; datasets time (s), step,
//                          id (n), template_id (n), position (n x 3) m, orientation (n x 4) unit quaternion
//                          w, x, y, z (principal frame -> world), velocity (n x 3) m/s,
//                          angular_velocity (n x 3) rad/s, and a group parts/ with position (p x 3) m,
//                          orientation (p x 4), force (p x 3) N and torque (p x 3) N m about the part
//                          position, both summed over the last step's contacts; metering runs also
//                          chain_joints (j x 3) m, the world positions of the chain's j link joints at the
//                          frame's time, link 0 first (device/chain_joints.h) [*]
//   /impacts               every run, at its end: the impacts each clump received (impact_results.h)
//   /device                metering runs, at their end: sensors and stage table (device_results.h)
//
// format_version (uint64) is the version of this layout, kResultsLayoutVersion (io/results_reader.h): 1 is
// the layout above. A change that a reader of the old layout would misread (a dataset renamed, moved or given
// other units or shape) raises it, and this comment says what each version changed; ResultsReader refuses a
// file of a newer version than it knows. A file without the attribute (written before it came) is version 1.
// [*] Added within version 1 (new datasets and groups only, no existing one changed: a reader of the older
// layout reads the file as before): files written before lack them, and readers treat them as optional
// (ResultsReader reads each as empty, or unknown, where it is absent). The surfaces, moves and zones are
// written by create() only: a file continued by reopen() keeps what it has.
// ResultsReader (io/results_reader.h) is the one reader of this layout: read the file through it.
// Not in this file, and no part of its layout: results.xdmf and results.xdmf.h5 beside it (io/xdmf_writer.h,
// io/xdmf_heavy_data.h), ParaView's view of a run (world sphere centres and part vertices), derived from it
// after the run and made again from it at will.
//
// Why a group per frame rather than extendible datasets: the number of particles will change during a run
// (fill, sinks), which extendible (frames x n x 3) datasets cannot hold without an offsets index; a group
// per frame is self-describing, and a run stopped part way leaves only whole frames (each frame is written,
// then the file is flushed; SIGINT/SIGTERM end a run between frames). A process killed outright (SIGKILL,
// power loss) in the middle of a frame may leave HDF5 metadata half written: the file format gives no
// guarantee there, which is one more reason checkpoints are separate files. Frames come a few per second of
// simulated time, so the per-group overhead is small.
#include <cstdint>
#include <optional>
#include <string>

#include "core/world.h"
#include "device/metering_device.h"
#include "device/metering_sensors.h"
#include "io/hdf5_handle.h"
#include "io/impact_results.h"
#include "io/scene.h"

namespace spudsim {

class ResultsWriter {
 public:
  // Creates (or truncates) `path` and writes the root attributes, templates (with their surfaces), parts
  // and, for a metering scene, its sensor zones.
  static ResultsWriter create(const std::string& path, const Scene& scene);
  // Reopens the results of an earlier run of the same scene (checked by hash) to continue it from a
  // checkpoint at `step`: frames after that step are deleted, new frames follow the kept ones.
  static ResultsWriter reopen(const std::string& path, const Scene& scene, std::uint64_t step);

  ResultsWriter(ResultsWriter&&) = default;
  ResultsWriter& operator=(ResultsWriter&&) = default;
  ~ResultsWriter() { close(); }

  // Writes the world's current state as the next frame (with the chain's joints at the world's time, for a
  // metering scene) and flushes the file (H5Fflush), so the file is readable up to this frame whatever
  // happens to the process afterwards.
  void write_frame(const World& world);
  std::size_t frames() const { return frames_; }
  // Writes (or replaces) the /device group of a metering run (device_results.h) and flushes.
  void write_device(const MeteringSensors& sensors);
  // Writes (or replaces) the /impacts group (impact_results.h) and flushes.
  void write_impacts(const ImpactReport& impacts);
  const std::string& path() const { return path_; }
  // Closes the file; later writes throw. Idempotent.
  void close();

 private:
  ResultsWriter(std::string path, H5Id file, std::size_t frames, std::optional<MeteringDevice> device);
  std::string path_;
  H5Id file_;
  H5Id frames_group_;
  std::size_t frames_ = 0;
  std::optional<MeteringDevice> device_;  // the scene's, for each frame's chain_joints
};

}  // namespace spudsim
