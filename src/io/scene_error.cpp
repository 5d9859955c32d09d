#include "io/scene_error.h"

namespace spudsim {

namespace {

// "<file>: line <N>: <key>: <what>", with the parts that are unknown left out.
std::string format(const std::string& file, int line, const std::string& key, const std::string& what,
                   const std::string& origin) {
  std::string m = file;
  if (!origin.empty()) {
    m += ": " + origin;
  } else if (line > 0) {
    m += ": line " + std::to_string(line);
  }
  if (!key.empty()) m += ": " + key;
  return m + ": " + what;
}

}  // namespace

SceneError::SceneError(std::string file, int line, std::string key, const std::string& what, std::string origin)
    : std::runtime_error(format(file, line, key, what, origin)),
      detail_(what),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)),
      origin_(std::move(origin)) {}

SceneError SceneError::with_note(const std::string& note) const {
  return SceneError(file_, line_, key_, detail_ + note, origin_);
}

}  // namespace spudsim
