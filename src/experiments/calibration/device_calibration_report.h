#pragma once
// The reports of a device calibration (device_calibration.h), each a Markdown table for people and a JSON
// file of the same numbers for scripts, in the campaign's out folder.
#include <string>
#include <vector>

#include "experiments/calibration/device_campaign.h"
#include "experiments/calibration/device_fit.h"

namespace spudsim {

// screening.md / screening.json: mu* and sigma of every parameter on every fitted target, the scores
// and the parameters kept. Returns the paths.
std::vector<std::string> write_screening_report(const DeviceCampaign& c, const ElementaryEffects& e,
                                                const std::vector<int>& kept, const std::string& out_dir);

// calibration.md / calibration.json: the emulators and their sensitivities, the infeasible designs, the
// history matching, the chosen geometry with the consistent ranges, and the fit table against the paper.
std::vector<std::string> write_calibration_report(const DeviceCampaign& c, const DeviceFit& fit,
                                                  const std::string& out_dir);

// prediction.md / prediction.json: the chosen geometry's runs at every level against the paper, and, at the
// fitted levels, against the emulators' predictions.
std::vector<std::string> write_prediction_report(const DeviceCampaign& c, const DeviceFit& fit,
                                                 const PointResponse& chosen, const std::string& out_dir);

}  // namespace spudsim
