#include "run/simulation.h"

#include <algorithm>
#include <cstdio>

namespace spudsim {

// The run's step, stage by stage. The order matters twice: the impact recorder reads the step's contacts
// before the sink removes clumps (they index the clumps as they were), and fills run last, between
// steps, so that a pass sees the bed the step left and never changes a step half done.
void Simulation::step() {
  impacts_.before_step(*world_);                       // the velocities the step's new contacts will be judged by
  world_->step();                                      // the engine: spheres, contacts, forces, integration, parts
  const std::optional<BlowUp> blow_up = guard_step();  // on the step's own contacts, before any removal
  impacts_.observe(*world_);                           // the impacts that began in this step
  remove_delivered_seeds();                            // the device's sensors, and the outlet as a sink
  fills_.insert_due(*world_, rng_);                    // `fill:` passes and top-ups due at the new time
  if (blow_up) throw BlowUpError(*blow_up);            // the step complete: the run stops on a sound state
}

std::optional<BlowUp> Simulation::guard_step() {
  std::optional<BlowUp> b = guard_.check(*world_);
  if (!b || guard_.settings().mode == GuardMode::kStop) return b;
  if (warned_.insert(b->id).second) {  // warn: once a clump, and run on
    const std::string line = "warning: " + describe(*b);
    if (warn_)
      warn_(line);
    else
      std::fprintf(stderr, "%s\n", line.c_str());
  }
  return std::nullopt;
}

void Simulation::remove_delivered_seeds() {
  if (sensors_) world_->remove_clumps(sensors_->observe(*world_));
}

Simulation::Simulation(const Scene& scene, FillLog log)
    : scene_(&scene),
      world_(std::make_unique<World>(scene.model)),
      rng_(scene.run.seed),
      fills_(scene, std::move(log)),
      impacts_(scene.run.impact_speed_floor),
      guard_(scene.run.guard) {}

Simulation Simulation::from_scene(const Scene& scene, FillLog log) {
  Simulation s(scene, std::move(log));
  for (const ClumpInit& c : scene.particles) s.world_->add_clump(c);
  // Clumps the scene places into each other would be shot apart by the first step: refuse them now.
  if (const std::optional<BlowUp> b = s.guard_.check_placement(*s.world_)) {
    if (s.guard_.settings().mode == GuardMode::kStop) throw BlowUpError(*b);
    std::fprintf(stderr, "warning: %s\n", describe(*b).c_str());
  }
  if (!scene.fills.empty()) s.world_->set_next_id(std::max(s.world_->next_id(), s.fills_.ids_end()));
  s.fills_.insert_due(*s.world_, s.rng_);  // the passes at t = 0
  s.start_sensors();
  return s;
}

Simulation Simulation::from_checkpoint(const Scene& scene, const std::string& checkpoint_path, FillLog log) {
  Simulation s(scene, std::move(log));
  const Checkpoint c = read_checkpoint(checkpoint_path);
  restore_checkpoint(c, scene.state_hash, *s.world_, s.rng_, checkpoint_path);
  if (!scene.fills.empty() && s.world_->next_id() < s.fills_.ids_end())
    throw CheckpointError(checkpoint_path + ": its next clump id " + std::to_string(s.world_->next_id()) +
                          " is below the ids reserved for the scene's fill: entries (up to " +
                          std::to_string(s.fills_.ids_end()) + "); it is not from a run of this scene");
  if (c.has_fill_counts) {
    if (c.fill_counts.size() != scene.fills.size())
      throw CheckpointError(checkpoint_path + ": it counts " + std::to_string(c.fill_counts.size()) +
                            " fill: entries; the scene has " + std::to_string(scene.fills.size()));
    s.fills_.restore_filled(c.fill_counts);
  } else {
    s.fills_.count_filled_from_ids(*s.world_);  // version 1
  }
  s.apply_restart_jitter();
  s.start_sensors();
  return s;
}

Checkpoint Simulation::checkpoint() const {
  Checkpoint c = capture_checkpoint(*world_, rng_, scene_->state_hash);
  c.fill_counts.assign(fills_.filled().begin(), fills_.filled().end());
  c.has_fill_counts = true;
  return c;
}

void Simulation::apply_restart_jitter() {
  const double sd = scene_->run.restart_jitter;
  if (!(sd > 0.0)) return;
  // Its own stream, seeded by the scene's seed: the checkpoint's RNG (which continues the fill) is untouched.
  std::mt19937_64 kick(scene_->run.seed ^ 0x6a09e667f3bcc909ull);
  std::normal_distribution<double> normal(0.0, sd);
  for (Vec3& v : world_->mutable_particles().velocity) {
    const double x = normal(kick), y = normal(kick), z = normal(kick);
    v += Vec3(x, y, z);
  }
}

void Simulation::start_sensors() {
  if (scene_->device) sensors_ = std::make_unique<MeteringSensors>(*scene_->device, scene_->sensors, *world_);
}

}  // namespace spudsim
