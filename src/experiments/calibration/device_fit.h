#pragma once
// The analysis of a device calibration's runs:
//
//   screening_effects  Morris elementary effects of every parameter on every fitted target, from the
//                      screening trajectories: mu* (mean |effect|) ranks the parameters, sigma says whether
//                      a parameter acts through interactions or curvature (Saltelli et al. 2008, ch. 3);
//   most_influential   the `keep` parameters with the largest mu*, each mu* scaled by the spread of its
//                      target over the screening runs so that targets of different units weigh alike;
//   fit_device         one Gaussian-process emulator per fitted (level, target) over every design with runs
//                      there (a stray or a hard impact does not make a design's picks wrong, only the design
//                      unusable), and one of feasibility (1 or 0 a design, regressed, not classified: with
//                      tens of designs a probit link buys nothing); then history matching (Craig et al. 1997;
//                      Vernon et al. 2010): a design is ruled out where any target's implausibility exceeds
//                      the cutoff or its emulated feasibility is below one half; the region not ruled out is
//                      mapped by `samples` space-filling draws; the chosen geometry is the draw of highest
//                      likelihood of the paper's counts within it (or, if nothing survives, the draw whose
//                      largest implausibility is least, reported as such); sensitivities are the emulators'
//                      main-effect indices.
//
// The likelihood is of the paper's counts (device_targets.h): each series has the sampling noise of its
// spoons, so a target the paper measured on 32 spoons pulls less than Table 5's 160.
#include <cstddef>
#include <string>
#include <vector>

#include "experiments/calibration/design_points.h"
#include "experiments/calibration/device_campaign.h"
#include "experiments/calibration/gaussian_process.h"

namespace spudsim {

// A fitted (level, target): the quantity an emulator stands for.
struct CampaignOutput {
  std::size_t level = 0;
  std::string target;
  double paper = 0.0;
};
// The fitted levels' targets, in level then target order.
std::vector<CampaignOutput> fitted_outputs(const DeviceCampaign& c);

struct ElementaryEffects {
  std::vector<CampaignOutput> outputs;
  std::vector<std::vector<double>> mu_star, sigma;  // [output][parameter], in the output's units per unit range
  std::vector<std::vector<int>> count;              // effects that entered
  std::vector<double> scale;                        // [output] sd over the screening runs (0: flat)
  std::vector<double> score;                        // [parameter] max over outputs of mu* / scale
  // [parameter] mu* of feasibility (1 feasible, 0 not): how often moving the parameter over its range makes
  // or breaks a design (a pinch, a stray, an impact past the limit), which the targets' effects cannot show.
  std::vector<double> feasibility;
  std::vector<std::string> infeasible;  // "design: why", the screening's infeasible designs
};

// `screening` are the responses of screening_points(c), in that order.
ElementaryEffects screening_effects(const DeviceCampaign& c, const std::vector<PointResponse>& screening);
std::vector<int> most_influential(const ElementaryEffects& e, int keep);

struct OutputEmulator {
  CampaignOutput output;
  int points = 0;         // designs it was fitted to
  double spoon_sd = 0.0;  // mean per-spoon sd of the picks at the level, for the series' noise
  double discrepancy_sd = 0.0;
  std::vector<double> sensitivity;  // main-effect index per parameter
  double loo_within_2 = 0.0;        // share of leave-one-out residuals within +-2
  GaussianProcess gp;
};

struct OutputPrediction {
  CampaignOutput output;
  double mean = 0.0, emulator_sd = 0.0, series_sd = 0.0;
  double implausibility = 0.0;
  double lower = 0.0, upper = 0.0;  // 95 % interval for one of the paper's series (emulator + series noise)
};

struct MatchedDesign {
  DesignPoint unit;
  std::vector<double> values;
  double log_likelihood = 0.0;
  double max_implausibility = 0.0;
  double feasibility = 1.0;  // emulated (1: every design around it ran clean; 0.5 the threshold)
  std::vector<OutputPrediction> predictions;
};

struct DeviceFit {
  std::vector<OutputEmulator> emulators;
  std::vector<std::string> infeasible;  // "point: why"
  int feasible_points = 0;
  bool feasibility_emulated = false;  // some design was infeasible, so feasibility varies and is emulated
  double feasibility_loo_within_2 = 0.0;
  int samples = 0;
  int feasible_draws = 0;   // draws whose emulated feasibility is at least one half
  int not_ruled_out = 0;    // of those, the draws whose largest implausibility is within the cutoff
  bool consistent = false;  // some draw was not ruled out
  MatchedDesign chosen;
  std::vector<MatchedDesign> consistent_set;            // the draws not ruled out, best first (at most 200 kept)
  std::vector<double> consistent_low, consistent_high;  // per parameter: the range of the consistent set
};

// Throws std::runtime_error when fewer than 3 designs have runs at a fitted level (no emulator can be
// fitted): the message names the level and says how many designs it has.
DeviceFit fit_device(const DeviceCampaign& c, const std::vector<PointResponse>& responses);

// The emulators' predictions at one design (for the held-out check and reports), its integer parameters
// rounded first (a design that can be run); `feasibility` null: every design is feasible.
MatchedDesign evaluate_design(const DeviceCampaign& c, const std::vector<OutputEmulator>& emulators,
                              const GaussianProcess* feasibility, const DesignPoint& unit);

}  // namespace spudsim
