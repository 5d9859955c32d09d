#include "experiments/calibration/slide_onset.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "io/results_reader.h"

namespace spudsim {

namespace {

// The mass of template `k` (kg), from the file's templates.
double template_mass(const ResultsReader& reader, int k) {
  const std::vector<ResultsTemplate> templates = reader.templates();
  if (k < 0 || std::size_t(k) >= templates.size())
    throw std::runtime_error(reader.path() + ": template " + std::to_string(k) + " is not in /templates");
  const double mass = templates[std::size_t(k)].mass;
  if (std::isnan(mass)) throw std::runtime_error(reader.path() + ": /templates/" + std::to_string(k) + " has no mass");
  return mass;
}

}  // namespace

SlideOnset slide_onset(const std::string& results_path, const SlideSettings& settings) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  SlideOnset onset;
  onset.time = onset.friction = nan;
  try {
    const ResultsReader reader(results_path);
    if (!reader.has_frames()) throw std::runtime_error(results_path + ": no /frames");
    bool started = false;
    Vec3 start = Vec3::Zero();
    Quat start_orientation = Quat::Identity();
    bool have_before = false;
    Vec3 before = Vec3::Zero();  // the clump's centre in the last frame before the pull
    double before_time = 0.0;
    for (std::size_t k = 0; k < reader.frame_count(); ++k) {
      const ClumpFrame frame = reader.frame(k, kFrameId | kFrameTemplateId | kFramePosition | kFrameOrientation);
      const double time = frame.time;
      const std::vector<std::uint64_t>& ids = frame.id;
      const auto it = std::find(ids.begin(), ids.end(), settings.load.clump_id);
      if (it == ids.end()) continue;
      const std::size_t i = std::size_t(it - ids.begin());
      if (frame.position.size() <= i || frame.orientation.size() <= i || frame.template_id.size() <= i)
        throw std::runtime_error(results_path + ": frame " + reader.frame_name(k) + ": datasets of different lengths");
      const Vec3 position = frame.position[i];
      if (time < settings.load.from) {
        before = position;
        before_time = time;
        have_before = true;
        continue;
      }
      const Quat orientation = frame.orientation[i];
      if (!started) {
        onset.weight = template_mass(reader, frame.template_id[i]) * settings.gravity;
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
    throw std::runtime_error(e.what());  // the reader's messages name the file
  }
}

}  // namespace spudsim
