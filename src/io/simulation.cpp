#include "io/simulation.h"

namespace spudsim {

Simulation::Simulation(const Scene& scene)
    : scene_(&scene), world_(std::make_unique<World>(scene.model)), rng_(scene.run.seed) {}

Simulation Simulation::from_scene(const Scene& scene) {
  Simulation s(scene);
  for (const ClumpInit& c : scene.particles) s.world_->add_clump(c);
  // Scene `fill:` requests go here: random_packing(*s.world_, request, s.rng_) (src/core/packing.h), each
  // result added with add_clump, after the explicit clumps (see read_particles).
  return s;
}

Simulation Simulation::from_checkpoint(const Scene& scene, const std::string& checkpoint_path) {
  Simulation s(scene);
  restore_checkpoint(read_checkpoint(checkpoint_path), scene.hash, *s.world_, s.rng_, checkpoint_path);
  return s;
}

}  // namespace spudsim
