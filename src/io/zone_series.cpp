#include "io/zone_series.h"

#include <fstream>
#include <iomanip>

#include "io/results_reader.h"

namespace spudsim {

std::vector<ZoneSample> zone_series(const std::string& results_path, const Vec3& lo, const Vec3& hi) {
  if (!(lo.array() < hi.array()).all()) throw ZoneError("zone: expected lo < hi in every coordinate");
  std::vector<ZoneSample> out;
  try {
    const ResultsReader reader(results_path);  // "<results>: no such file", "not an HDF5 file", ...
    if (!reader.has_frames()) throw ZoneError(results_path + ": no /frames group (not a spudsim results file)");
    for (std::size_t k = 0; k < reader.frame_count(); ++k) {
      const ClumpFrame frame = reader.frame(k, kFramePosition | kFrameVelocity | kFrameAngularVelocity);
      if (frame.velocity.size() != frame.position.size() || frame.angular_velocity.size() != frame.position.size())
        throw ZoneError(results_path + ": frame " + reader.frame_name(k) + ": datasets of different lengths");
      ZoneSample s;
      s.time = frame.time;
      for (std::size_t i = 0; i < frame.position.size(); ++i) {
        const Vec3& p = frame.position[i];
        if (!((p.array() >= lo.array()).all() && (p.array() <= hi.array()).all())) continue;
        ++s.count;
        s.mean_speed += frame.velocity[i].norm();
        s.mean_angular_speed += frame.angular_velocity[i].norm();
      }
      if (s.count > 0) {
        s.mean_speed /= s.count;
        s.mean_angular_speed /= s.count;
      }
      out.push_back(s);
    }
  } catch (const Hdf5Error& e) {
    throw ZoneError(e.what());  // the reader's messages name the file
  }
  return out;
}

void write_zone_csv(const std::string& path, const std::vector<ZoneSample>& samples) {
  std::ofstream out(path);
  out << "time_s,count,mean_speed_m_s,mean_angular_speed_rad_s\n" << std::setprecision(17);
  for (const ZoneSample& s : samples)
    out << s.time << "," << s.count << "," << s.mean_speed << "," << s.mean_angular_speed << "\n";
  if (!out) throw ZoneError(path + ": cannot write");
}

}  // namespace spudsim
