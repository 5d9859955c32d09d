#include "experiments/calibration/device_campaign_file.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <optional>
#include <set>

#include "experiments/calibration/device_targets.h"
#include "io/bounded_read.h"
#include "io/scene_error.h"
#include "io/yaml_field.h"

namespace spudsim {

namespace {

std::vector<std::string> read_overrides(const Field& f) {
  std::vector<std::string> out;
  const std::vector<Field> items = f.items();
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string text = items[i].text();
    const std::size_t eq = text.find('=');
    if (eq == 0 || eq == std::string::npos || eq + 1 == text.size())
      items[i].fail("expected a --set override KEY=VALUE, got '" + text + "'");
    out.push_back(text);
  }
  return out;
}

CampaignParameter read_parameter(const Field& f) {
  f.allow_only({"key", "low", "high", "base", "why", "integer"});
  CampaignParameter p;
  p.key = f.at("key").text();
  if (p.key.empty() || p.key.find('=') != std::string::npos) f.at("key").fail("expected a --set key path");
  if (p.key == "simulation.seed") f.at("key").fail("the campaign sets simulation.seed itself (replicates)");
  p.low = f.at("low").number();
  p.high = f.at("high").number();
  if (!(p.low < p.high)) f.at("high").fail("expected high > low (" + std::to_string(p.low) + ")");
  p.base = f.at("base").between(p.low, p.high, "the scene's value must lie in the parameter's range");
  if (const auto v = f.get("integer")) p.integer = v->boolean();
  if (p.integer && (p.low != std::round(p.low) || p.high != std::round(p.high) || p.base != std::round(p.base)))
    f.fail("an integer parameter needs whole low, high and base");
  p.why = f.at("why").text();
  if (p.why.empty()) f.at("why").fail("say where the range comes from (the paper's text or figures)");
  return p;
}

bool is_folder_name(const std::string& s) {
  if (s.empty() || s == "." || s == "..") return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-')) return false;
  return true;
}

CampaignLevel read_level(const Field& f) {
  f.allow_only({"name", "set", "spoons", "targets", "held_out"});
  CampaignLevel level;
  level.name = f.at("name").text();
  if (!is_folder_name(level.name))
    f.at("name").fail("expected a folder name of letters, digits, '_', '.' and '-', got '" + level.name + "'");
  if (const auto v = f.get("set")) level.overrides = read_overrides(*v);
  if (const auto v = f.get("spoons")) level.spoons = int(v->between(1, 100000, "spoons in the paper's series"));
  const Field targets = f.at("targets");
  std::vector<std::string> names;
  for (const TargetDefinition& t : device_targets()) names.push_back(t.name);
  for (const auto& [name, value] : targets.entries()) {
    const TargetDefinition* t = find_target(name);
    if (!t) value.fail("unknown target '" + name + "'; expected " + list_choices(names));
    if (t->kind == TargetKind::kPercentOfSpoons)
      level.targets[name] = value.between(0, 100, "a percentage");
    else if (t->kind == TargetKind::kCountInSeries)
      level.targets[name] = value.between(0, level.spoons, "a count of the series' spoons");
    else
      level.targets[name] = value.non_negative();
  }
  if (level.targets.empty()) targets.fail("expected at least one target, e.g. {picks: 2.47}");
  if (const auto v = f.get("held_out")) level.held_out = v->boolean();
  return level;
}

void read_design(const Field& f, CampaignDesign& d) {
  f.allow_only({"screening_trajectories", "screening_grid", "points", "keep", "seed", "predict_replicates"});
  if (const auto v = f.get("screening_trajectories")) d.screening_trajectories = int(v->between(1, 100));
  if (const auto v = f.get("screening_grid")) {
    d.screening_grid = int(v->between(2, 20));
    if (d.screening_grid % 2) v->fail("expected an even number of Morris levels (the step is grid / (2 (grid - 1)))");
  }
  if (const auto v = f.get("points")) d.points = int(v->between(2, 10000));
  if (const auto v = f.get("keep")) d.keep = int(v->between(1, 100));
  if (const auto v = f.get("seed")) d.seed = v->unsigned_integer();
  if (const auto v = f.get("predict_replicates")) d.predict_replicates = int(v->between(1, 1000));
}

void read_matching(const Field& f, CampaignHistoryMatching& m) {
  f.allow_only({"cutoff", "samples", "discrepancy"});
  if (const auto v = f.get("cutoff")) m.cutoff = v->positive();
  if (const auto v = f.get("samples")) m.samples = int(v->between(1, 10000000));
  if (const auto v = f.get("discrepancy"))
    for (const auto& [name, value] : v->entries()) {
      if (!find_target(name)) value.fail("unknown target '" + name + "'");
      m.discrepancy[name] = value.non_negative();
    }
}

}  // namespace

