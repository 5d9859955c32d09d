#pragma once
// The roller chain's link joints at a time: where its rollers are. The results file keeps them per frame
// (/frames/NNNNNN/chain_joints, io/results_writer.h), so a picture draws the chain from the file alone.
// A joint of link j sits at chain coordinate j p + coordinate(t) on the path (metering_device.cpp puts
// assembly k's rear joint at link first_link + k every_links), so each link is the chord between two
// joints, on the sprockets as well: the link_polygon path model's chain. (With smooth_arc the spoons ride
// the path itself; the joints are still where the chain's rollers are.)
#include <vector>

#include "core/math_types.h"
#include "device/metering_device.h"

namespace spudsim {

// World positions (m) of the chain's `links` joints at time t (s), in link order, from link 0.
std::vector<Vec3> chain_joints(const MeteringDevice& device, double t);

}  // namespace spudsim
