#pragma once
// The plate angle at which a potato starts to move on a slowly tilting plate (paper Fig 6, Table 3), read
// from a results file: the first clump's position in the plate's own frame, frame by frame; the onset is
// the first frame after `settle_time` from which its speed over the plate (its displacement in the plate
// frame since the previous frame, over the frames' interval) stays above `speed_threshold` for
// `sustain_frames` frames running: a potato rocking on its resting side passes the speed for a frame or
// two and stops, one rolling away does not. A speed, not a
// distance: a body resting on a tilting plate creeps over it by r dtheta as the plate turns under it
// (0.7 mm/s for r = 20 mm at 2 degrees/s), which a distance threshold would add up to an onset, while
// rolling away accelerates at g (sin theta - mu_r cos theta) 5/7 and passes 0.01 m/s within a degree.
// The plate's tilt is the angle between its normal and the vertical. For the inclined-plane method, tan of
// the onset angle is the rolling friction coefficient it reports (a ball rolls once m g sin(theta) R
// exceeds mu_r m g cos(theta) R); a non-spherical potato's shape holds it too, which the caller separates
// by running with mu_r = 0.
#include <string>

namespace spudsim {

struct InclineSettings {
  int plate = 0;                  // part index of the plate
  double settle_time = 0.5;       // s: the potato has landed and settled by then
  double speed_threshold = 0.01;  // m/s over the plate that counts as starting to move
  int sustain_frames = 3;         // frames in a row above it
};

struct InclineOnset {
  bool moved = false;           // the potato moved before the run ended
  double angle_deg = 0.0;       // plate tilt at the onset frame (NaN if it never moved)
  double time = 0.0;            // s
  double final_tilt_deg = 0.0;  // the plate's tilt at the last frame
  double travel = 0.0;          // m, over the plate from the settle time to the onset frame (or the last)
};

// Throws std::runtime_error naming the file: missing, not a results file, no clump, no part `plate`,
// or no frame after settle_time.
InclineOnset incline_onset(const std::string& results_path, const InclineSettings& settings);

}  // namespace spudsim
