#include "experiments/calibration/slide_onset.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "io/hdf5_handle.h"

namespace spudsim {

namespace {

// The mass of template `k` (kg), from /templates/<k>/mass.
double template_mass(hid_t file, std::uint64_t k) {
  const H5Id templates = open_group(file, "templates");
  const H5Id t = open_group(templates.get(), std::to_string(k));
  return read_doubles(t.get(), "mass").at(0);
}

}  // namespace

SlideOnset slide_onset(const std::string& results_path, const SlideSettings& settings) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(results_path, ec)) throw std::runtime_error(results_path + ": no such file");
  silence_hdf5_errors();
  if (H5Fis_hdf5(results_path.c_str()) <= 0) throw std::runtime_error(results_path + ": not an HDF5 file");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  SlideOnset onset;
  onset.time = onset.friction = nan;
  try {
    const H5Id file(H5Fopen(results_path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open " + results_path);
    if (!link_exists(file.get(), "frames")) throw std::runtime_error(results_path + ": no /frames");
    const H5Id frames = open_group(file.get(), "frames");
    bool started = false;
    Vec3 start = Vec3::Zero();
    Quat start_orientation = Quat::Identity();
    bool have_before = false;
    Vec3 before = Vec3::Zero();     // the clump's centre in the last frame before the pull
    double before_time = 0.0;
    for (const std::string& name : member_names(frames.get())) {
      const H5Id frame = open_group(frames.get(), name);
      const double time = read_doubles(frame.get(), "time").at(0);
      const std::vector<std::uint64_t> ids = read_uint64s(frame.get(), "id");
      const auto it = std::find(ids.begin(), ids.end(), settings.load.clump_id);
      if (it == ids.end()) continue;
      const std::size_t i = std::size_t(it - ids.begin());
      const std::vector<double> x = read_doubles(frame.get(), "position");
      const Vec3 position(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
      if (time < settings.load.from) {
        before = position;
        before_time = time;
        have_before = true;
        continue;
      }
      const std::vector<double> q = read_doubles(frame.get(), "orientation");
      const Quat orientation(q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]);
      if (!started) {
        const std::vector<std::uint64_t> template_ids = read_uint64s(frame.get(), "template_id");
        onset.weight = template_mass(file.get(), template_ids.at(i)) * settings.gravity;
        start = position;
        onset.lever = position.z() - settings.plate_z;
        if (have_before && time > before_time) onset.start_speed = (position - before).norm() / (time - before_time);
        onset.at_rest = onset.start_speed <= settings.rest_speed;
        start_orientation = orientation;
        started = true;
      }
      onset.rotation_deg = start_orientation.angularDistance(orientation) * 180.0 / M_PI;
      const double travel = (position - start).dot(settings.load.direction);
      if (travel >= settings.displacement_threshold) {
        onset.moved = true;
        onset.time = time;
        onset.force = settings.load.magnitude_at(time);
        onset.friction = onset.force / onset.weight;
        onset.rolled = onset.rotation_deg * M_PI / 180.0 * onset.lever > settings.rolled_share * travel;
        return onset;
      }
    }
    if (!started)
      throw std::runtime_error(results_path + ": no frame holds clump " + std::to_string(settings.load.clump_id) +
                               " at or after the pull's start (" + std::to_string(settings.load.from) + " s)");
    return onset;
  } catch (const Hdf5Error& e) {
    throw std::runtime_error(results_path + ": " + e.what());
  }
}

}  // namespace spudsim
