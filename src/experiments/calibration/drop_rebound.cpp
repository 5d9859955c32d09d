#include "experiments/calibration/drop_rebound.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "io/hdf5_handle.h"

namespace spudsim {

DropRebound drop_rebound(const std::string& results_path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(results_path, ec)) throw std::runtime_error(results_path + ": no such file");
  silence_hdf5_errors();
  if (H5Fis_hdf5(results_path.c_str()) <= 0) throw std::runtime_error(results_path + ": not an HDF5 file");
  DropRebound r;
  r.restitution = std::numeric_limits<double>::quiet_NaN();
  try {
    const H5Id file(H5Fopen(results_path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open " + results_path);
    if (!link_exists(file.get(), "frames")) throw std::runtime_error(results_path + ": no /frames");
    const H5Id frames = open_group(file.get(), "frames");
    bool started = false, falling = true;
    double release = 0.0, lowest = 0.0, previous_vz = 0.0;
    for (const std::string& name : member_names(frames.get())) {
      const H5Id frame = open_group(frames.get(), name);
      const std::vector<double> x = read_doubles(frame.get(), "position");
      const std::vector<double> v = read_doubles(frame.get(), "velocity");
      if (x.size() < 3 || v.size() < 3) throw std::runtime_error(results_path + ": frame " + name + " has no clump");
      const double z = x[2], vz = v[2];
      if (!started) {
        release = z;
        started = true;
      } else if (falling && previous_vz < 0.0 && vz >= 0.0) {   // the lowest point of the first impact
        falling = false;
        lowest = z;
        r.impact_time = read_doubles(frame.get(), "time").at(0);
      } else if (!falling && previous_vz > 0.0 && vz <= 0.0) {  // the rebound's peak
        r.rebounded = true;
        r.drop_height = release - lowest;
        r.rebound_height = z - lowest;
        r.restitution = r.drop_height > 0.0 ? std::sqrt(std::max(0.0, r.rebound_height) / r.drop_height)
                                            : std::numeric_limits<double>::quiet_NaN();
        return r;
      }
      previous_vz = vz;
    }
    if (!started) throw std::runtime_error(results_path + ": no frames");
    if (!falling) r.drop_height = release - lowest;
    return r;
  } catch (const Hdf5Error& e) {
    throw std::runtime_error(results_path + ": " + e.what());
  }
}

}  // namespace spudsim
