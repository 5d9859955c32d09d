#pragma once
// A detection zone defined after the run: the potatoes whose centre lies in a box, frame by frame, from the
// saved states of results.h5 (/frames), as EDEM's bins are set up in post-processing. Works on any results
// file, metering run or not; the file is opened read-only.
#include <stdexcept>
#include <string>
#include <vector>

#include "core/math_types.h"

namespace spudsim {

struct ZoneSample {
  double time = 0.0;                // s, of the frame
  int count = 0;                    // potatoes with their centre in the box
  double mean_speed = 0.0;          // m/s, of those (0 when none)
  double mean_angular_speed = 0.0;  // rad/s
};

class ZoneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One sample per frame, in frame order. Throws ZoneError naming the file (missing, not HDF5, no /frames)
// or the box (lo not below hi).
std::vector<ZoneSample> zone_series(const std::string& results_path, const Vec3& lo, const Vec3& hi);

// time_s,count,mean_speed_m_s,mean_angular_speed_rad_s, one row per sample. Throws ZoneError.
void write_zone_csv(const std::string& path, const std::vector<ZoneSample>& samples);

}  // namespace spudsim