DeviceCampaign parse_device_campaign(const std::string& text, const std::string& file) {
  DeviceCampaign c;
  c.file = file;
  SceneSource source{file, {}};
  const YAML::Node root = load_yaml_map(text, file, "expected a campaign: a map with scene, parameters and levels");
  const Field top(root, "", source);
  top.allow_only({"scene", "set", "replicates", "first_seed", "parameters", "levels", "feasibility", "design",
                  "history_matching"});
  const std::string scene = top.at("scene").text();
  if (scene.empty()) top.at("scene").fail("expected the scene file's path");
  const std::filesystem::path folder = std::filesystem::path(file).parent_path();
  c.scene = std::filesystem::path(scene).is_absolute() ? scene : (folder / scene).lexically_normal().string();
  if (const auto v = top.get("set")) c.overrides = read_overrides(*v);
  for (const std::string& o : c.overrides)
    if (o.rfind("simulation.seed=", 0) == 0) top.at("set").fail("the campaign sets simulation.seed itself");
  if (const auto v = top.get("replicates")) c.replicates = int(v->between(1, 1000));
  if (const auto v = top.get("first_seed")) c.first_seed = v->unsigned_integer();

  const Field parameters = top.at("parameters");
  std::set<std::string> keys;
  for (const Field& p : parameters.items()) {
    c.parameters.push_back(read_parameter(p));
    if (!keys.insert(c.parameters.back().key).second) p.at("key").fail("parameter listed twice");
  }
  if (c.parameters.empty()) parameters.fail("expected at least one parameter");

  const Field levels = top.at("levels");
  std::set<std::string> names;
  for (const Field& l : levels.items()) {
    c.levels.push_back(read_level(l));
    if (!names.insert(c.levels.back().name).second) l.at("name").fail("level name used twice");
    for (const std::string& o : c.levels.back().overrides)
      if (keys.count(o.substr(0, o.find('='))))
        l.at("set").fail("'" + o + "' sets a calibrated parameter; a level may set only other keys");
  }
  if (c.levels.empty()) levels.fail("expected at least one level");
  bool fitted = false;
  for (const CampaignLevel& l : c.levels) fitted = fitted || !l.held_out;
  if (!fitted) levels.fail("every level is held_out: nothing is left to fit");

  if (const auto f = top.get("feasibility")) {
    f->allow_only({"max_impact_j", "max_strays"});
    if (const auto v = f->get("max_impact_j")) c.max_impact_j = v->positive();
    if (const auto v = f->get("max_strays")) c.max_strays = int(v->between(0, 1e9));
  }
  if (const auto v = top.get("design")) read_design(*v, c.design);
  if (c.design.keep > int(c.parameters.size())) c.design.keep = int(c.parameters.size());
  if (const auto v = top.get("history_matching")) read_matching(*v, c.matching);
  return c;
}

DeviceCampaign read_device_campaign(const std::string& path) {
  std::string why;
  const std::optional<std::string> text = read_file_bounded(path, std::uintmax_t(16) << 20, why);
  if (!text) throw SceneError(path, 0, "", "cannot open the campaign file: " + why);
  return parse_device_campaign(*text, path);
}

}  // namespace spudsim
