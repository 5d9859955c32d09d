#pragma once
// The runs of a device calibration: design points (design_points.h) scaled to the campaign's parameters,
// each run at every level of the paper's conditions with replicate seeds, and what each run measured.
//
// Folders, under the campaign's out folder:
//   <stage>/<point>/<level>/seed<N>/   one run: results.h5, summary.json, log.txt, and
//       job.json       the run's --set overrides and a hash of the scene file, written before it starts;
//       outcome.json   how it ended (exit status), written after.
// A campaign is resumable: a run whose folder holds job.json with the same overrides and an outcome.json
// that says it finished (or that the blow-up guard stopped it, or that the scene refused the design: both
// properties of the design, not of an interruption) is kept and not run again. A folder whose job.json
// names other overrides, or another hash of the scene file, is refused: the campaign file or the scene
// changed under a campaign already begun, and mixing the two would be silent garbage.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "experiments/calibration/design_points.h"
#include "experiments/calibration/device_campaign_file.h"
#include "experiments/sweep.h"

namespace spudsim {

struct CampaignPoint {
  std::string name;            // folder name, e.g. screen_t0_p3, explore_p12
  std::string stage;           // "screen", "explore" or "predict"
  std::vector<double> unit;    // [0, 1] per campaign parameter (as run: from the rounded values)
  std::vector<double> values;  // per campaign parameter, rounded to the 6 significant digits the override carries
};

// The parameters' values for a unit point, rounded as they are written into the overrides (so the fit sees
// what ran). Throws std::invalid_argument for a point of the wrong size or outside [0, 1].
CampaignPoint make_point(const DeviceCampaign& c, const std::string& stage, const std::string& name,
                         const DesignPoint& unit);
// The unit coordinate of each parameter's base value.
DesignPoint base_point(const DeviceCampaign& c);

// Loads the scene at the parameters' base values with each level's overrides, so that a wrong key or value
// in the campaign is refused (a SceneError naming it) before any run, rather than ruling every design out.
void validate_campaign(const DeviceCampaign& c);

// The Morris trajectories of the campaign (every parameter), named screen_t<T>_p<K>.
std::vector<CampaignPoint> screening_points(const DeviceCampaign& c);
// The scene at its base values (explore_base), then the first design.points of the scrambled Halton
// sequence over the parameters `varied` (indices), the others at their base values, named explore_p<K>:
// raising design.points keeps explore_p0... as they were.
std::vector<CampaignPoint> exploration_points(const DeviceCampaign& c, const std::vector<int>& varied);

struct CampaignJob {
  SweepJob job;
  std::size_t point = 0;   // index into the points planned
  std::size_t level = 0;   // index into c.levels
  std::string scene_hash;  // of the scene file's bytes, recorded in job.json
  bool reused = false;     // a finished run was found in its folder
  JobResult reused_result;
};

// Every (point, level in `levels`, replicate) as a job, with resumption as above. Throws
// std::runtime_error naming the folder whose job.json differs (its overrides or its scene's hash).
std::vector<CampaignJob> plan_campaign(const DeviceCampaign& c, const std::vector<CampaignPoint>& points,
                                       const std::vector<std::size_t>& levels, const std::string& out_dir);

// Writes job.json of each job that will run (before it runs).
void write_job_records(const std::vector<CampaignJob>& jobs);
// Writes outcome.json after a run.
void write_outcome(const SweepJob& job, const JobResult& result);

// What the runs of one point at one level measured.
struct LevelResponse {
  int runs = 0;                            // runs that finished with a summary
  int stopped = 0;                         // runs the blow-up guard stopped (exit 3) or the scene refused (exit 2)
  int failed = 0;                          // runs that failed otherwise or did not run
  std::map<std::string, double> mean;      // target -> mean over the runs (in the level's units)
  std::map<std::string, double> mean_var;  // target -> variance of that mean (replicate sd^2 / runs; 0 for 1 run)
  double spoon_sd = 0.0;                   // per-spoon sd of the picks, pooled over the runs' passages
  int strays = 0;                          // summed over the runs
  double max_impact = 0.0;                 // J, largest over the runs
};

struct PointResponse {
  CampaignPoint point;
  std::vector<LevelResponse> levels;  // per c.levels (runs = 0 where not planned)
  bool feasible = true;
  std::string infeasible;  // why not: the first run that broke a rule
};

// Reads each finished run (summary.json, and results.h5 for the picks' spread) and applies the
// feasibility rules: a point whose runs the guard stopped or the scene refused, or with a stray or an
// impact above the limit, is infeasible. A run that failed for another reason leaves the point's level short, not infeasible.
std::vector<PointResponse> gather_campaign(const DeviceCampaign& c, const std::vector<CampaignPoint>& points,
                                           const std::vector<CampaignJob>& jobs, const std::vector<JobResult>& results);

}  // namespace spudsim
