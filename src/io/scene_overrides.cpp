#include "io/scene_overrides.h"

#include <cctype>
#include <variant>

#include "io/scene_error.h"

namespace spudsim {

namespace {

using Step = std::variant<std::string, std::size_t>;  // a map key or a list index

struct Override {
  std::string typed;  // as given on the command line
  std::vector<Step> steps;
  std::string value;
};

std::string canonical(const std::vector<Step>& steps, std::size_t count) {
  std::string s;
  for (std::size_t i = 0; i < count; ++i) {
    if (const auto* key = std::get_if<std::string>(&steps[i])) {
      s += (i == 0 ? "" : ".") + *key;
    } else {
      s += "[" + std::to_string(std::get<std::size_t>(steps[i])) + "]";
    }
  }
  return s;
}

[[noreturn]] void bad(const SceneSource& source, const std::string& typed, const std::string& path,
                      const std::string& what) {
  throw SceneError(source.file, 0, path, what, "--set " + typed);
}

// "a.b[2].c=v" -> steps {a, b, 2, c}, value "v".
Override parse(const std::string& typed, const SceneSource& source) {
  Override o{typed, {}, {}};
  const auto eq = typed.find('=');
  if (eq == std::string::npos || eq == 0) bad(source, typed, "", "expected key.path=value");
  o.value = typed.substr(eq + 1);
  const std::string path = typed.substr(0, eq);
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '[') {
      const auto close = path.find(']', i);
      const std::string digits = close == std::string::npos ? "" : path.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos)
        bad(source, typed, path, "expected a list index [N]");
      // Nine digits at most: no scene holds a billion items, and stoull would throw past 2^64.
      if (digits.size() > 9) bad(source, typed, path, "list index " + digits + " is out of range");
      o.steps.emplace_back(std::size_t(std::stoull(digits)));
      i = close + 1;
    } else {
      if (path[i] == '.') {
        if (o.steps.empty()) bad(source, typed, path, "a path cannot start with '.'");
        ++i;
      }
      const auto end = path.find_first_of(".[", i);
      const std::string key = path.substr(i, end == std::string::npos ? std::string::npos : end - i);
      if (key.empty() || key.find(']') != std::string::npos) bad(source, typed, path, "empty or malformed key");
      o.steps.emplace_back(key);
      i = end == std::string::npos ? path.size() : end;
    }
  }
  if (o.steps.empty() || !std::holds_alternative<std::string>(o.steps.front()))
    bad(source, typed, path, "a path starts with a top-level key");
  return o;
}

void apply(YAML::Node& root, const Override& o, const SceneSource& source) {
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    bad(source, o.typed, canonical(o.steps, o.steps.size()), "the value is not valid YAML: " + e.msg);
  }
  YAML::Node cur;
  cur.reset(root);  // reset(), not operator=: assigning a yaml-cpp Node overwrites the node it refers to
  for (std::size_t i = 0; i < o.steps.size(); ++i) {
    const bool last = i + 1 == o.steps.size();
    const std::string here = canonical(o.steps, i + 1);
    YAML::Node next;
    if (const auto* key = std::get_if<std::string>(&o.steps[i])) {
      if (!cur.IsMap() && !(cur.IsNull() && i > 0)) bad(source, o.typed, here, canonical(o.steps, i) + " is not a map");
      const YAML::Node& const_cur = cur;
      if (!const_cur[*key].IsDefined()) {
        // Created keys have no line; the reader's schema check rejects unknown ones, naming this override.
        if (last) {
          cur[*key] = value;
          return;
        }
        cur[*key] = YAML::Node(YAML::NodeType::Map);
      }
      next.reset(cur[*key]);
    } else {
      const std::size_t index = std::get<std::size_t>(o.steps[i]);
      if (!cur.IsSequence()) bad(source, o.typed, here, canonical(o.steps, i) + " is not a list");
      if (index >= cur.size())
        bad(source, o.typed, here,
            canonical(o.steps, i) + " has " + std::to_string(cur.size()) + " entries; no index " +
                std::to_string(index));
      next.reset(cur[index]);
    }
    if (last) {
      if (next.IsScalar() && value.IsScalar()) {
        next = value.Scalar();  // keeps the node's place (and line) in the file
      } else {
        next = value;
      }
      return;
    }
    cur.reset(next);
  }
}

}  // namespace

void apply_overrides(YAML::Node& root, const std::vector<std::string>& overrides, SceneSource& source) {
  for (const std::string& typed : overrides) {
    const Override o = parse(typed, source);
    apply(root, o, source);
    source.overrides.emplace_back(canonical(o.steps, o.steps.size()), typed);
  }
}

}  // namespace spudsim
