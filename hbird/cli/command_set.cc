#include "hbird/cli/command_set.h"

#include <optional>
#include <ostream>

#include "hbird/base/exit_code.h"
#include "hbird/cli/command_errors.h"
#include "hbird/cli/command_suggestions.h"
#include "hbird/cli/commands.h"

namespace hbird {
namespace {

// The option names of `command` as typed: "--render", "-q".
std::vector<std::string> OptionWords(const CLI::App& command) {
  std::vector<std::string> words;
  for (const CLI::Option* option : command.get_options()) {
    for (const std::string& name : option->get_lnames()) {
      words.push_back("--" + name);
    }
    for (const std::string& name : option->get_snames()) {
      words.push_back("-" + name);
    }
  }
  return words;
}

// Every subcommand and option the parser knows, for the suggestions.
CommandWords KnownWords(const CLI::App& app) {
  CommandWords words;
  words.global_options = OptionWords(app);
  const std::function<bool(const CLI::App*)> every;  // empty: no filter
  for (const CLI::App* command : app.get_subcommands(every)) {
    words.commands[command->get_name()] = OptionWords(*command);
  }
  return words;
}

}  // namespace

CLI::App* CommandSet::Add(const std::string& name,
                          const std::string& description,
                          CommandAction action) {
  CLI::App* command = app_.add_subcommand(name, description);
  commands_.emplace_back(command, std::move(action));
  return command;
}

void CommandSet::AddLawOptions(CLI::App* command) {
  command
      ->add_option("--plugin", plugin_files_,
                   "Load learning laws from a plugin shared library "
                   "(repeatable)")
      ->type_name("PATH")
      ->allow_extra_args(false);
  command->add_flag("--allow-plugins", allow_plugins_,
                    "Open the law plugins the files name (plugins:); "
                    "their code runs (docs/trust.md)");
}

void CommandSet::AddSetOption(CLI::App* command,
                              std::vector<std::string>* overrides,
                              const std::string& help) {
  command->add_option("--set", *overrides, help)
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
}

int CommandSet::Run(int argc, char** argv, std::ostream& out,
                    std::ostream& err) {
  const std::vector<std::string> command_line(argv, argv + argc);
  try {
    app_.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    if (error.get_exit_code() == 0) return app_.exit(error);  // help, version
    const std::optional<std::string> misspelled = MisspelledWord(
        KnownWords(app_), {command_line.begin() + 1, command_line.end()});
    PrintError(err, misspelled.value_or(error.what()) + " (see hbird --help)");
    return kExitBadInput;
  }
  // The one registry of this run: built-in laws and --plugin files.
  std::optional<LawRegistry> registry =
      LoadRegistry(plugin_files_, {allow_plugins_}, err);
  if (!registry) return kExitBadInput;
  CommandContext context{*registry, out, err, command_line};
  return RunReportingErrors(err, kExitRuntimeFailure, [&]() -> int {
    for (auto& [command, action] : commands_) {
      if (command->parsed()) return action(context);
    }
    return kExitBadInput;  // unreachable: require_subcommand(1)
  });
}

}  // namespace hbird
