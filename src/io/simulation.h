#pragma once
// A run's live state: the World built from a scene and the run's random stream. Construction either
// places the scene's initial clumps or restores a checkpoint, the two ways a run can begin.
#include <memory>
#include <random>
#include <string>

#include "core/world.h"
#include "io/checkpoint.h"
#include "io/scene.h"

namespace spudsim {

// Keeps a pointer to the Scene: the Scene must outlive the Simulation.
class Simulation {
 public:
  // A new run: the scene's clumps at t = 0, the RNG seeded from simulation.seed.
  static Simulation from_scene(const Scene& scene);
  // A restart: the checkpoint's state in a World of the same scene (checked by hash).
  static Simulation from_checkpoint(const Scene& scene, const std::string& checkpoint_path);

  World& world() { return *world_; }
  const World& world() const { return *world_; }
  // The run's random stream: everything random in a run (a future `fill:`) must draw from it, so that
  // checkpoints carry it and restarts repeat the draws.
  std::mt19937_64& rng() { return rng_; }
  const Scene& scene() const { return *scene_; }

  Checkpoint checkpoint() const { return capture_checkpoint(*world_, rng_, scene_->hash); }
  void write_checkpoint(const std::string& path) const { spudsim::write_checkpoint(path, checkpoint()); }

 private:
  explicit Simulation(const Scene& scene);
  const Scene* scene_;
  std::unique_ptr<World> world_;   // World is neither copyable nor movable (it owns Bullet objects)
  std::mt19937_64 rng_;
};

}  // namespace spudsim
