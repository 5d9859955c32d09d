#pragma once
// The one exception a bad scene file raises. Its message always names the scene file, where in it the
// problem is ("line N", or the --set override that supplied the value), the key path
// (e.g. "templates.round.spheres[2]") and what was expected, so a user can fix the file without a debugger.
#include <stdexcept>
#include <string>

namespace spudsim {

class SceneError : public std::runtime_error {
 public:
  // line: 1-based, 0 when unknown (e.g. a YAML file that cannot be opened). origin: set instead of a line
  // when the value came from the command line ("--set simulation.dt=1e-5"). key: may be empty (syntax error).
  SceneError(std::string file, int line, std::string key, const std::string& what, std::string origin = "");

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }
  const std::string& origin() const { return origin_; }
  // The same error with `note` after its text (the file, line and key kept).
  SceneError with_note(const std::string& note) const;

 private:
  std::string detail_;  // the `what` given, without the file, line and key
  std::string file_;
  int line_;
  std::string key_;
  std::string origin_;
};

}  // namespace spudsim
