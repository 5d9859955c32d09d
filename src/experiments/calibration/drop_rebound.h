#pragma once
// The drop test (paper Fig 5, Eq 18): a potato released from rest over a plate; from the first clump's
// centre-of-mass height in the saved frames, the fall H (release to the lowest point of the first impact)
// and the rebound h (that lowest point to the next peak), and e = sqrt(h / H). The lowest point and the
// peak are the frames where the vertical velocity changes sign, so save frames often (1 ms: the centre
// then moves at most a few mm between them, a few tenths of a per cent of a 600 mm fall).
#include <string>

namespace spudsim {

struct DropRebound {
  bool rebounded = false;       // a first impact and a rebound peak were found
  double drop_height = 0.0;     // m, H
  double rebound_height = 0.0;  // m, h
  double restitution = 0.0;     // sqrt(h / H); NaN when it did not rebound
  double impact_time = 0.0;     // s, of the lowest point
};

// Throws std::runtime_error naming the file: missing, not a results file, or no clump.
DropRebound drop_rebound(const std::string& results_path);

}  // namespace spudsim
