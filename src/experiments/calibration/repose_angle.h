#pragma once
// The angle of repose of a heap, measured from its particles' spheres (paper Figs 7-8: four angles in two
// directions). Two methods, because on a heap this small (one layer of 25-40 potatoes) the method moves
// the answer by several degrees:
//   paper     atan(H / (B/2)) per half profile: H the apex height (top of the highest sphere above the
//             floor), B/2 the half base (the outermost sphere edge in that direction). The paper's
//             simulated heap, B = 436 mm and H = 99 mm, gives atan(99 / 218) = 24.4 degrees (its 24.39).
//   envelope  (per half profile, and envelope_all over every azimuth) the slope of the heap's surface: along each half profile, the top of the highest sphere in
//             each bin of horizontal distance from the axis (taken at that sphere's own distance), and a least-squares line through the bins between
//             fit_from and fit_to of the half base (leaving out the rounded apex and the spread toe);
//             the angle is atan(-slope). It measures the flank itself, as a protractor on a photograph.
// A half profile takes the spheres whose centres lie within slab_half_width of the vertical plane
// through the heap axis along that direction (+x, -x, +y, -y).
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "core/math_types.h"

namespace spudsim {

struct HeapSphere {
  Vec3 centre;        // m
  double radius = 0;  // m
};

struct ReposeSettings {
  double axis_x = 0.0, axis_y = 0.0;    // m, the heap's vertical axis (the drum's)
  double floor_z = 0.0;                 // m
  double slab_half_width = 0.05;        // m, of each half profile's slab (about one potato width)
  double bin_width = 0.02;              // m, of the envelope's bins along the profile
  double fit_from = 0.2, fit_to = 0.8;  // fractions of the half base fitted by the envelope line
  // m: spheres whose centres lie above this are not part of the heap (a potato still wedged in the lifted
  // drum); default: none excluded.
  double ceiling_z = std::numeric_limits<double>::infinity();
};

struct ProfileAngle {
  std::string direction;      // "+x", "-x", "+y", "-y"
  int spheres = 0;            // in the slab on that side
  double half_base = 0.0;     // m
  double paper_deg = 0.0;     // atan(H / half_base); NaN without spheres
  double envelope_deg = 0.0;  // NaN when fewer than 3 bins fall in the fitted range
  int envelope_bins = 0;
};

struct ReposeMeasurement {
  double height = 0.0;  // m, apex above the floor
  std::array<ProfileAngle, 4> profiles;
  double paper_mean_deg = 0.0;  // mean of the finite profile angles (NaN if none)
  double envelope_mean_deg = 0.0;
  // The envelope over all azimuths at once (the heap taken as axisymmetric: every sphere's top against
  // its distance from the axis, the highest per bin): on a heap of a few dozen potatoes each half profile
  // holds only a handful of bins, and this pools them. NaN with fewer than 3 bins.
  double envelope_all_deg = 0.0;
  int excluded = 0;  // spheres above ceiling_z
};

// Throws std::invalid_argument for no spheres, a negative or non-finite radius, settings out of range
// (slab or bin width <= 0, not 0 <= fit_from < fit_to <= 1), or a heap with no sphere above the floor.
ReposeMeasurement measure_repose(const std::vector<HeapSphere>& spheres, const ReposeSettings& settings);

}  // namespace spudsim
