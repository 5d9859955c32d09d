#pragma once
// The world spheres of one saved frame of a results file (layout: io/results_writer.h): each clump's
// template spheres placed by its pose. For measurements made after a run on the particles' shapes (the
// repose angle of a heap). The file is opened read-only.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/math_types.h"

namespace spudsim {

class FrameReadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct WorldSphere {
  Vec3 centre;              // m
  double radius = 0.0;      // m
  std::uint64_t clump = 0;  // persistent clump id
};

struct FrameSpheres {
  double time = 0.0;  // s
  std::size_t clumps = 0;
  std::vector<WorldSphere> spheres;
};

// Frame `index` in time order; -1 is the last. Throws FrameReadError naming the file and what is wrong
// (missing, not HDF5, no frames, an index out of range, a template id with no /templates entry).
FrameSpheres read_frame_spheres(const std::string& results_path, int index = -1);

}  // namespace spudsim
