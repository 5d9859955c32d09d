#pragma once
// The force at which a potato pulled over a plate starts to move (paper Fig 4, Eq 17, Table 1), read from
// a results file. The bench's pull grows as water runs into a bucket; the scene's `loads:` entry
// (core/external_load.h) grows the same way. The onset is the first frame at which the clump's centre has
// moved `displacement_threshold` along the pull since the pull began (the bench's photoelectric sensor
// sits about 1 mm ahead of the potato), and the static friction Eq 17 reports is mu = F / G with F the
// pull at that frame and G = m g the potato's weight.
//
// A pull can also tip or roll a potato instead of sliding it (a ball pulled at its centre rolls once
// F > mu_r G, whatever its sliding friction), so the rotation theta between the pull's start and the
// onset is reported beside the force, and `rolled` is set when rolling about the contact explains more
// than `rolled_share` of the travel: theta h > rolled_share x travel, h the centre of mass's height above
// the plate at the pull's start (pure rolling gives travel = theta h, pure sliding theta = 0). Such a run
// measures the rolling or tipping resistance, not the static friction, and the calibration leaves it
// out of the SF it reports. So is a run whose potato was still moving when the pull began (`at_rest`
// false): a potato on a plate of low rolling friction can rock for seconds after it is dropped.
#include <string>

#include "core/external_load.h"

namespace spudsim {

struct SlideSettings {
  ExternalLoad load;                      // the scene's pull (the first entry of its loads:)
  double gravity = 9.81;                  // m/s^2, |g|
  double displacement_threshold = 0.001;  // m along the pull
  double plate_z = 0.0;                   // m, the plate's height
  double rolled_share = 0.5;              // share of the travel explained by rotation that marks rolling
  double rest_speed = 0.005;              // m/s: a potato faster than this when the pull begins is not at rest
};

struct SlideOnset {
  bool moved = false;         // the threshold was passed before the run ended
  double time = 0.0;          // s, the onset frame's (NaN if it never moved)
  double force = 0.0;         // N, the pull then
  double weight = 0.0;        // N, m g
  double friction = 0.0;      // force / weight: Eq 17 (NaN if it never moved)
  double rotation_deg = 0.0;  // body rotation from the pull's start to the onset (or the last frame)
  double lever = 0.0;         // m, h: the centre of mass above the plate at the pull's start
  bool rolled = false;        // rotation explains more than rolled_share of the travel
  double start_speed = 0.0;   // m/s, of the centre between the last frame before the pull and the first
  bool at_rest = true;        // start_speed <= rest_speed: otherwise the run measures no friction
};

// Throws std::runtime_error naming the file: missing, not a results file, no frame with the loaded
// clump at or after the pull's start.
SlideOnset slide_onset(const std::string& results_path, const SlideSettings& settings);

}  // namespace spudsim
