#pragma once
// The Bullet-backed DEM world: a Model, the particle and part state, and one step() that runs the
// stages in order. Knows nothing of metering machines.
#include <cstdint>
#include <memory>
#include <vector>

#include "core/collision_detection.h"
#include "core/contact_forces.h"
#include "core/contact_history.h"
#include "core/contact_list.h"
#include "core/model.h"
#include "core/particle_state.h"

namespace spudsim {

// Wall-clock seconds spent in each stage of step(), summed since construction (for benchmarks).
struct StageTimes {
  double kinematics = 0.0;   // parts and sphere centres
  double collision = 0.0;    // Bullet broadphase + sphere narrowphase
  double contact_law = 0.0;  // forces, torques, histories
  double integration = 0.0;
};

struct ClumpInit {
  int template_id = 0;
  Pose pose;                             // of the centre of mass and principal frame
  Vec3 velocity = Vec3::Zero();          // m/s
  Vec3 angular_velocity = Vec3::Zero();  // rad/s, world frame
};

class World {
 public:
  // Checks dt against the Rayleigh time (throws std::invalid_argument past model.max_rayleigh_fraction).
  explicit World(Model model);

  // Adds a clump; returns its index. Its persistent id is the number of clumps ever added before it.
  int add_clump(const ClumpInit& init);

  // Removes the clumps at the given indices (a sink, LIGGGHTS delete_atoms); the others keep their
  // order and ids, and the histories of their contacts. Indices may repeat; out of range throws.
  void remove_clumps(const std::vector<int>& indices);

  // One time step: the stages in order.
  void step();

  const Model& model() const { return model_; }
  const ParticleState& particles() const { return particles_; }
  ParticleState& mutable_particles() { return particles_; }  // for restarts and tests
  const SphereArrays& spheres() const { return spheres_; }
  const std::vector<PartState>& parts() const { return part_states_; }
  const ContactList& contacts() const { return contacts_; }
  const ContactHistory& history() const { return history_; }
  ContactHistory& mutable_history() { return history_; }
  double time() const { return time_; }  // s
  std::uint64_t step_count() const { return step_count_; }
  double rayleigh_time() const { return rayleigh_time_; }  // s
  const StageTimes& stage_times() const { return stage_times_; }
  const CollisionCounters& collision_counters() const { return collision_.counters(); }
  // Restores time and step counter (the kinematic phase is a function of time).
  void set_clock(double time, std::uint64_t step_count);
  // The id the next added clump gets; restarts set it back (it must exceed every live id).
  std::uint64_t next_id() const { return next_id_; }
  void set_next_id(std::uint64_t id) { next_id_ = id; }

  // The threads step() runs its parallel stages on (sphere centres, the contact tests, the contact law,
  // integration); 1 (the default) runs everything on the caller's thread. The results are the same bits
  // for every count (thread_pool.h). Throws std::invalid_argument for threads < 1.
  void set_threads(int threads);
  int threads() const { return pool_->size(); }

 private:
  void move_parts();             // kinematic parts: pose and velocity at the current time
  void update_sphere_centres();  // clump poses -> world sphere centres
  // The clumps' friction factors, drawn again only when the clumps changed (fills, sinks, restarts): a
  // draw costs a hash and a Box-Muller per clump, 12 % of a step if done every step.
  const FrictionFactors* current_friction_factors();

  Model model_;
  PairTable pair_table_;
  double rayleigh_time_ = 0.0;
  CollisionDetection collision_;
  ParticleState particles_;
  SphereArrays spheres_;
  std::vector<PartState> part_states_;
  ContactList contacts_;
  ContactHistory history_;
  std::unique_ptr<ThreadPool> pool_ = std::make_unique<ThreadPool>(1);
  ContactForceScratch force_scratch_;
  double time_ = 0.0;
  std::uint64_t step_count_ = 0;
  std::uint64_t next_id_ = 0;
  StageTimes stage_times_;
  std::vector<std::uint64_t> factor_ids_;  // the ids friction_factors_ were drawn for, in order
  FrictionFactors friction_factors_;
};

}  // namespace spudsim
