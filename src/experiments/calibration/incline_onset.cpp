#include "experiments/calibration/incline_onset.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/math_types.h"
#include "io/results_reader.h"

namespace spudsim {

InclineOnset incline_onset(const std::string& results_path, const InclineSettings& settings) {
  InclineOnset onset;
  onset.angle_deg = std::numeric_limits<double>::quiet_NaN();
  try {
    const ResultsReader reader(results_path);
    if (!reader.has_frames()) throw std::runtime_error(results_path + ": no /frames");
    bool have_reference = false;
    Vec3 reference = Vec3::Zero(), previous = Vec3::Zero();
    double previous_time = 0.0;
    int above = 0;  // frames in a row above the speed threshold
    double first_tilt = 0.0, first_time = 0.0;
    for (std::size_t f = 0; f < reader.frame_count(); ++f) {
      const std::string& name = reader.frame_name(f);
      const ClumpFrame frame = reader.frame(f, kFramePosition);
      const double time = frame.time;
      if (frame.position.empty()) throw std::runtime_error(results_path + ": frame " + name + " has no clump");
      const std::optional<PartsFrame> parts = reader.frame_parts(f);
      const std::size_t k = std::size_t(settings.plate);
      if (settings.plate < 0 || !parts || parts->orientation.size() <= k || parts->position.size() <= k)
        throw std::runtime_error(results_path + ": no part " + std::to_string(settings.plate) + " in frame " + name);
      const Quat& q = parts->orientation[k];
      const Vec3& origin = parts->position[k];
      const Vec3 local = q.conjugate() * (frame.position[0] - origin);  // in the plate's frame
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
      throw std::runtime_error(results_path + ": no frame after the settle time " +
                               std::to_string(settings.settle_time) + " s");
    return onset;
  } catch (const Hdf5Error& e) {
    throw std::runtime_error(e.what());  // the reader's messages name the file
  }
}

}  // namespace spudsim
