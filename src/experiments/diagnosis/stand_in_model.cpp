#include "experiments/diagnosis/stand_in_model.h"

#include <cmath>
#include <random>
#include <stdexcept>

namespace spudsim {
namespace {

class Draws {
 public:
  explicit Draws(std::uint64_t seed) : rng_(seed) {}
  double uniform() { return double(rng_() >> 11) * 0x1.0p-53; }  // [0, 1)
  bool bernoulli(double p) { return uniform() < p; }
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u1 = uniform();
    while (u1 <= 0.0) u1 = uniform();
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * M_PI * u2);
    has_spare_ = true;
    return r * std::cos(2.0 * M_PI * u2);
  }

 private:
  std::mt19937_64 rng_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

std::uint64_t mix(std::uint64_t seed, std::uint64_t i) {  // splitmix64 of the pair
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (i + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace

const char* stand_in_effect_name(StandInEffect e) {
  switch (e) {
    case StandInEffect::none:
      return "none";
    case StandInEffect::size_variation:
      return "size_variation";
    case StandInEffect::friction_variability:
      return "friction_variability";
    case StandInEffect::soil_adhesion:
      return "soil_adhesion";
    case StandInEffect::chain_vibration:
      return "chain_vibration";
    case StandInEffect::bounce_out:
      return "bounce_out";
    case StandInEffect::collect_shift:
      return "collect_shift";
  }
  return "?";
}

int stand_in_effect_stage(StandInEffect e) {
  switch (e) {
    case StandInEffect::size_variation:
    case StandInEffect::collect_shift:
      return 0;
    case StandInEffect::friction_variability:
    case StandInEffect::soil_adhesion:
      return 1;
    case StandInEffect::chain_vibration:
      return 2;
    case StandInEffect::bounce_out:
      return 3;
    default:
      return -1;
  }
}

RunCounts simulate_stand_in_run(const StandInParams& p, const std::vector<EffectSetting>& effects, int spoons,
                                std::uint64_t seed) {
  if (spoons <= 0) throw std::invalid_argument("stand-in run: spoons must be > 0");
  double size = 0.0, friction = 0.0, soil = 0.0, vibration = 0.0, bounce = 0.0, shift = 0.0;
  for (const EffectSetting& e : effects) {
    if (!(e.magnitude >= 0.0)) throw std::invalid_argument("stand-in run: effect magnitudes must be >= 0");
    switch (e.effect) {
      case StandInEffect::none:
        break;
      case StandInEffect::size_variation:
        size += e.magnitude;
        break;
      case StandInEffect::friction_variability:
        friction += e.magnitude;
        break;
      case StandInEffect::soil_adhesion:
        soil += e.magnitude;
        break;
      case StandInEffect::chain_vibration:
        vibration += e.magnitude;
        break;
      case StandInEffect::bounce_out:
        bounce += e.magnitude;
        break;
      case StandInEffect::collect_shift:
        shift += e.magnitude;
        break;
    }
  }
  const double clear = p.clear_extra * std::max(0.0, 1.0 - soil);
  const double slip = std::min(1.0, p.bridge_slip + friction);
  const double carry = std::min(1.0, p.carry_loss + vibration);
  const double throw_loss = std::min(1.0, p.throw_loss + bounce);

  // One stream per stage: an effect on one stage leaves the draws of the others as they were.
  Draws d(mix(seed, 0)), d2(mix(seed, 1)), d3(mix(seed, 2)), d4(mix(seed, 3));
  RunCounts run;
  run.passages.resize(std::size_t(spoons));
  const double u = p.run_sd * d.normal();
  const double innovation = std::sqrt(1.0 - p.rho * p.rho);
  double x = d.normal();
  for (int t = 0; t < spoons; ++t) {
    if (t > 0) x = p.rho * x + innovation * d.normal();
    const double latent = (u + x) * (1.0 + size) + shift;
    int held = 0;
    for (const double c : p.cut) held += latent > c;
    auto& h = run.passages[std::size_t(t)].held;
    h[0] = held;
    for (int extra = held - 1; extra > 0; --extra) held -= d2.bernoulli(clear);
    if (held > 0 && d2.bernoulli(slip)) held = 0;
    h[1] = held;
    for (int s = h[1]; s > 0; --s) held -= d3.bernoulli(carry);
    h[2] = held;
    for (int s = h[2]; s > 0; --s) held -= d4.bernoulli(throw_loss);
    h[3] = held;
  }
  return run;
}

std::vector<RunCounts> simulate_stand_in_runs(const StandInParams& params, const std::vector<EffectSetting>& effects,
                                              int runs, int spoons, std::uint64_t seed) {
  std::vector<RunCounts> out;
  for (int i = 0; i < runs; ++i)
    out.push_back(simulate_stand_in_run(params, effects, spoons, mix(seed, std::uint64_t(i))));
  return out;
}

std::vector<RunCounts> outlet_only(std::vector<RunCounts> runs) {
  for (RunCounts& r : runs)
    for (PassageCounts& p : r.passages) p.held[0] = p.held[1] = p.held[2] = -1;
  return runs;
}

}  // namespace spudsim
