// hbird: command-line front end. Argument parsing only; the subcommands are
// in hbird/commands.h.
#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <string>
#include <vector>

#include "hbird/commands.h"
#include "hbird/law_registry.h"
#include "hbird/version.h"

int main(int argc, char** argv) {
  CLI::App app{
      "hbird: MuJoCo testbench for iterative learning control of a quadrotor "
      "on a test stand"};
  app.name("hbird");
  app.set_version_flag(
      "--version",
      fmt::format("hbird {} (MuJoCo {})", hbird::kVersion, mj_versionString()));
  app.require_subcommand(1);

  constexpr const char* kSetHelp =
      "Override a scenario setting, e.g. --set law.settings.beta=0.1 or "
      "--set plant.com_offset_m=[0,0,-0.01] (value is YAML; repeatable)";

  CLI::App* laws =
      app.add_subcommand("laws", "List the learning laws and their settings");

  CLI::App* validate =
      app.add_subcommand("validate", "Check scenario files without running");
  std::vector<std::string> validate_files;
  std::vector<std::string> validate_overrides;
  validate->add_option("FILE", validate_files, "Scenario YAML file(s)")
      ->required();
  validate->add_option("--set", validate_overrides, kSetHelp)
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);

  CLI::App* run = app.add_subcommand("run", "Run a scenario's campaign");
  hbird::RunOptions run_options;
  run->add_option("FILE", run_options.scenario_file, "Scenario YAML file")
      ->required();
  run->add_option("--out", run_options.output_directory,
                  "Output directory (default: output.directory, "
                  "runs/<name>)");
  run->add_option("--set", run_options.overrides, kSetHelp)
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  run->add_flag("--quiet,-q", run_options.quiet, "No per-trial progress");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    if (error.get_exit_code() == 0) return app.exit(error);  // help, version
    std::cerr << "hbird: error: " << error.what() << " (see hbird --help)\n";
    return hbird::kExitBadInput;
  }

  try {
    if (laws->parsed()) {
      hbird::PrintLaws(hbird::LawRegistry::Builtin(), std::cout);
      return hbird::kExitOk;
    }
    if (validate->parsed()) {
      return hbird::ValidateCommand(validate_files, validate_overrides,
                                    std::cout, std::cerr);
    }
    return hbird::RunCommand(run_options, std::cout, std::cerr);
  } catch (const std::exception& error) {
    std::cerr << "hbird: error: " << error.what() << "\n";
    return hbird::kExitRuntimeFailure;
  }
}
