#include "render/frames/frame_selection.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "render/render_error.h"

namespace spudsim {

std::vector<double> fig9_times() { return {1.0, 3.0, 6.0, 9.0, 12.0, 15.0}; }

std::vector<FrameChoice> choose_frames(const std::vector<double>& times, double interval,
                                       const std::vector<double>& requested) {
  std::vector<FrameChoice> out;
  if (times.empty()) throw RenderError("no frames to choose from");
  if (requested.empty()) {
    for (std::size_t i = 0; i < times.size(); ++i) out.push_back({times[i], i, times[i], false});
    return out;
  }
  const double half = 0.5 * interval;
  for (const double t : requested) {
    if (!std::isfinite(t) || t < times.front() - half || t > times.back() + half) {
      std::ostringstream m;
      m << "t = " << t << " s is outside the run: its frames span " << times.front() << " to " << times.back() << " s";
      throw RenderError(m.str());
    }
    // Nearest frame; on a tie the earlier one.
    const auto after = std::lower_bound(times.begin(), times.end(), t);
    std::size_t i = std::size_t(after - times.begin());
    if (i == times.size() || (i > 0 && t - times[i - 1] <= times[i] - t)) --i;
    out.push_back({t, i, times[i], std::abs(times[i] - t) > half});
  }
  return out;
}

}  // namespace spudsim
