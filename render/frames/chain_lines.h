#pragma once
// The roller chain, which the results file does not hold (only the spoons riding on it are parts): the
// polygon of its link joints at a frame's time, from the device rebuilt from the run's scene, as a dark
// closed polyline with a dot at every joint. A joint of link j sits at chain coordinate
// j p + coordinate(t) on the path (metering_device.cpp puts assembly k's rear joint at link
// first_link + k every_links), so each link is the chord between two joints, on the sprockets as well:
// the link_polygon path model's chain. (With smooth_arc the spoons ride the path itself; the joints are
// still where the chain's rollers are.)
#include <vector>

#include "device/metering_device.h"
#include "render/frames/scene_drawer.h"

namespace spudsim {

// Darker than the parts' edges (edge_colour), so the chain reads over the chain racks that run beside it.
constexpr Rgb kChainColour{0.08, 0.08, 0.10};

// World positions of the chain's `links` joints at time t (s), in link order.
std::vector<Vec3> chain_joints(const MeteringDevice& device, double t);

// The chain at time t as one closed polyline in kChainColour, its joints dotted (dot_size pixels).
Polyline chain_polyline(const MeteringDevice& device, double t, double dot_size);

}  // namespace spudsim
