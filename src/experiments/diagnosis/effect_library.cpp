#include "experiments/diagnosis/effect_library.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace spudsim {

namespace {

std::string number(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

std::vector<std::string> size_variation(double m, const Scene& scene) {
  std::vector<std::string> out;
  for (const TemplateFillReport& t : scene.template_fills) {
    if (t.name.find('#') != std::string::npos) continue;  // already has variants: left as the scene has them
    const Vec3& d = t.dimensions;
    out.push_back("templates." + t.name + ".size_sd=[" + number(m * d.x()) + ", " + number(m * d.y()) + ", " +
                  number(m * d.z()) + "]");
    out.push_back("templates." + t.name + ".size_variants=6");
  }
  if (out.empty())
    throw std::invalid_argument(scene.file +
                                ": size_variation needs a template filled from a mesh or shape "
                                "(templates: {NAME: {shape: ..., fill: ...}}), without size variants of its own");
  return out;
}

std::vector<std::string> friction_variability(double m, const Scene&) {
  return {"simulation.friction_variability.static_cv=" + number(m),
          "simulation.friction_variability.rolling_cv=" + number(m)};
}

std::vector<std::string> chain_vibration(double m, const Scene& scene) {
  if (!scene.device) throw std::invalid_argument(scene.file + ": chain_vibration needs a device: section");
  return {"device.chain.vibration.amplitude=" + number(m), "device.chain.vibration.frequency=20"};
}

std::vector<std::string> soil_adhesion(double m, const Scene& scene) {
  // Whether interactions[0] is the potato-potato pair is checked by soil_adhesion_reaches_the_potatoes.
  if (scene.model.templates.empty())
    throw std::invalid_argument(scene.file + ": soil_adhesion needs potato templates, the scene has none");
  return {"interactions[0].cohesion_energy_density=" + number(m)};
}

// Lots differ in their shape classes: the lot holds m more of its rarest shape (fill[0]'s smallest
// weight: irregular in the paper's 238:233:29), as a share of all tubers, the other shapes scaled down in
// proportion. Size variants of one template (NAME#k) count as that template.
std::vector<std::string> shape_mix(double m, const Scene& scene) {
  const std::string need = ": shape_mix needs fill[0] to mix two or more templates (fill: [{templates: {A: w, B: w}}])";
  if (scene.fills.empty()) throw std::invalid_argument(scene.file + need);
  const FillSpec& fill = scene.fills.front();
  std::vector<std::pair<std::string, double>> weights;  // per template as written, in order
  for (std::size_t k = 0; k < fill.mix_templates.size(); ++k) {
    const std::string& full = scene.model.templates[std::size_t(fill.mix_templates[k])].name;
    const std::string name = full.substr(0, full.find('#'));
    auto it = std::find_if(weights.begin(), weights.end(), [&](const auto& w) { return w.first == name; });
    if (it == weights.end())
      weights.emplace_back(name, fill.mix_weights[k]);
    else
      it->second += fill.mix_weights[k];
  }
  if (weights.size() < 2) throw std::invalid_argument(scene.file + need);
  double total = 0.0;
  std::size_t rarest = 0;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    total += weights[i].second;
    if (weights[i].second < weights[rarest].second) rarest = i;
  }
  const double share = weights[rarest].second / total;
  if (!(share + m < 1.0))
    throw std::invalid_argument(scene.file + ": shape_mix " + number(m) + ": the rarest template (" +
                                weights[rarest].first + ", share " + number(share) +
                                ") would reach a share of 1 or more");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    const double w = i == rarest ? share + m : weights[i].second / total * (1.0 - share - m) / (1.0 - share);
    out.push_back("fill[0].templates." + weights[i].first + "=" + number(w));
  }
  return out;
}

}  // namespace

const std::vector<LibraryEffect>& effect_library() {
  static const std::vector<LibraryEffect> library = {
      {"size_variation", "- (relative SD)", "I collecting", {0.05, 0.10}, size_variation},
      {"friction_variability", "- (cv)", "I collecting, II bridging", {0.10, 0.20}, friction_variability},
      // I as well: on the device, 6 mm shakes the seeds off the large spoons as they leave the bed
      // (tests/experiments/diagnosis_end_to_end_regression_test.cpp).
      {"chain_vibration",
       "m (amplitude at 20 Hz)",
       "I collecting, II bridging, III carrying",
       {0.002, 0.004},
       chain_vibration},
      {"soil_adhesion", "J/m^3", "II bridging and clearing", {5000.0, 10000.0}, soil_adhesion},
      {"shape_mix", "- (added share of the rarest shape)", "I collecting, II bridging", {0.10, 0.20}, shape_mix},
  };
  return library;
}

std::vector<std::string> condition_overrides(const ConditionData& c) {
  std::vector<std::string> o = {"device.chain.speed=" + number(c.chain_speed)};
  if (c.forward_speed) o.push_back("device.forward_speed_ratio=" + number(*c.forward_speed / c.chain_speed));
  if (c.fill_level) o.push_back("fill[0].count=" + std::to_string(std::llround(*c.fill_level)));
  return o;
}

bool soil_adhesion_reaches_the_potatoes(const Scene& with_effect, double m) {
  const int potato = with_effect.model.templates.front().material;
  return with_effect.model.materials.has_interaction(potato, potato) &&
         with_effect.model.materials.interaction(potato, potato).cohesion_energy_density == m;
}

const LibraryEffect& library_effect(const std::string& name) {
  std::string known;
  for (const LibraryEffect& e : effect_library()) {
    if (e.name == name) return e;
    known += (known.empty() ? "" : ", ") + e.name;
  }
  throw std::invalid_argument("unknown effect '" + name + "'; the library has " + known);
}

}  // namespace spudsim
