#pragma once
// A fast, seeded stand-in of the metering device's stage transitions, for testing the diagnosis statistics
// many times over and for calibrating its decision thresholds (issue #6, "CI-sized tests"). It is not
// physics: each stage is a small random kernel tuned to give rates like the paper's (D ~ 97 %, M1 ~ 2 %).
//
//   I collecting   seeds = number of cut points below a latent L = (u_run + x_t) (1 + size_variation);
//                  u_run ~ N(0, run_sd^2) a run-level random effect, x_t a unit-variance AR(1) over the
//                  spoons of a run (x_t = rho x_(t-1) + sqrt(1 - rho^2) e_t): neighbouring spoons and the
//                  spoons of one run are correlated, so runs are overdispersed (phi > 1).
//   II bridging    each seed beyond the first falls back with probability clear_extra (1 - soil_adhesion);
//                  the spoon then loses all its seeds with probability bridge_slip + friction_variability.
//   III carrying   each seed is lost with probability carry_loss + chain_vibration.
//   IV throwing    each seed misses the outlet with probability throw_loss + bounce_out.
//
// Effects (magnitude 0 = off), the stage each acts on:
//   size_variation        I   (wider collecting distribution: more empty and more 3+ spoons)
//   friction_variability  II  (whole-spoon slips while bridging)
//   soil_adhesion         II  (less clearing: more multiples)
//   chain_vibration       III (per-seed losses while carrying)
//   bounce_out            IV  (per-seed losses at the outlet; kept OUT of the candidate library, for the
//                              "unexplained" tests)
//   collect_shift         I   (the latent shifted up by m: spoons fill more easily, as a larger spoon would:
//                              fewer empty spoons AND more multiples, which no library effect gives together;
//                              kept OUT of the library like bounce_out)
// Random numbers: one std::mt19937_64 stream per stage (an effect on one stage leaves the others' draws
// unchanged: common random numbers across magnitudes), turned into uniforms from its raw bits and normals by Box-Muller, so a
// seed gives the same data with every standard library.
#include <cstdint>
#include <vector>

#include "experiments/diagnosis/stage_data.h"

namespace spudsim {

enum class StandInEffect {
  none,
  size_variation,
  friction_variability,
  soil_adhesion,
  chain_vibration,
  bounce_out,
  collect_shift
};
const char* stand_in_effect_name(StandInEffect e);
int stand_in_effect_stage(StandInEffect e);  // the stage it acts on (0..3); -1 for none

struct StandInParams {
  double cut[3] = {-2.3, 0.35, 1.6};  // latent cut points of 0 | 1 | 2 | 3 seeds collected
  double run_sd = 0.2;                // sd of the run-level random effect on the latent
  double rho = 0.7;                   // AR(1) correlation of neighbouring spoons' latents
  double clear_extra = 0.96;          // II: probability an extra seed falls back
  double bridge_slip = 0.004;         // II: probability the spoon loses everything
  double carry_loss = 0.004;          // III: per seed
  double throw_loss = 0.002;          // IV: per seed
};

struct EffectSetting {
  StandInEffect effect = StandInEffect::none;
  double magnitude = 0.0;  // >= 0; see the top of this file for the units of each
};

// One run of `spoons` passages with every stage observed.
RunCounts simulate_stand_in_run(const StandInParams& params, const std::vector<EffectSetting>& effects, int spoons,
                                std::uint64_t seed);
// `runs` runs, run i seeded from (seed, i).
std::vector<RunCounts> simulate_stand_in_runs(const StandInParams& params, const std::vector<EffectSetting>& effects,
                                              int runs, int spoons, std::uint64_t seed);
// The same runs with only the outlet counts kept (stages I-III set to -1), as a bench often has them.
std::vector<RunCounts> outlet_only(std::vector<RunCounts> runs);

}  // namespace spudsim
