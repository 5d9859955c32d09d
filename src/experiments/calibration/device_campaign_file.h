#pragma once
// The campaign file of a device calibration (`spudsim calibrate device`, issue #17 item 4): which scene,
// which of its free dimensions over which ranges, at which of the paper's conditions, against which of its
// counts. Every key:
//
//   scene: ../candidate_hopper.yaml   # required; relative to this file
//   set: [simulation.duration=20]     # optional, --set overrides of every run
//   replicates: 2                     # runs per design point and level (seeds first_seed, +1, ...), >= 1
//   first_seed: 1
//   parameters:                       # required, >= 1; the dimensions calibrated
//     - key: device.layout.end_plate_lip   # a --set key path
//       low: 0.02                     # the range the paper's text and figures allow (required, low < high)
//       high: 0.07
//       base: 0.03                    # the scene's value: where it stays when a design does not vary it
//       why: "..."                    # where the range comes from (required: no range without a reason)
//       integer: false                # true: values are rounded to whole numbers (teeth, counts)
//   levels:                           # required, >= 1; the paper's conditions
//     - name: rf_0.01                 # unique, a folder name ([A-Za-z0-9_.-])
//       set: ["interactions[0].rolling_friction=0.01"]   # quoted: YAML reads [ ] as a list
//       spoons: 32                    # spoons in the paper's series at this level (its sampling noise)
//       targets: {picks: 2.47, missing_after_collecting: 1, missing_after_clearing: 1}
//       held_out: false               # true: not fitted, only predicted (the paper's SF sweep)
//   feasibility: {max_impact_j: 5.0, max_strays: 0}   # a design breaking either in any run is infeasible
//   design: {screening_trajectories: 2, screening_grid: 4, points: 24, keep: 6, seed: 1, predict_replicates: 5}
//   history_matching: {cutoff: 3.0, samples: 20000, discrepancy: {picks: 0.1}}
//
// Targets and the sensor each is read from are frozen in device_targets.h. Errors are SceneErrors naming
// the file, the line and the key.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace spudsim {

struct CampaignParameter {
  std::string key;
  double low = 0.0, high = 0.0, base = 0.0;
  std::string why;
  bool integer = false;  // rounded to whole numbers when a design is made
};

struct CampaignLevel {
  std::string name;
  std::vector<std::string> overrides;
  int spoons = 32;
  std::map<std::string, double> targets;  // target name (device_targets.h) -> the paper's value
  bool held_out = false;
};

struct CampaignDesign {
  int screening_trajectories = 2;  // Morris trajectories (each of parameters + 1 points)
  int screening_grid = 4;          // Morris levels per parameter (even)
  int points = 24;                 // the space-filling design's points (raise it to extend a campaign)
  int keep = 6;                    // parameters the space-filling design varies: the most influential
  int predict_replicates = 0;      // seeds of the chosen geometry at each level (0: replicates)
  std::uint64_t seed = 1;          // the designs' draws
};

struct CampaignHistoryMatching {
  double cutoff = 3.0;                        // implausibility above which a design is ruled out (Pukelsheim's 3 sigma)
  int samples = 20000;                        // designs drawn to map the region not ruled out
  std::map<std::string, double> discrepancy;  // target -> model discrepancy sd, in the target's units
};

struct DeviceCampaign {
  std::string file;   // as given
  std::string scene;  // resolved against the campaign file's folder
  std::vector<std::string> overrides;
  int replicates = 2;
  std::uint64_t first_seed = 1;
  std::vector<CampaignParameter> parameters;
  std::vector<CampaignLevel> levels;
  double max_impact_j = 5.0;
  int max_strays = 0;
  CampaignDesign design;
  CampaignHistoryMatching matching;
};

// Throws SceneError (also for a file that cannot be read).
DeviceCampaign read_device_campaign(const std::string& path);
// The same from text; `file` names it in messages and its folder resolves `scene`.
DeviceCampaign parse_device_campaign(const std::string& text, const std::string& file);

}  // namespace spudsim
