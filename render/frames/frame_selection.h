#pragma once
// Which saved frame stands for each requested time. A run saves a frame every output interval, so a
// requested time takes the nearest frame; the choice says when that frame is more than half an interval
// away (a gap in the file, e.g. a run restarted from an older checkpoint), so a figure never silently
// shows another moment than asked.
#include <cstddef>
#include <vector>

namespace spudsim {

struct FrameChoice {
  double requested = 0.0;  // s, as asked
  std::size_t index = 0;   // into the frame times
  double time = 0.0;       // s, of that frame
  bool far = false;        // |time - requested| > interval / 2
};

// The paper's Fig 9: the device at 1, 3, 6, 9, 12 and 15 s.
std::vector<double> fig9_times();

// One choice per requested time, in the order asked; `requested` empty: every frame. `times` are the
// frame times in increasing order (non-empty); `interval` (s) the output interval. A time before the
// first frame or after the last by more than half an interval is outside the run: RenderError naming the
// time and the run's range ("t = 20 s is outside the run: its frames span 0 to 15 s").
std::vector<FrameChoice> choose_frames(const std::vector<double>& times, double interval,
                                       const std::vector<double>& requested);

}  // namespace spudsim
