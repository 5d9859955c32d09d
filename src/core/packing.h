#pragma once
// Random insertion of clumps without overlaps (random sequential addition of bounding spheres), as
// LIGGGHTS' `fix insert/pack ... overlapcheck yes all_in yes`: for benchmarks, scene fills and the
// seed-box factory.
//
// Reproducible across compilers and standard libraries: the only random source is the raw 64-bit
// output of std::mt19937_64 (fully specified by the standard); doubles and rotations are derived from it
// here, never through std::uniform_real_distribution (whose algorithm is implementation-defined).
#include <cstdint>
#include <random>
#include <vector>

#include "core/math_types.h"
#include "core/world.h"

namespace spudsim {

struct PackingRequest {
  int template_id = 0;
  int count = 0;                   // clumps wanted
  Vec3 region_lo = Vec3::Zero();   // m, axis-aligned box that must contain every bounding sphere
  Vec3 region_hi = Vec3::Zero();   // m
  Vec3 velocity = Vec3::Zero();    // m/s, given to every inserted clump
  bool random_orientation = true;  // uniform random rotation; identity otherwise
  int max_attempts = 100000;       // candidate positions tried in all, accepted or not
  // Overlap test on the template's own spheres (each candidate is rotated first) instead of on bounding
  // spheres, as LIGGGHTS' insert/pack does for multisphere templates: denser fills of elongated clumps
  // (heap_ms: 116 -> about 190 clumps in the first pass). The bounding sphere must still be inside.
  bool overlap_by_spheres = false;
  // Also reject candidates that overlap a part's surface, at the parts' poses in `world` (EDEM's factories
  // do; LIGGGHTS' insert/pack leaves it to the user). A clump created inside a wall or a moving spoon is
  // pushed out in a few steps at tens of m/s: an explosion the fill must not cause. The test uses what
  // the overlap test uses: the clump's own spheres with overlap_by_spheres, else its bounding sphere.
  bool clear_of_parts = false;
  // Also reject candidates whose centre does not lie over a part's surface: the vertical line down from
  // it must meet a part's triangle. A fill region drawn as a box round a seed box with a sloping floor
  // then places nothing under the floor (whence it falls out of the machine), whatever the slope.
  bool over_parts = false;
  // A template mix: when non-empty, template_id is not used and each clump's template is drawn from these
  // indices with these weights (> 0, finite, one each). Draw order: before the first candidate of each
  // clump still wanted, one uniform01 draw u; the template is the first k with u x (w_0 + ... + w_n-1) <
  // w_0 + ... + w_k (the last if rounding leaves none). The clump keeps that template over its candidates
  // until one is accepted, so the placed clumps follow the weights even where small ones fit more easily.
  // Then its candidates draw as a single template's do. Without a mix no template is drawn.
  std::vector<int> mix_templates;
  std::vector<double> mix_weights;
};

// Returns up to `count` clumps whose bounding spheres (their template's bounding_radius about the centre of
// mass) lie inside the region and overlap neither each other nor the bounding sphere of any clump
// already in `world` (with overlap_by_spheres: whose spheres overlap no sphere of another clump, new
// or existing), nor (clear_of_parts) any part's triangles. Spheres may touch (distance == sum of radii). Stops after `count` clumps or
// `max_attempts` candidates, whichever comes first (a mix template that cannot fit the region costs an
// attempt and is drawn again). Deterministic for a given rng state. Throws std::out_of_range for an
// unknown template id and std::invalid_argument for a mix whose weights are not one positive finite
// number per template.
std::vector<ClumpInit> random_packing(const World& world, const PackingRequest& request, std::mt19937_64& rng);

// Uniform double in [0, 1) from the top 53 bits of one draw.
inline double uniform01(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }

// Uniformly distributed rotation (Shoemake, "Uniform random rotations", Graphics Gems III): three draws.
Quat uniform_random_rotation(std::mt19937_64& rng);

}  // namespace spudsim
