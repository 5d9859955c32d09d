#pragma once
// `spudsim calibrate device CAMPAIGN`: the device's free dimensions calibrated against the paper's own
// simulation (issue #17 item 4), in stages that a campaign spanning several working stints runs one after
// the other, each resuming what an earlier call left (device_campaign.h):
//
//   screen   the Morris trajectories over every parameter, at every fitted level: elementary effects,
//            and the `design.keep` parameters that matter (screening.md, screening.json);
//   explore  a space-filling sequence over those (the others at their base values), at every fitted level;
//            raising design.points later adds designs to it and keeps those run;
//   fit      no runs: the emulators over every feasible point run so far, history matching, the chosen
//            geometry and the set still consistent with the paper (calibration.md, calibration.json);
//   predict  the chosen geometry run at every level, the held-out ones included, against the emulators'
//            predictions and the paper (prediction.md, prediction.json);
//   all      the four in order.
#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "experiments/calibration/device_campaign_file.h"
#include "experiments/sweep.h"

namespace spudsim {

struct DeviceCalibrationSpec {
  DeviceCampaign campaign;
  std::string out_dir;
  std::string stage = "all";  // screen | explore | fit | predict | all
  int jobs = 0;               // runs at a time (0: all cores)
};

struct DeviceCalibrationOutcome {
  std::vector<std::string> reports;  // paths written
  std::size_t runs = 0, reused = 0;  // runs the stages asked for, and those found finished
  std::size_t failed = 0;            // runs that failed (not the guard's stops, which are findings)
  bool stopped = false;              // a stop request ended it early
};

// The stage names above; throws std::invalid_argument for another (naming the choices).
void check_stage(const std::string& stage);

// Runs the stage; `log` gets a line per step of the campaign. Throws std::runtime_error when a stage
// lacks what it needs (e.g. fit before any run), naming the stage to run first.
DeviceCalibrationOutcome calibrate_device(const DeviceCalibrationSpec& spec, const SweepRunOptions& options,
                                          std::ostream& log);

}  // namespace spudsim
