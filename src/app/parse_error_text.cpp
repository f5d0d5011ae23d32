#include "app/parse_error_text.h"

#include <vector>

#include "core/nearest_name.h"

namespace shutter {

namespace {

// The deepest command the parse reached: "shutter analyze wheel" reaches wheel.
const CLI::App& deepest_command(const CLI::App& app) {
  const CLI::App* command = &app;
  for (;;) {
    const auto chosen = command->get_subcommands();
    if (chosen.empty()) return *command;
    command = chosen.front();
  }
}

std::vector<std::string> option_names(const CLI::App& command) {
  std::vector<std::string> names;
  for (const CLI::Option* option : command.get_options()) {
    for (const auto& name : option->get_lnames()) names.push_back("--" + name);
  }
  return names;
}

std::vector<std::string> command_names(const CLI::App& command) {
  std::vector<std::string> names;
  for (const CLI::App* sub : command.get_subcommands({})) names.push_back(sub->get_name());
  return names;
}

std::string list(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

std::string unexpected_text(const CLI::App& command) {
  const std::string where = command.get_parent() ? command.get_name() + ": " : "";
  const auto extras = command.remaining();
  for (const auto& word : extras) {
    if (word.starts_with("--")) {
      const std::string name = word.substr(0, word.find('='));
      return where + "unknown option " + name + did_you_mean(name, option_names(command));
    }
  }
  if (!extras.empty() && !command.get_subcommands({}).empty()) {
    return where + "unknown command " + extras.front() +
           did_you_mean(extras.front(), command_names(command));
  }
  return where + "unexpected argument " + (extras.empty() ? std::string() : extras.front());
}

}  // namespace

std::string parse_error_text(const CLI::App& app, const CLI::ParseError& error) {
  const CLI::App& command = deepest_command(app);
  if (dynamic_cast<const CLI::ExtrasError*>(&error)) return unexpected_text(command);
  const auto commands = command_names(command);
  if (dynamic_cast<const CLI::RequiredError*>(&error) && !commands.empty()) {
    const std::string where = command.get_parent() ? command.get_name() + ": " : "";
    const auto extras = command.remaining();
    if (!extras.empty() && !extras.front().starts_with("-")) {
      return where + "unknown command " + extras.front() + did_you_mean(extras.front(), commands) +
             " (commands: " + list(commands) + ")";
    }
    return where + "give a command: " + list(commands);
  }
  return error.what();
}

}  // namespace shutter
