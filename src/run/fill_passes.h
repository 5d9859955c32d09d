#pragma once
// The scene's `fill:` entries as a stage of the run: the passes that insert clumps into a region, and the
// top-ups that keep a zone stocked, each due at whole step counts and run between steps, never inside
// World::step.
//
// Ids and restarts: entry e's clumps get the persistent ids [first_e, first_e + count_e), after the ids
// of the scene's `particles:` and those of the entries before it (World::next_id is moved past all of
// them, so clumps added otherwise get later ids). The checkpoint stores how many each entry has inserted
// (a sink may have removed some since), and the next pass is a function of the step count (every `every`
// rounded to whole steps), so a restart continues the fill bit for bit.
#include <cstdint>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/world.h"
#include "io/scene.h"

namespace spudsim {

// What one pass of one `fill:` entry inserted, for the run log.
struct FillEvent {
  std::size_t entry = 0;  // index into Scene::fills
  std::string template_name;
  int added = 0;        // clumps placed by this pass
  int total = 0;        // clumps placed by this entry so far, this pass included
  int count = 0;        // clumps the entry wants in total (FillSpec::count)
  double time = 0.0;    // s
  bool last = false;    // no further pass will run (no `every`, or the next is past `until`)
  bool top_up = false;  // a top-up (TopUpSpec): `added` were wanted to bring the zone to `count`
  int in_zone = 0;      // a top-up: clumps in the zone before it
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

// Keeps a pointer to the Scene: the Scene must outlive it.
class FillPasses {
 public:
  FillPasses(const Scene& scene, FillLog log);

  // One past the last persistent id reserved for the fill entries' blocks.
  std::uint64_t ids_end() const { return ids_end_; }
  // Runs every pass and top-up due at the World's current step, drawing from `rng`. Throws FillError.
  void insert_due(World& world, std::mt19937_64& rng);

  // Clumps inserted so far by each Scene::fills entry (top-ups not included).
  const std::vector<int>& filled() const { return filled_; }
  // Clumps inserted by each entry's top-ups in this run segment.
  const std::vector<int>& topped_up() const { return topped_up_; }

  // A restart: each entry's count as its checkpoint stored it (checkpoint version 2 and later).
  void restore_filled(const std::vector<std::uint64_t>& counts);
  // A restart from a version 1 checkpoint: each entry's count from the ids of its block in `world`
  // (valid while no clump was removed).
  void count_filled_from_ids(const World& world);

 private:
  void insert(std::size_t entry, World& world, std::mt19937_64& rng);
  void top_up(std::size_t entry, World& world, std::mt19937_64& rng);
  std::vector<ClumpInit> pack(const FillSpec& f, int count, const World& world, std::mt19937_64& rng) const;
  const std::string& name_of(const FillSpec& f, const World& world) const;

  const Scene* scene_;
  FillLog log_;
  std::vector<int> filled_;                   // per fill entry: clumps inserted
  std::vector<std::uint64_t> first_id_;       // per fill entry: persistent id of its first clump
  std::vector<std::uint64_t> period_;         // per fill entry: steps between passes; 0: t = 0 only
  std::vector<std::uint64_t> top_up_period_;  // per fill entry: steps between top-ups; 0: no top-up
  std::vector<std::uint64_t> top_up_first_;   // per fill entry: first step a top-up may run
  std::vector<int> topped_up_;                // per fill entry: clumps its top-ups inserted
  std::uint64_t ids_end_ = 0;                 // one past the last id reserved for fills
};

}  // namespace spudsim
