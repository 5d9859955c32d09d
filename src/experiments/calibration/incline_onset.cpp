#include "experiments/calibration/incline_onset.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "core/math_types.h"
#include "io/hdf5_handle.h"

namespace spudsim {

InclineOnset incline_onset(const std::string& results_path, const InclineSettings& settings) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(results_path, ec)) throw std::runtime_error(results_path + ": no such file");
  silence_hdf5_errors();
  if (H5Fis_hdf5(results_path.c_str()) <= 0) throw std::runtime_error(results_path + ": not an HDF5 file");
  InclineOnset onset;
  onset.angle_deg = std::numeric_limits<double>::quiet_NaN();
  try {
    const H5Id file(H5Fopen(results_path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open " + results_path);
    if (!link_exists(file.get(), "frames")) throw std::runtime_error(results_path + ": no /frames");
    const H5Id frames = open_group(file.get(), "frames");
    bool have_reference = false;
    Vec3 reference = Vec3::Zero(), previous = Vec3::Zero();
    double previous_time = 0.0;
    int above = 0;                     // frames in a row above the speed threshold
    double first_tilt = 0.0, first_time = 0.0;
    for (const std::string& name : member_names(frames.get())) {
      const H5Id frame = open_group(frames.get(), name);
      const double time = read_doubles(frame.get(), "time").at(0);
      const std::vector<double> x = read_doubles(frame.get(), "position");
      if (x.size() < 3) throw std::runtime_error(results_path + ": frame " + name + " has no clump");
      const H5Id parts = open_group(frame.get(), "parts");
      const std::vector<double> px = read_doubles(parts.get(), "position");
      const std::vector<double> pq = read_doubles(parts.get(), "orientation");
      const std::size_t k = std::size_t(settings.plate);
      if (settings.plate < 0 || pq.size() < 4 * (k + 1))
        throw std::runtime_error(results_path + ": no part " + std::to_string(settings.plate) + " in frame " + name);
      const Quat q(pq[4 * k], pq[4 * k + 1], pq[4 * k + 2], pq[4 * k + 3]);
      const Vec3 origin(px[3 * k], px[3 * k + 1], px[3 * k + 2]);
      const Vec3 local = q.conjugate() * (Vec3(x[0], x[1], x[2]) - origin);   // in the plate's frame
      const double tilt = std::acos(std::clamp((q * Vec3::UnitZ()).z(), -1.0, 1.0)) * 180.0 / M_PI;
      onset.final_tilt_deg = tilt;
      if (time < settings.settle_time) continue;
      if (!have_reference) {
        reference = previous = local;
        previous_time = time;
        have_reference = true;
        continue;
      }
      onset.travel = (local - reference).norm();
      const double speed = (local - previous).norm() / std::max(time - previous_time, 1e-12);
      previous = local;
      previous_time = time;
      if (speed <= settings.speed_threshold) {
        above = 0;
        continue;
      }
      if (above++ == 0) {
        first_tilt = tilt;
        first_time = time;
      }
      if (above >= std::max(1, settings.sustain_frames)) {
        onset.moved = true;
        onset.angle_deg = first_tilt;
        onset.time = first_time;
        return onset;
      }
    }
    if (!have_reference)
      throw std::runtime_error(results_path + ": no frame after the settle time " + std::to_string(settings.settle_time) + " s");
    return onset;
  } catch (const Hdf5Error& e) {
    throw std::runtime_error(results_path + ": " + e.what());
  }
}

}  // namespace spudsim
