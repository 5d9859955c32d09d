#pragma once
// The indices a metering experiment reports (paper Eqs 20-21, after GB/T 6242-2006) and their
// uncertainty. The input of one run is the number of seeds each spoon passage delivered, in passage order:
// 0 = a miss, 1 = a single (qualified), >= 2 = a multiple.
//
// Which interval to quote:
//  - Replicate runs (the default): successive spoons of one run are correlated (one spoon's overfill
//    leaves the next one short), so the unit of replication is the run. summarize_runs() gives the mean
//    of each run's rate and a Student-t interval over runs. With one run it is absent, never invented.
//  - One long run: block_bootstrap_interval(), a moving-block bootstrap whose blocks keep the correlation
//    of neighbouring spoons (block length well above the correlation length, e.g. a chain revolution).
//  - The pooled Wilson interval treats every spoon as an independent trial; it is given for comparison
//    only and is too narrow when spoons are positively correlated.
// All rates are in percent (0-100). Intervals are not clipped to [0, 100]; a t interval may leave it.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace spudsim {

struct SpoonCounts {
  int spoons = 0;     // n: spoon passages in the run
  int singles = 0;    // n1: passages with exactly one seed
  int misses = 0;     // n2: passages with no seed
  int multiples = 0;  // passages with two or more seeds
};

struct RunRates {
  SpoonCounts counts;
  double single_rate = 0.0;    // D = n1 / n x 100, %      (paper Eq 20, qualified single-seed rate)
  double missing_rate = 0.0;   // M1 = n2 / n x 100, %     (paper Eq 21)
  double multiple_rate = 0.0;  // 100 - D - M1, %
};

// Throws std::invalid_argument for an empty run or a negative seed count (naming the passage).
RunRates run_rates(const std::vector<int>& seeds_per_spoon);

struct Interval {
  double lower = 0.0;  // %
  double upper = 0.0;  // %
};

// One rate over replicate runs: each run's rate counts once, whatever its length.
struct RateOverRuns {
  double mean = 0.0;  // mean over runs of the run's rate, %
  double sd = 0.0;    // sample standard deviation over runs (n - 1), %; NaN with one run
  // mean -/+ t_(1-alpha/2, runs-1) sd / sqrt(runs); absent with one run.
  std::optional<Interval> replicate_interval;
  double pooled_rate = 0.0;  // all spoons of all runs pooled: sum of counts / sum of spoons x 100, %
  // Wilson score interval on the pooled counts, ASSUMING INDEPENDENT SPOONS (see the top of this file):
  //   (p + z^2/2n -/+ z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n),  z = Phi^-1(1 - alpha/2), n = all spoons
  Interval pooled_wilson_independent_spoons;
};

struct ReplicateSummary {
  int runs = 0;
  SpoonCounts pooled;  // counts summed over runs
  double confidence = 0.95;
  RateOverRuns single;    // D
  RateOverRuns missing;   // M1
  RateOverRuns multiple;  // 100 - D - M1
  std::vector<RunRates> per_run;
  bool replicate_interval_defined = false;  // false with one run
  std::string note;                         // why the replicate interval is absent, when it is
};

// runs: one seeds-per-spoon sequence per replicate run (at least one). confidence in (0, 1).
// Throws std::invalid_argument for no runs, an empty run, a negative count or a bad confidence.
ReplicateSummary summarize_runs(const std::vector<std::vector<int>>& runs, double confidence = 0.95);

struct BlockBootstrapOptions {
  int block_length = 12;     // spoon passages per block, 1 <= block_length <= run length
  int resamples = 2000;      // bootstrap replicates, >= 1
  double confidence = 0.95;  // in (0, 1)
  std::uint64_t seed = 1;    // std::mt19937_64 seed: the same seed gives the same intervals
};

struct BlockBootstrapResult {
  RunRates estimate;  // the rates of the run itself
  Interval single;    // percentile intervals of D, M1 and multiple rate, %
  Interval missing;
  Interval multiple;
  int block_length = 0;
  int resamples = 0;
  double confidence = 0.0;
  std::uint64_t seed = 0;
};

// Moving-block bootstrap (Kunsch 1989) of one run of n passages. Each replicate is built from
// ceil(n / L) blocks of L consecutive passages, their starts drawn uniformly from 0 .. n - L, joined and
// cut to n passages; its rates are computed as run_rates() does. The interval is the percentile interval:
// the alpha/2 and 1 - alpha/2 quantiles of the replicates (linear interpolation between order statistics,
// position q (B - 1) in the sorted replicates). The block starts are drawn from the raw std::mt19937_64
// output by rejection (not std::uniform_int_distribution, whose algorithm varies between standard
// libraries), so a seed gives the same interval everywhere.
// Throws std::invalid_argument for an empty run, a negative count or an option out of range.
BlockBootstrapResult block_bootstrap_interval(const std::vector<int>& seeds_per_spoon,
                                              const BlockBootstrapOptions& options = {});

}  // namespace spudsim
