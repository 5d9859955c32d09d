#pragma once
// A run's live state: the World built from a scene, the run's random stream and the scene's `fill:`
// insertions. Construction either places the scene's initial clumps or restores a checkpoint, the two
// ways a run can begin; step() advances it, inserting between steps.
#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/impact_recorder.h"
#include "core/world.h"
#include "device/metering_sensors.h"
#include "io/checkpoint.h"
#include "io/scene.h"

namespace spudsim {

// What one pass of one `fill:` entry inserted, for the run log.
struct FillEvent {
  std::size_t entry = 0;       // index into Scene::fills
  std::string template_name;
  int added = 0;               // clumps placed by this pass
  int total = 0;               // clumps placed by this entry so far, this pass included
  int count = 0;               // clumps the entry wants in total (FillSpec::count)
  double time = 0.0;           // s
  bool last = false;           // no further pass will run (no `every`, or the next is past `until`)
  bool top_up = false;         // a top-up (TopUpSpec): `added` were wanted to bring the zone to `count`
  int in_zone = 0;             // a top-up: clumps in the zone before it
};
// "fill[0] potato: +198 at t = 0.000 s (198/310)", plus "; no further pass: 112 not placed" when a last
// pass leaves the entry short; a top-up: "fill[0] potato: top-up +12 at t = 5.000 s (268 -> 280 wanted in
// the zone)".
std::string fill_line(const FillEvent& e);
using FillLog = std::function<void(const FillEvent&)>;

// A fill entry whose first pass placed no clump at all: its region is full of other clumps, or
// max_attempts too low. (A region too small for one bounding sphere is a SceneError already.)
class FillError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Keeps a pointer to the Scene: the Scene must outlive the Simulation.
//
// Fill state and restarts: entry e's clumps get the persistent ids [first_e, first_e + count_e), after
// the ids of the scene's `particles:` and those of the entries before it (World::next_id is moved past
// all of them, so clumps added otherwise get later ids). The checkpoint stores how many each entry has
// inserted (a sink may have removed some since), and the next pass is a function of the step count
// (every `every` rounded to whole steps), so a restart continues the fill bit for bit.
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

  // One step: World::step(), the impact recorder, then the device's sensors read the new state and the seeds that left
  // through the outlet are removed (a sink), then the fill passes due at the new time (between steps,
  // never inside World::step). Scenes with `fill:` or `device:` must be advanced with this, not
  // world().step(). Throws FillError.
  void step();
  // The device's sensors (null without a `device:` section). They start empty at a restart: a restarted
  // run records the passages that begin after it.
  const MeteringSensors* sensors() const { return sensors_.get(); }
  // The impacts every clump has received in this run segment (from the start, or from a restart).
  const ImpactRecorder& impacts() const { return impacts_; }

  World& world() { return *world_; }
  const World& world() const { return *world_; }
  // The run's random stream: everything random in a run (the `fill:` passes) draws from it, so that
  // checkpoints carry it and restarts repeat the draws.
  std::mt19937_64& rng() { return rng_; }
  const Scene& scene() const { return *scene_; }
  // Clumps inserted so far by each Scene::fills entry (top-ups not included).
  const std::vector<int>& filled() const { return filled_; }
  // Clumps inserted by each entry's top-ups in this run segment.
  const std::vector<int>& topped_up() const { return topped_up_; }

  Checkpoint checkpoint() const;   // the World, the RNG and the fill counters
  void write_checkpoint(const std::string& path) const { spudsim::write_checkpoint(path, checkpoint()); }

 private:
  Simulation(const Scene& scene, FillLog log);
  // Runs every fill pass due at the World's current step.
  void insert_due_fills();
  void insert(std::size_t entry);
  void top_up(std::size_t entry);
  std::vector<ClumpInit> pack(const FillSpec& f, int count);

  const Scene* scene_;
  std::unique_ptr<World> world_;   // World is neither copyable nor movable (it owns Bullet objects)
  std::mt19937_64 rng_;
  FillLog log_;
  std::vector<int> filled_;                  // per fill entry: clumps inserted
  std::vector<std::uint64_t> fill_first_id_; // per fill entry: persistent id of its first clump
  std::vector<std::uint64_t> fill_period_;   // per fill entry: steps between passes; 0: t = 0 only
  std::vector<std::uint64_t> top_up_period_; // per fill entry: steps between top-ups; 0: no top-up
  std::vector<std::uint64_t> top_up_first_;  // per fill entry: first step a top-up may run
  std::vector<int> topped_up_;               // per fill entry: clumps its top-ups inserted
  std::uint64_t fill_ids_end_ = 0;           // one past the last id reserved for fills
  std::unique_ptr<MeteringSensors> sensors_; // with a `device:` section
  ImpactRecorder impacts_;
  void start_sensors();
  void apply_restart_jitter();   // simulation.restart_jitter
};

}  // namespace spudsim
