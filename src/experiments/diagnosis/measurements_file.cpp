#include "experiments/diagnosis/measurements_file.h"

#include <fstream>
#include <set>
#include <sstream>

#include "io/bounded_read.h"
#include "io/scene_error.h"
#include "io/yaml_field.h"

namespace spudsim {
namespace {

const char* const kStageKeys[3] = {"collecting", "bridging", "carrying"};

// A list of seed counts, each >= minimum.
std::vector<int> seed_list(const Field& f, int minimum, const char* meaning) {
  std::vector<int> out;
  for (const Field& item : f.items()) {
    const long long v = item.integer();
    if (v < minimum)
      item.fail(std::string("expected ") + meaning +
                (minimum < 0 ? " (a count >= 0, or -1 for not seen)" : " (a count >= 0)") + ", got " +
                std::to_string(v));
    if (v > 1000)
      item.fail(std::string("expected ") + meaning + ", got " + std::to_string(v) +
                " (more than 1000 seeds in a spoon)");
    out.push_back(int(v));
  }
  return out;
}

long long count_value(const Field& f) {
  const long long v = f.integer();
  if (v < 0) f.fail("expected a count >= 0, got " + std::to_string(v));
  return v;
}

RunCounts read_run(const Field& f) {
  f.allow_only({"outlet", "stages", "spacings", "zone_velocity", "counts"});
  RunCounts run;
  const auto outlet = f.get("outlet");
  const auto counts = f.get("counts");
  if (outlet && counts) counts->fail("give either 'outlet' (seeds per spoon) or 'counts' (totals), not both");
  if (!outlet && !counts)
    f.fail("missing required key 'outlet' (seeds delivered per spoon); or give 'counts' {missing, single, multiple}");
  if (counts) {
    if (const auto s = f.get("stages")) s->fail("'stages' needs 'outlet' (per-spoon counts), not 'counts'");
    counts->allow_only({"missing", "single", "multiple"});
    run.totals.missing = count_value(counts->at("missing"));
    run.totals.single = count_value(counts->at("single"));
    run.totals.multiple = count_value(counts->at("multiple"));
    if (run.totals.total() == 0) counts->fail("expected at least one spoon passage, got 0 in all three counts");
  } else {
    const std::vector<int> out = seed_list(*outlet, 0, "seeds delivered");
    if (out.empty()) outlet->fail("expected at least one spoon's outlet count, got an empty list");
    run.passages.resize(out.size());
    for (std::size_t i = 0; i < out.size(); ++i) run.passages[i].held[kOutletStage] = out[i];
    if (const auto stages = f.get("stages")) {
      stages->allow_only({"collecting", "bridging", "carrying"});
      std::vector<Field> items[3];
      for (int k = 0; k < 3; ++k) {
        const auto s = stages->get(kStageKeys[k]);
        if (!s) continue;
        const std::vector<int> v = seed_list(*s, -1, "seeds held");
        if (v.size() != out.size())
          s->fail("expected " + std::to_string(out.size()) + " counts (one per spoon of 'outlet'), got " +
                  std::to_string(v.size()));
        for (std::size_t i = 0; i < v.size(); ++i) run.passages[i].held[k] = v[i];
        items[k] = s->items();
      }
      // Seeds are only lost after collecting: each observed count at most the previous observed one.
      const std::vector<Field> outlet_items = outlet->items();
      for (std::size_t i = 0; i < out.size(); ++i) {
        int previous = -1, previous_stage = -1;
        for (int k = 0; k < kStageCount; ++k) {
          const int h = run.passages[i].held[k];
          if (h < 0) continue;
          if (previous >= 0 && h > previous) {
            const Field& where = k == kOutletStage ? outlet_items[i] : items[k][i];
            where.fail("spoon " + std::to_string(i) + " holds " + std::to_string(h) + " seeds after " + stage_name(k) +
                       ", more than the " + std::to_string(previous) + " after " + stage_name(previous_stage) +
                       " (seeds are only lost after collecting)");
          }
          previous = h;
          previous_stage = k;
        }
      }
    }
  }
  if (const auto s = f.get("spacings"))
    for (const Field& item : s->items()) run.spacings.push_back(item.non_negative());
  if (const auto z = f.get("zone_velocity")) {
    z->allow_only({"mean", "sd"});
    run.zone_velocity = ZoneVelocity{z->at("mean").number(), z->at("sd").non_negative()};
  }
  return run;
}

ConditionData read_condition(const Field& f) {
  f.allow_only({"name", "chain_speed", "forward_speed", "fill_level", "lot", "runs"});
  ConditionData c;
  c.name = f.at("name").text();
  if (c.name.empty()) f.at("name").fail("expected a non-empty name");
  c.chain_speed = f.at("chain_speed").positive();
  if (const auto v = f.get("forward_speed")) c.forward_speed = v->positive();
  if (const auto v = f.get("fill_level")) c.fill_level = v->non_negative();
  if (const auto v = f.get("lot"))
    c.lot = v->choice({"washed", "with_soil"}) == 0 ? PotatoLot::washed : PotatoLot::with_soil;
  const Field runs = f.at("runs");
  const std::vector<Field> items = runs.items();
  if (items.empty()) runs.fail("expected at least one run, got an empty list");
  for (const Field& r : items) c.runs.push_back(read_run(r));
  return c;
}

}  // namespace

Measurements parse_measurements(const std::string& text, const std::string& file) {
  Measurements m;
  m.file = file;
  SceneSource source{file, {}};
  const YAML::Node root =
      load_yaml_map(text, file, "expected a map with the key 'conditions' (a list of test conditions)");
  const Field top(root, "", source);
  top.allow_only({"conditions"});
  const Field conditions = top.at("conditions");
  const std::vector<Field> items = conditions.items();
  if (items.empty()) conditions.fail("expected at least one condition, got an empty list");
  std::set<std::string> names;
  for (const Field& c : items) {
    m.conditions.push_back(read_condition(c));
    if (!names.insert(m.conditions.back().name).second)
      c.at("name").fail("duplicate condition name '" + m.conditions.back().name + "'; names must be unique");
  }
  return m;
}

Measurements read_measurements(const std::string& path) {
  std::string why;
  const std::optional<std::string> text = read_file_bounded(path, std::uintmax_t(64) << 20, why);
  if (!text) throw SceneError(path, 0, "", "cannot open the measurements file: " + why);
  return parse_measurements(*text, path);
}

}  // namespace spudsim
