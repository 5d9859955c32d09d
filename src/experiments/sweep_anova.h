#pragma once
// ANOVA of the potatoes' activity in the seed box across the levels of a sweep (the paper's Table 6): does
// the swept parameter change the mean resultant velocity and angular velocity in the activity zone?
//
// Input: each finished (kOk) job's results.h5 /device/activity/{time, count, mean_speed,
// mean_angular_speed}; a sample is kept when time >= start_time and count > 0 (the zone was not empty).
// Two analyses per quantity, levels = the sweep's values in sweep order:
//   pooled     as the paper did: every kept time sample of every run of a level is one observation. The
//              samples of one run are autocorrelated (the bed moves slowly against the sampling interval),
//              so they are not independent: F grows with the sampling rate and the p-value is not a valid
//              test. Reported for comparison with the paper only.
//   replicate  each run's time-mean is one observation, the runs (seeds) are the experimental units; needs
//              >= 2 runs with samples at every level. This is the test to believe; eta^2 = SS_between / SS_total.
// A level whose runs all failed (or gave no samples) is left out, with a note. Jobs whose results have no
// /device group (not a metering scene) leave nothing to analyse; that is reported, not thrown.
//
// Output: out_dir/anova.md (Markdown: per-level means and SDs and a Table 6 layout per quantity and
// analysis, and the notes) and out_dir/anova.json (the same numbers; NaN and infinity become null).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "experiments/anova.h"
#include "experiments/sweep.h"

namespace spudsim {

struct SweepAnovaOptions {
  double start_time = 1.0;  // s: samples before it are dropped (the paper's box fills in the first second)
  double alpha = 0.05;      // significance level of F crit
};

// The kept activity samples of one results file.
struct ZoneActivity {
  bool has_device = false;            // the file has a /device group; false: nothing else is filled
  std::size_t samples_in_file = 0;    // samples in /device/activity before filtering
  std::vector<double> speed;          // m/s, mean resultant velocity of the zone's potatoes, kept samples
  std::vector<double> angular_speed;  // rad/s, the same for the angular velocity
};

// Reads results_path (read-only). Throws Hdf5Error (naming the file and what failed) when the file cannot be
// opened or /device/activity is missing or its datasets differ in length.
ZoneActivity read_zone_activity(const std::string& results_path, double start_time);

// One level's observations summarised: n observations, their mean and sample SD (n - 1; NaN for n = 1).
struct LevelStats {
  std::string value;  // the parameter value, as typed
  std::size_t runs = 0;
  std::size_t n = 0;
  double mean = 0.0, sd = 0.0;
};

struct AnalysisResult {
  std::vector<LevelStats> levels;    // the levels analysed, sweep order
  std::optional<OneWayAnova> anova;  // absent when it is not possible; `note` says why
  std::string note;
};

struct QuantityAnova {
  std::string name;                   // "velocity" or "angular velocity"
  std::string units;                  // "m/s" or "rad/s"
  double lag1_autocorrelation = 0.0;  // mean over runs of the lag-1 autocorrelation of the kept samples; NaN if none
  AnalysisResult pooled;              // time samples as observations (the paper's way)
  AnalysisResult replicate;           // run means as observations
};

struct RunSummary {
  std::string value;
  std::uint64_t seed = 0;
  std::string results_path;
  std::size_t samples = 0;          // kept samples
  double mean_speed = 0.0;          // m/s, time-mean of the kept samples (NaN with none)
  double mean_angular_speed = 0.0;  // rad/s
};

struct SweepAnovaReport {
  std::string parameter;  // the swept key path
  SweepAnovaOptions options;
  std::vector<std::string> values;          // every value of the sweep, in order
  std::vector<std::string> skipped_values;  // values left out (no run gave samples)
  std::vector<RunSummary> runs;             // the runs that gave samples
  bool nothing_to_analyse = false;          // no finished run has a /device group
  std::vector<std::string> notes;           // skipped runs and levels, why an analysis is missing
  QuantityAnova velocity, angular_velocity;
};

// The analysis of the records' results (each kOk record's out_dir/results.h5). Never throws for bad or
// missing results: each such run is left out with a note. Throws std::invalid_argument for
// options.start_time not finite or alpha outside (0, 1).
SweepAnovaReport analyse_sweep_activity(const std::vector<SweepRecord>& records, const SweepAnovaOptions& options = {});

void write_anova_markdown(const std::string& path, const SweepAnovaReport& report);  // throws std::runtime_error
void write_anova_json(const std::string& path, const SweepAnovaReport& report);      // if it cannot write

struct AnovaReportPaths {
  std::string markdown, json;  // out_dir/anova.md, out_dir/anova.json
};
AnovaReportPaths anova_report_paths(const std::string& out_dir);

// analyse_sweep_activity and both files in spec.out_dir; returns their paths. Called by run_sweep.
AnovaReportPaths write_sweep_anova(const SweepSpec& spec, const std::vector<SweepRecord>& records,
                                   const SweepAnovaOptions& options = {});

}  // namespace spudsim
