#include "app/command_suggestions.h"

#include <algorithm>

namespace spudsim {

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitute = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitute});
    }
  }
  return row[b.size()];
}

// The command a parse stopped in: the deepest subcommand given.
const CLI::App* deepest_command(const CLI::App* app) {
  while (!app->get_subcommands().empty()) app = app->get_subcommands().front();
  return app;
}

}  // namespace

std::string nearest_name(const std::string& typed, const std::vector<std::string>& names) {
  const std::size_t allowed = std::max<std::size_t>(2, typed.size() / 3);
  std::string best;
  std::size_t best_distance = allowed + 1;
  for (const std::string& name : names) {
    const std::size_t d = edit_distance(typed, name);
    if (d < best_distance) {
      best = name;
      best_distance = d;
    }
  }
  return best;
}

std::string failure_with_suggestion(const CLI::App* app, const CLI::Error& error) {
  std::string text = CLI::FailureMessage::simple(app, error);
  const CLI::App* command = deepest_command(app);
  std::vector<std::string> options, commands;
  for (const CLI::Option* o : command->get_options())
    for (const std::string& name : o->get_lnames()) options.push_back("--" + name);
  for (const CLI::App* sub : command->get_subcommands([](const CLI::App*) { return true; }))
    commands.push_back(sub->get_name());
  for (const std::string& token : app->remaining(true)) {
    const bool is_option = token.size() > 1 && token[0] == '-';
    const std::string typed = token.substr(0, token.find('='));  // --quite=1: the name only
    const std::string near = nearest_name(typed, is_option ? options : commands);
    if (!near.empty() && near != typed) text += "did you mean " + near + " (not " + typed + ")?\n";
  }
  return text;
}

}  // namespace spudsim
