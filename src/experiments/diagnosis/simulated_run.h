#pragma once
// A simulated run as the diagnosis sees it: the stage table of a metering run's results file
// (/device/passages: held (n x 4), complete), its complete passages in order, every stage observed.
// A simulated spoon can gain a seed after collecting (one falling from the spoon ahead: the paper's
// "reseeding"), which the diagnosis' kernels (keep or lose, from stage II on) do not allow and a bench
// camera would see as a seed arriving: such a count is capped at the previous stage's and counted in
// `capped`, so the caller can say how often it happened.
// Also, where the file has them: the drop spacings on the ground (/device/deliveries/ground_x sorted, then
// differenced), the theoretical spacing (/device attribute) and the zone velocity (/device/activity: mean
// and SD of mean_speed over the samples with potatoes in the zone from kZoneSettledTime on).
#include <string>

#include "experiments/diagnosis/stage_data.h"

namespace spudsim {

// Throws std::runtime_error naming the file: missing, not HDF5, no /device group (not a metering run), or a
// negative count.
// s: activity samples before it are left out of the zone velocity (the box is filled within 1 s, as the
// summary's bulk density assumes).
constexpr double kZoneSettledTime = 1.0;

struct SimulatedRun {
  RunCounts run;
  int capped = 0;  // stage counts lowered to the previous stage's
};
SimulatedRun read_simulated_run(const std::string& results_path);

}  // namespace spudsim
