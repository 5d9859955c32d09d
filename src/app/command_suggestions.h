#pragma once
// A mistyped option or command gets the nearest real one named: CLI11 2.1 (Debian's) only says "The
// following argument was not expected: --quite", so this adds "did you mean --quiet?", as git and cargo do.
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace spudsim {

// The name in `names` closest to `typed` by edit distance, if within a third of its length (at least 2
// edits); "" if none is. Ties go to the first.
std::string nearest_name(const std::string& typed, const std::vector<std::string>& names);

// CLI11's failure message, followed by a line "did you mean X?" for each unexpected argument with a
// near name: among the options of the command it was given to, or among the commands.
std::string failure_with_suggestion(const CLI::App* app, const CLI::Error& error);

}  // namespace spudsim
