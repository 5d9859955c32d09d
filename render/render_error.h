#pragma once
// The one exception type of render/: bad input (a missing or foreign results file, a time outside the
// run, an unwritable folder, a bad --camera string) and a graphics context that cannot be made. The
// message names what failed (the file, the time and the run's range, the path), so the command prints
// it as it is.
#include <stdexcept>

namespace spudsim {

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace spudsim
