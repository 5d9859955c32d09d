#pragma once
// Load-time sanity checks: values a run can compute with but that are almost certainly a unit mistake
// (a template written in mm without `unit: mm` is a 21 m potato; a density typed in g/cm^3 is 1.048
// kg/m^3). Each becomes a warning in Scene::warnings that names the file, the line, the key and the
// likely mistake; `spudsim run --strict` makes them errors. Values that cannot be computed with at all
// (non-finite, negative, overflowing) are refused by the section readers, not here.
#include "io/scene.h"
#include "io/yaml_field.h"

namespace spudsim {

// The bounds outside which a value is flagged. A potato's size is its clump's largest extent.
struct PlausibleRanges {
  double min_potato_size = 0.005;  // m
  double max_potato_size = 0.5;    // m
  double max_part_size = 20.0;     // m, the largest extent of a part's mesh
  double min_density = 100.0;      // kg/m^3
  double max_density = 20000.0;    // kg/m^3
};

// Appends one warning to scene.warnings per implausible template, part and density of the loaded scene.
// `top` is the scene's root, after overrides, for the lines and keys.
void warn_implausible_values(const Field& top, Scene& scene, const PlausibleRanges& ranges = {});

// Throws a SceneError that lists every warning, if there is one (`spudsim run --strict`).
void refuse_warnings(const Scene& scene);

}  // namespace spudsim
