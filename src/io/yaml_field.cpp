#include "io/yaml_field.h"

#include <sstream>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>

#include "io/scene_error.h"

namespace spudsim {

namespace {

bool is_under(const std::string& path, const std::string& prefix) {
  return path == prefix || (path.size() > prefix.size() && path.compare(0, prefix.size(), prefix) == 0 &&
                            (path[prefix.size()] == '.' || path[prefix.size()] == '['));
}

std::string joined(std::initializer_list<const char*> items) {
  return list_choices(std::vector<std::string>(items.begin(), items.end()));
}

}  // namespace

std::string list_choices(const std::vector<std::string>& choices) {
  std::string s;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (i > 0) s += (i + 1 == choices.size()) ? " or " : ", ";
    s += choices[i];
  }
  return s;
}

void Field::fail(const std::string& what) const { fail_at(node_.Mark(), path_, what); }

std::string Field::warning(const std::string& what) const {
  try {
    fail(what);
  } catch (const SceneError& e) {
    return e.what();  // one format for errors and warnings: fail_at's
  }
}

void Field::fail_at(const YAML::Mark& mark, const std::string& path, const std::string& what) const {
  // A value supplied (or a map created) by --set has no line in the file: name the override instead.
  for (const auto& [override_path, typed] : source_->overrides)
    if (is_under(path, override_path) || (mark.is_null() && is_under(override_path, path)))
      throw SceneError(source_->file, 0, path, what, "--set " + typed);
  throw SceneError(source_->file, mark.is_null() ? 0 : mark.line + 1, path, what);
}

std::string Field::kind() const {
  if (!node_.IsDefined() || node_.IsNull()) return "nothing";
  if (node_.IsScalar()) return "'" + node_.Scalar() + "'";
  if (node_.IsSequence()) return "a sequence";
  return "a map";
}

bool Field::has(const std::string& key) const {
  const YAML::Node& n = node_;  // const access never inserts the key
  return n.IsMap() && n[key].IsDefined();
}

Field Field::at(const std::string& key) const {
  if (!node_.IsMap()) fail("expected a map with key '" + key + "', got " + kind());
  if (!has(key)) fail_at(node_.Mark(), child_path(key), "missing required key '" + key + "'");
  const YAML::Node& n = node_;
  return Field(n[key], child_path(key), *source_);
}

std::optional<Field> Field::get(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return at(key);
}

void Field::allow_only(std::initializer_list<const char*> allowed) const {
  if (!node_.IsMap()) fail("expected a map (keys " + joined(allowed) + "), got " + kind());
  std::set<std::string> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (!it->first.IsScalar()) fail_at(it->first.Mark(), path_, "expected a plain key");
    const std::string key = it->first.Scalar();
    bool known = false;
    for (const char* a : allowed) known = known || key == a;
    if (!known) fail_at(it->first.Mark(), child_path(key), "unknown key '" + key + "'; expected " + joined(allowed));
    if (!seen.insert(key).second) fail_at(it->first.Mark(), child_path(key), "duplicate key '" + key + "'");
  }
}

std::vector<std::pair<std::string, Field>> Field::entries() const {
  if (!node_.IsMap()) fail("expected a map, got " + kind());
  std::vector<std::pair<std::string, Field>> out;
  std::set<std::string> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (!it->first.IsScalar()) fail_at(it->first.Mark(), path_, "expected a plain key");
    const std::string key = it->first.Scalar();
    if (!seen.insert(key).second) fail_at(it->first.Mark(), child_path(key), "duplicate key '" + key + "'");
    out.emplace_back(key, Field(it->second, child_path(key), *source_));
  }
  return out;
}

std::vector<Field> Field::items() const {
  if (!node_.IsSequence()) fail("expected a sequence ([a, b, ...] or '- ' items), got " + kind());
  std::vector<Field> out;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    const YAML::Node& n = node_;
    out.emplace_back(n[i], item_path(i), *source_);
  }
  return out;
}

