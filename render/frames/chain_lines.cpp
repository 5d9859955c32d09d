#include "render/frames/chain_lines.h"

namespace spudsim {

Polyline chain_polyline(const std::vector<Vec3>& joints, double dot_size) {
  Polyline line;
  line.points = joints;
  if (!line.points.empty()) line.points.push_back(line.points.front());  // the loop closed
  line.colours.assign(line.points.size(), kChainColour);
  line.dot_size = dot_size;
  return line;
}

}  // namespace spudsim
