// The subcommands of `hbird`: each command's file adds its own subcommand,
// options and action (Add...Command), and main runs whichever was parsed,
// with the law registry built and errors reported in one place. Not
// installed: it is the executable's, and CLI11 is a build-only dependency.
#ifndef HBIRD_CLI_COMMAND_SET_H_
#define HBIRD_CLI_COMMAND_SET_H_

#include <CLI/CLI.hpp>
#include <functional>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "hbird/laws/law_registry.h"

namespace hbird {

// What a command's action is given once the command line is parsed.
struct CommandContext {
  LawRegistry& laws;  // built-in laws and every --plugin file
  std::ostream& out;
  std::ostream& err;
  const std::vector<std::string>& command_line;  // argv, as typed
};

// Returns an ExitCode (base/exit_code.h).
using CommandAction = std::function<int(CommandContext&)>;

inline constexpr const char* kSetOptionHelp =
    "Override a scenario setting, e.g. --set law.settings.beta=0.1 or "
    "--set plant.com_offset_m=[0,0,-0.01] (value is YAML; repeatable)";

class CommandSet {
 public:
  explicit CommandSet(CLI::App& app) : app_(app) {}

  // A subcommand whose `action` runs when it is the one on the command
  // line; `hbird --help` lists them in the order they are added.
  CLI::App* Add(const std::string& name, const std::string& description,
                CommandAction action);

  // --plugin PATH (repeatable) and --allow-plugins on a command that reads
  // laws: a plugin a file names (plugins:) is opened only with
  // --allow-plugins (docs/trust.md).
  void AddLawOptions(CLI::App* command);

  // --set KEY=VALUE, repeatable, in order.
  static void AddSetOption(CLI::App* command,
                           std::vector<std::string>* overrides,
                           const std::string& help = kSetOptionHelp);

  // Parses the command line, builds the law registry and runs the parsed
  // command, reporting what it throws at the boundary (command_errors.h).
  // A misspelled command or option gets the nearest known one. Returns the
  // process's exit code.
  int Run(int argc, char** argv, std::ostream& out, std::ostream& err);

 private:
  CLI::App& app_;
  std::vector<std::string> plugin_files_;
  bool allow_plugins_ = false;
  std::vector<std::pair<CLI::App*, CommandAction>> commands_;
};

}  // namespace hbird

#endif  // HBIRD_CLI_COMMAND_SET_H_
