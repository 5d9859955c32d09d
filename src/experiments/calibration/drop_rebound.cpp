#include "experiments/calibration/drop_rebound.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "io/results_reader.h"

namespace spudsim {

DropRebound drop_rebound(const std::string& results_path) {
  DropRebound r;
  r.restitution = std::numeric_limits<double>::quiet_NaN();
  try {
    const ResultsReader reader(results_path);
    if (!reader.has_frames()) throw std::runtime_error(results_path + ": no /frames");
    bool started = false, falling = true;
    double release = 0.0, lowest = 0.0, previous_vz = 0.0;
    for (std::size_t k = 0; k < reader.frame_count(); ++k) {
      const ClumpFrame frame = reader.frame(k, kFramePosition | kFrameVelocity);
      if (frame.position.empty() || frame.velocity.empty())
        throw std::runtime_error(results_path + ": frame " + reader.frame_name(k) + " has no clump");
      const double z = frame.position[0].z(), vz = frame.velocity[0].z();
      if (!started) {
        release = z;
        started = true;
      } else if (falling && previous_vz < 0.0 && vz >= 0.0) {  // the lowest point of the first impact
        falling = false;
        lowest = z;
        r.impact_time = frame.time;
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
    throw std::runtime_error(e.what());  // the reader's messages name the file
  }
}

}  // namespace spudsim