bool is_valid_utf8(const std::string& s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    int extra = 0;
    unsigned code = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      extra = 1;
      code = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
      extra = 2;
      code = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
      extra = 3;
      code = c & 0x07;
    } else {
      return false;
    }
    if (i + std::size_t(extra) >= s.size()) return false;  // the sequence runs past the end
    for (int k = 1; k <= extra; ++k) {
      const auto d = static_cast<unsigned char>(s[i + std::size_t(k)]);
      if ((d & 0xC0) != 0x80) return false;
      code = (code << 6) | (d & 0x3F);
    }
    // Overlong forms, surrogates and code points past U+10FFFF are invalid.
    static const unsigned kMin[4] = {0, 0x80, 0x800, 0x10000};
    if (code < kMin[extra] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return false;
    i += std::size_t(extra) + 1;
  }
  return true;
}

std::string Field::text() const {
  if (!node_.IsScalar()) fail("expected a text value, got " + kind());
  // Names end up in JSON and HDF5 attributes, whose writers refuse (or garble) invalid UTF-8 after the run.
  if (!is_valid_utf8(node_.Scalar())) fail("is not valid UTF-8 text");
  return node_.Scalar();
}

double Field::number() const {
  if (!node_.IsScalar()) fail("expected a number, got " + kind());
  const std::string& s = node_.Scalar();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v))
    fail("expected a finite number, got " + kind());
  return v;
}

double Field::positive() const {
  const double v = number();
  if (!(v > 0.0)) fail("expected a number > 0, got " + node_.Scalar());
  return v;
}

double Field::between(double lo, double hi, const std::string& why) const {
  const double v = number();
  if (!(v >= lo && v <= hi)) {
    std::ostringstream range;
    range << "expected a number in [" << lo << ", " << hi << "]" << (why.empty() ? "" : " (" + why + ")") << ", got "
          << node_.Scalar();
    fail(range.str());
  }
  return v;
}

double Field::non_negative() const {
  const double v = number();
  if (!(v >= 0.0)) fail("expected a number >= 0, got " + node_.Scalar());
  return v;
}

long long Field::integer() const {
  if (!node_.IsScalar()) fail("expected a whole number, got " + kind());
  const std::string& s = node_.Scalar();
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE) fail("expected a whole number, got " + kind());
  return v;
}

std::uint64_t Field::unsigned_integer() const {
  if (!node_.IsScalar()) fail("expected a whole number >= 0, got " + kind());
  const std::string& s = node_.Scalar();
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
  if (s.empty() || s[0] == '-' || end != s.c_str() + s.size() || errno == ERANGE)
    fail("expected a whole number >= 0, got " + kind());
  return v;
}

bool Field::boolean() const {
  bool v = false;
  if (!node_.IsScalar() || !YAML::convert<bool>::decode(node_, v)) fail("expected true or false, got " + kind());
  return v;
}

std::vector<double> Field::numbers(std::size_t n) const {
  if (!node_.IsSequence() || node_.size() != n)
    fail("expected a list of " + std::to_string(n) + " numbers, got " +
         (node_.IsSequence() ? std::to_string(node_.size()) + " values" : kind()));
  std::vector<double> v;
  for (const Field& f : items()) v.push_back(f.number());
  return v;
}

std::size_t Field::choice(std::initializer_list<const char*> choices) const {
  const std::string s = text();
  std::size_t i = 0;
  for (const char* c : choices) {
    if (s == c) return i;
    ++i;
  }
  fail("expected " + joined(choices) + ", got '" + s + "'");
}

YAML::Node load_yaml_map(const std::string& text, const std::string& file, const std::string& expected) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw SceneError(file, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) throw SceneError(file, root.Mark().is_null() ? 0 : root.Mark().line + 1, "", expected);
  return root;
}

}  // namespace spudsim
