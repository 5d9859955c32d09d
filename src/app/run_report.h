#pragma once
// What `spudsim run` prints before stepping: the time step against the Rayleigh time, and every part's
// mesh as read (bounding boxes in metres), so a wrong unit or a misplaced part shows before a long run.
#include <ostream>

#include "io/scene.h"

namespace spudsim {

void print_scene_report(std::ostream& out, const Scene& scene);

}  // namespace spudsim
