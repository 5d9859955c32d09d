#pragma once
// Checked access to a scene's YAML: a node together with its key path and source file, whose accessors
// either return a value of the expected type and range or throw a SceneError that names the file, the
// line, the key path and the expectation. Section readers use nothing else to touch YAML, so every bad
// input gets the same quality of message.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/math_types.h"

namespace spudsim {

// Where the YAML came from, for messages.
struct SceneSource {
  std::string file;  // the scene file's path as the user gave it
  // Key paths replaced by --set, canonical form ("interactions[0].static_friction"), with the override as
  // typed. An error at or below such a path names the override instead of a line of the file.
  std::vector<std::pair<std::string, std::string>> overrides;
};

class Field {
 public:
  Field(YAML::Node node, std::string path, const SceneSource& source)
      : node_(std::move(node)), path_(std::move(path)), source_(&source) {}

  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }  // "" for the document root
  const SceneSource& source() const { return *source_; }

  // Throws SceneError at this node: "<file>: line N: <path>: <what>".
  [[noreturn]] void fail(const std::string& what) const;
  // The same text as fail's, for a warning that does not stop the load.
  std::string warning(const std::string& what) const;

  // ---- maps ----
  bool is_map() const { return node_.IsMap(); }
  bool has(const std::string& key) const;
  Field at(const std::string& key) const;                  // required key: "missing key 'k'" otherwise
  std::optional<Field> get(const std::string& key) const;  // optional key
  // Rejects keys not in `allowed` (naming the key, its line and the allowed set) and duplicated keys.
  void allow_only(std::initializer_list<const char*> allowed) const;
  // The entries of a map in file order (yaml-cpp keeps document order). Fails if not a map.
  std::vector<std::pair<std::string, Field>> entries() const;

  // ---- sequences ----
  std::vector<Field> items() const;  // fails if not a sequence

  // ---- scalars ----
  std::string text() const;     // any scalar
  double number() const;        // finite real
  double positive() const;      // > 0
  double non_negative() const;  // >= 0
  // In [lo, hi]; `why` says where the bounds come from in the message ("a chain faster than 20 m/s is a unit mistake").
  double between(double lo, double hi, const std::string& why = "") const;
  long long integer() const;  // whole number
  std::uint64_t unsigned_integer() const;
  bool boolean() const;                              // true/false (yaml-cpp also takes yes/no/on/off)
  std::vector<double> numbers(std::size_t n) const;  // a sequence of exactly n numbers
  Vec3 vec3() const {
    const auto v = numbers(3);
    return Vec3(v[0], v[1], v[2]);
  }
  // One of `choices`; returns its index.
  std::size_t choice(std::initializer_list<const char*> choices) const;

  // Child paths: "a.b" for a key, "a[2]" for an index.
  std::string child_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  std::string item_path(std::size_t i) const { return path_ + "[" + std::to_string(i) + "]"; }

 private:
  [[noreturn]] void fail_at(const YAML::Mark& mark, const std::string& path, const std::string& what) const;
  std::string kind() const;  // "a map", "a sequence", "a scalar 'x'", "nothing"

  YAML::Node node_;
  std::string path_;
  const SceneSource* source_;
};

// Parses a YAML document whose top is a map. Throws SceneError naming `file`: "line N: YAML syntax error:
// ..." for bad YAML, or "<expected>" at the top's line when it is not a map.
YAML::Node load_yaml_map(const std::string& text, const std::string& file, const std::string& expected);

// Lists choices as "a, b or c" for messages.
std::string list_choices(const std::vector<std::string>& choices);

// Whether `s` is well-formed UTF-8 (no overlong forms, surrogates or code points past U+10FFFF).
bool is_valid_utf8(const std::string& s);

}  // namespace spudsim
