#pragma once
// A run's live state and its step: the World built from a scene, the run's random stream, and the
// stages a run adds around the engine's step (impacts, the device's sensors and outlet sink, the `fill:`
// passes). Construction either places the scene's initial clumps or restores a checkpoint, the two ways
// a run can begin.
#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "core/world.h"
#include "device/metering_sensors.h"
#include "io/checkpoint.h"
#include "io/scene.h"
#include "run/blow_up_guard.h"
#include "run/fill_passes.h"
#include "run/impact_recorder.h"

namespace spudsim {

// Keeps a pointer to the Scene: the Scene must outlive the Simulation.
class Simulation {
 public:
  // A new run: the scene's clumps at t = 0, the RNG seeded from simulation.seed, then the fill passes
  // due at t = 0 (reported to `log`). Throws FillError.
  static Simulation from_scene(const Scene& scene, FillLog log = {});
  // A restart: the checkpoint's state in a World of the same scene (checked by state hash), its fill
  // counters, then the velocity kicks of simulation.restart_jitter if set. Throws CheckpointError.
  static Simulation from_checkpoint(const Scene& scene, const std::string& checkpoint_path, FillLog log = {});
  // A Simulation refers to its Scene, so a temporary one would dangle: refuse it at compile time.
  static Simulation from_scene(Scene&&, FillLog = {}) = delete;
  static Simulation from_checkpoint(Scene&&, const std::string&, FillLog = {}) = delete;

  // One step of the run, every stage in order (see step() in simulation.cpp). Scenes with `fill:` or
  // `device:` must be advanced with this, not world().step(). Throws FillError, and BlowUpError when the
  // guard (simulation.guard) stops the run: the step is then complete, so a checkpoint of it is sound.
  void step();
  // Where the guard's warn mode says what it found (one line a clump); unset: standard error.
  void set_warning_log(std::function<void(const std::string&)> log) { warn_ = std::move(log); }
  // The device's sensors (null without a `device:` section). They start empty at a restart: a restarted
  // run records the passages that begin after it.
  const MeteringSensors* sensors() const { return sensors_.get(); }
  // The impacts every clump has received in this run segment (from the start, or from a restart).
  const ImpactRecorder& impacts() const { return impacts_; }
  // The largest speed, overlap and step travel the blow-up guard has seen in this run segment.
  const GuardExtremes& guard_extremes() const { return guard_.extremes(); }

  World& world() { return *world_; }
  const World& world() const { return *world_; }
  // The run's random stream: everything random in a run (the `fill:` passes) draws from it, so that
  // checkpoints carry it and restarts repeat the draws.
  std::mt19937_64& rng() { return rng_; }
  const Scene& scene() const { return *scene_; }
  // Clumps inserted so far by each Scene::fills entry (top-ups not included).
  const std::vector<int>& filled() const { return fills_.filled(); }
  // Clumps inserted by each entry's top-ups in this run segment.
  const std::vector<int>& topped_up() const { return fills_.topped_up(); }

  Checkpoint checkpoint() const;  // the World, the RNG and the fill counters
  void write_checkpoint(const std::string& path) const { spudsim::write_checkpoint(path, checkpoint()); }

 private:
  Simulation(const Scene& scene, FillLog log);
  void start_sensors();
  void apply_restart_jitter();  // simulation.restart_jitter
  // The sensors read the state after the step; the seeds they saw leave through the outlet are removed.
  void remove_delivered_seeds();
  // The guard's verdict on the engine's step; acted on at the end of the step (stop) or at once (warn).
  std::optional<BlowUp> guard_step();

  const Scene* scene_;
  std::unique_ptr<World> world_;  // World is neither copyable nor movable (it owns Bullet objects)
  std::mt19937_64 rng_;
  FillPasses fills_;
  std::unique_ptr<MeteringSensors> sensors_;  // with a `device:` section
  ImpactRecorder impacts_;
  BlowUpGuard guard_;
  std::function<void(const std::string&)> warn_;
  std::set<std::uint64_t> warned_;  // clumps the warn mode has named
};

}  // namespace spudsim
