#pragma once
// `spudsim diagnose`: a gap diagnosis of bench measurements against simulations of a scene (issue #6).
// For every measured condition, the base model and every candidate effect of the library
// (effect_library.h) at each of its magnitudes are simulated with `replicates` seeds (each setting its own:
// first_seed + k x replicates + r for setting k, so the levels are independent samples, as the magnitude
// fit assumes; shared seeds would make their errors one offset), all runs in parallel
// as child `spudsim run` processes (experiments/sweep.h); each run's stage table is read
// (simulated_run.h), and the statistics answer in order (docs/diagnosis.md): is there a gap
// (global_test), where (localise_gap), which effect (rank_effects, with magnitudes and intervals), and how
// far the gap shrinks with it (the bench's D, M1 and multiple rate against the base model and against
// the best effect's simulated level nearest its estimate).
//
// With `hold_out` naming a condition, the effects' magnitudes are also fitted jointly over the other
// conditions (joint_fit.h: one magnitude for all), the best effect by the joint QAIC gain, and the gap on the
// held-out condition, which took no part in that fit, is compared before (base model) and after (the best
// effect's simulated level nearest the joint estimate), in D, M1, multiples and in the held-out condition's
// own profile deviance: the check that an effect explains the gap rather than absorbs it.
//
// A condition maps to scene overrides: chain_speed -> device.chain.speed, forward_speed ->
// device.forward_speed_ratio (forward / chain), fill_level -> fill[0].count. The lot (washed, with soil)
// is reported, not simulated: which effect soil brings is what the diagnosis asks.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "experiments/diagnosis/effect_ranking.h"
#include "experiments/diagnosis/joint_fit.h"
#include "experiments/diagnosis/measurements_file.h"
#include "experiments/diagnosis/secondary_measures.h"
#include "experiments/diagnosis/stage_localisation.h"
#include "experiments/sweep.h"

namespace spudsim {

struct DiagnosisSpec {
  std::string measured;                                   // measurements file (measurements_file.h)
  std::string scene;                                      // the device scene
  std::vector<std::string> effects;                       // library names; empty: the whole library
  std::map<std::string, std::vector<double>> magnitudes;  // per effect, > 0; absent: its defaults
  int replicates = 4;                                     // seeds per (condition, effect, magnitude), >= 2
  std::uint64_t first_seed = 1;              // of the base model; setting k starts at first_seed + k replicates
  std::vector<std::string> extra_overrides;  // for every run, e.g. simulation.duration=6 (a reduced run)
  int jobs = 0;                              // child processes at a time; 0: all cores
  std::string out_dir;
  std::string hold_out;  // a condition's name: left out of the joint fit and checked
  // A checkpoint every run continues from (a filled box: runs spend their time metering, not filling).
  // Only effects that leave the checkpoint's state alone apply (soil adhesion, friction variability), at
  // conditions of the checkpoint's chain speed and fill; replicates need simulation.restart_jitter > 0.
  std::string restart;
  EffectRankingOptions ranking;
};

// One simulated run of the plan.
struct DiagnosisJob {
  std::size_t condition = 0;  // index into Measurements::conditions
  std::string effect;         // "" for the base model
  double magnitude = 0.0;
  SweepJob job;  // overrides, seed, folder (out_dir/<condition>/<effect>=<m>/seed<N>)
};

// The plan in condition, effect, magnitude, seed order. Loads the scene once per (condition, effect,
// magnitude) with its overrides, so a bad scene, an effect the scene cannot take or a bad override throws
// (SceneError naming the file and key, std::invalid_argument naming the input) before anything runs.
std::vector<DiagnosisJob> plan_diagnosis(const DiagnosisSpec& spec, const Measurements& measured);

struct GapRow {
  std::string model;  // "base model" or "<effect> at m"
  OutletRates simulated;
  double single_gap = 0.0, missing_gap = 0.0, multiple_gap = 0.0;  // bench - simulated, fractions
};

struct ConditionDiagnosis {
  std::string name;
  std::vector<RunCounts> bench, base;
  std::vector<EffectEnsemble> candidates;
  int failed_runs = 0;                // runs that did not finish or could not be read (left out)
  int capped_counts = 0;              // simulated stage counts capped (simulated_run.h)
  std::vector<std::string> problems;  // one line per failed run
  bool analysed = false;              // enough runs for the statistics (2 base runs, 2 per effect level)
  std::string error;                  // why not
  LocalisationResult localisation;
  EffectRanking ranking;
  std::vector<GapRow> gaps;  // base model, then the best effect
  // the bench's spacings and zone velocity against the base model and the best effect's nearest simulated
  // level (secondary_measures.h; not used in the verdict); empty when the bench has neither
  std::vector<MeasureComparison> secondary_base, secondary_best;
};

struct HeldOutCheck {
  bool done = false;
  std::string error;  // why not
  std::string held_out;
  std::vector<std::string> fitted_on;  // the other analysed conditions
  std::vector<JointMagnitude> joint;   // per effect, best joint QAIC gain first
  GapRow before, after;                // on the held-out condition
  double deviance_at_zero = 0.0;       // the held-out condition's own profile deviance at m = 0
  double deviance_at_joint = 0.0;      // and at the joint estimate: lower = the effect fits it better
  bool shrinks = false;                // deviance_at_joint < deviance_at_zero
};

struct Diagnosis {
  std::vector<ConditionDiagnosis> conditions;
  HeldOutCheck held_out;  // when spec.hold_out is set
  std::size_t runs = 0, failed = 0;
  bool stopped = false;
};

// Runs the plan and analyses it.
Diagnosis run_diagnosis(const DiagnosisSpec& spec, const Measurements& measured, const SweepRunOptions& options);
// The analysis of runs already made: results[i] is plan[i]'s outcome (only kOk runs are read).
Diagnosis analyse_diagnosis(const DiagnosisSpec& spec, const Measurements& measured,
                            const std::vector<DiagnosisJob>& plan, const std::vector<JobResult>& results);

// out_dir/diagnosis.md (the report) and out_dir/diagnosis.json (the same numbers). Returns the paths.
std::vector<std::string> write_diagnosis_report(const DiagnosisSpec& spec, const Measurements& measured,
                                                const Diagnosis& d);

}  // namespace spudsim
