#pragma once
// --set overrides: "simulation.dt=1e-5", "interactions[0].static_friction=0.1", applied to the YAML
// document before it is parsed, so an override is checked exactly like a value in the file.
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "io/yaml_field.h"

namespace spudsim {

// Applies each "path=value" to `root` in place. `value` is parsed as YAML ("[0, 0, -1]" is a sequence).
// A missing map key is created (the schema check then rejects it if it is not a known key, naming the
// override); an index past the end of a list, or a path through a scalar, throws SceneError naming the
// override. The canonical paths are appended to source.overrides, so later errors name the override.
void apply_overrides(YAML::Node& root, const std::vector<std::string>& overrides, SceneSource& source);

}  // namespace spudsim
