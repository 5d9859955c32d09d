#pragma once
// The bench's secondary measurements against the simulation (issue #6, "Input": drop spacings and zone
// velocity statistics). They take no part in the verdict, which rests on the seed counts; they say whether
// the simulated ground pattern and bed motion agree with the bench, and so whether an effect that fits the
// counts also fits them.
//
// Per run (the unit, as everywhere in the diagnosis: successive spoons and time samples are correlated):
//   zone speed              the run's mean resultant speed in the population-activity zone (m/s);
//   miss / multiple index,  ISO 7256-1 / Kachman & Smith of the run's drop spacings (device/spacing_indices.h),
//   quality of feed,        classified against the theoretical spacing x_ref of the simulated runs (the
//   precision               bench runs the same condition: same chain and forward speed).
// Bench against simulation, per quantity with at least one bench run and two simulated runs that have it:
//   two or more bench runs   Welch's t = (mean_b - mean_s) / sqrt(v_b / n_b + v_s / n_s), Welch-Satterthwaite df;
//   one bench run            t = (x_b - mean_s) / (s_s sqrt(1 + 1 / n_s)) on n_s - 1 df: is the bench run
//                            inside the simulated runs' prediction interval (assumes the bench's run-to-run
//                            spread is the simulation's);
// two-sided p, Holm over the quantities tested. A quantity with no spread in either group is not tested, said
// so. The bench's zone-velocity SD (within the run, over time) is reported, not tested: its samples are
// autocorrelated.
#include <string>
#include <vector>

#include "experiments/diagnosis/stage_data.h"

namespace spudsim {

struct MeasureComparison {
  std::string quantity;  // "zone speed (m/s)", "miss index", ...
  int bench_runs = 0, simulated_runs = 0;
  double bench_mean = 0.0, simulated_mean = 0.0, simulated_sd = 0.0;
  bool tested = false;
  std::string method;  // "Welch" or "prediction interval (one bench run)"; why not, when not tested
  double statistic = 0.0, df = 0.0, p_value = 1.0, p_holm = 1.0;
  bool significant = false;  // p_holm < alpha
};

// Every quantity the bench has in at least one run, in the order of the list above. Spacing indices need a
// theoretical spacing on at least one simulated run (read_simulated_run sets it) and a run with 2 or more
// spacings; precision, a run with 2 single spacings.
std::vector<MeasureComparison> compare_secondary_measures(const std::vector<RunCounts>& bench,
                                                          const std::vector<RunCounts>& simulated, double alpha = 0.05);

}  // namespace spudsim
