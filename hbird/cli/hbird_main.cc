// hbird: the command-line front end. Each subcommand's file adds its own
// options and action (command_set.h); this file only lists them, in the
// order a user meets them, and installs MuJoCo's message handlers.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "hbird/base/version.h"
#include "hbird/cli/command_set.h"
#include "hbird/cli/commands.h"
#include "hbird/cli/fit_command.h"
#include "hbird/cli/identify_command.h"
#include "hbird/cli/new_command.h"
#include "hbird/cli/paper_report.h"
#include "hbird/cli/render_command.h"
#include "hbird/cli/report_command.h"
#include "hbird/cli/rig_commands.h"
#include "hbird/cli/robust_command.h"
#include "hbird/cli/schema_command.h"
#include "hbird/cli/sweep_commands.h"
#include "hbird/plant/mujoco_messages.h"

int main(int argc, char** argv) {
  // Once, here at the command boundary: a MuJoCo error is an exception (one
  // sweep case fails, not the process) and a warning one line on stderr.
  hbird::InstallMujocoMessageHandlers();
  CLI::App app{
      "hbird: MuJoCo testbench for iterative learning control of a quadrotor "
      "on a test stand"};
  app.name("hbird");
  app.set_version_flag("--version",
                       fmt::format("hbird {} (MuJoCo {})", hbird::kVersion,
                                   hbird::MujocoVersion()));
  app.require_subcommand(1);

  // `hbird --help` lists the commands in this order: the workflow.
  hbird::CommandSet commands(app);
  hbird::AddNewCommand(commands);
  hbird::AddSchemaCommand(commands);
  hbird::AddValidateCommand(commands);
  hbird::AddRunCommand(commands);
  hbird::AddReportCommand(commands);
  hbird::AddRenderCommand(commands);
  hbird::AddSweepCommand(commands);
  hbird::AddMergeCommand(commands);
  hbird::AddRobustCommand(commands);
  hbird::AddIdentifyCommand(commands);
  hbird::AddFitCommand(commands);
  hbird::AddPaperCommand(commands);
  hbird::AddLawsCommand(commands);
  hbird::AddLearnCommand(commands);
  hbird::AddReplayCommand(commands);
  return commands.Run(argc, argv, std::cout, std::cerr);
}
