#pragma once
// The single-seed bench of a device scene: its fill is dropped; instead each spoon assembly that passes a
// point low on the rising run gets one potato, dropped onto its large spoon in a random orientation (the
// templates drawn in the fill's proportions), and the run follows every such seed through the stages.
// With no bed and one seed a spoon, what the device loses here it loses by its geometry and motion alone:
// a spoon that cannot carry one seed to the outlet relies on the bed and on extra seeds to meter at all.
// For each seed lost the bench says where its spoon was when the seed left it. It costs seconds, against
// a minute for a 20 s run of the whole device, so a calibration can rule designs out with it first.
#include <cstdint>
#include <map>
#include <string>

#include "io/scene.h"

namespace spudsim {

struct SingleSeedBenchOptions {
  int spoons = 40;                 // spoon passages given a seed
  std::uint64_t rng_seed = 1;      // orientations and template draws
  double insert_after_iii = 0.10;  // m of chain past the end of wrap III where a spoon gets its seed
};

struct SingleSeedBenchResult {
  int passages = 0;                          // complete passages of seeded spoons
  int single = 0, missed = 0, multiple = 0;  // of those, delivering one seed, none, more
  int held[4] = {0, 0, 0, 0};                // of those, holding a seed at stages I..IV
  int seeds = 0, delivered = 0;
  // Seeds lost, by where their spoon was (on the chain, binned by 10 deg of wrap or 0.1 m of run) when
  // the seed was 0.25 m from the link (past any rocking on the spoon), or "stuck on the assembly past the
  // outlet"; lost seeds are taken out, so that they do not gather into a bed.
  std::map<std::string, int> lost_where;
  std::string blow_up;  // the guard's message when a pinch stopped the bench (results are then partial)
};

// `scene` must have a device; its fills and particles are ignored. Throws std::invalid_argument otherwise.
SingleSeedBenchResult run_single_seed_bench(Scene scene, const SingleSeedBenchOptions& options);

// Where chain coordinate s lies on the loop, in words: "round I 40 deg", "run I-II 0.12 m" (from I to II).
std::string where_on_chain(const ChainPath& path, double s);

}  // namespace spudsim
