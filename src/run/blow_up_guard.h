#pragma once
// The blow-up guard, a stage of the run's step: after the engine's step it looks for the first clump
// whose state is no longer physics, and names it. A clump blows up when
//   - its position, orientation, velocity or angular velocity is not finite;
//   - it moves faster than simulation.guard.max_speed;
//   - it travels in one step more than max_step_travel of its smallest sphere's radius (it could pass
//     through a wall or another clump between two steps: tunnelling);
//   - one of its contacts overlaps by more than max_overlap of the smaller sphere's radius (a pinch, too
//     large a time step, or clumps placed into each other: the overlap is caught in the first step, before
//     the contact has shot them apart).
// Cost: one pass over the clumps and one over the step's contacts, a few microseconds a step.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/world.h"
#include "io/scene.h"

namespace spudsim {

struct BlowUp {
  std::uint64_t id = 0;  // persistent clump id
  std::string template_name;
  double time = 0.0;  // s
  std::uint64_t step = 0;
  std::string what;      // "moves at 812 m/s", ... with the limit and its key
  std::string partners;  // the clumps (by id) and parts (by name) it touches, or empty
};

// "blow-up at t = 0.0011 s (step 10): clump 57 (template round#2) moves at 812 m/s, above
// simulation.guard.max_speed = 50 m/s; touching clump 12, part spoon_4".
std::string describe(const BlowUp& b);

// Thrown by Simulation::step in the guard's stop mode, after the step is complete (sink and fill done).
class BlowUpError : public std::runtime_error {
 public:
  explicit BlowUpError(const BlowUp& b) : std::runtime_error(describe(b)), blow_up_(b) {}
  const BlowUp& blow_up() const { return blow_up_; }

 private:
  BlowUp blow_up_;
};

class BlowUpGuard {
 public:
  explicit BlowUpGuard(const GuardSettings& settings) : settings_(settings) {}
  // The first clump (in clump order; contacts after the clumps' own states) that breaks a limit after
  // the World's last step, or none. Reads the World's contacts, so it runs before anything removes clumps.
  // It also keeps the largest speed, overlap and step travel it has seen (extremes()).
  std::optional<BlowUp> check(const World& world);
  // Before the first step: the deepest overlap between two of the World's clumps (sphere against sphere,
  // brute force over the pairs whose bounding spheres meet) if it is over max_initial_overlap.
  std::optional<BlowUp> check_placement(const World& world) const;
  const GuardSettings& settings() const { return settings_; }
  const GuardExtremes& extremes() const { return extremes_; }

 private:
  GuardSettings settings_;
  GuardExtremes extremes_;
};

}  // namespace spudsim
