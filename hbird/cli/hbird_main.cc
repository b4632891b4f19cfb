// hbird: command-line front end. Argument parsing only; the subcommands are
// in hbird/cli/.
#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "hbird/base/version.h"
#include "hbird/cli/command_errors.h"
#include "hbird/cli/command_suggestions.h"
#include "hbird/cli/commands.h"
#include "hbird/cli/fit_command.h"
#include "hbird/cli/new_command.h"
#include "hbird/cli/paper_report.h"
#include "hbird/cli/render_command.h"
#include "hbird/cli/report_command.h"
#include "hbird/cli/rig_commands.h"
#include "hbird/cli/robust_command.h"
#include "hbird/cli/schema_command.h"
#include "hbird/cli/sweep_commands.h"
#include "hbird/laws/law_registry.h"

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
hbird::CommandWords KnownWords(const CLI::App& app) {
  hbird::CommandWords words;
  words.global_options = OptionWords(app);
  const std::function<bool(const CLI::App*)> every;  // empty: no filter
  for (const CLI::App* command : app.get_subcommands(every)) {
    words.commands[command->get_name()] = OptionWords(*command);
  }
  return words;
}

}  // namespace

int main(int argc, char** argv) {
  // MuJoCo's default warning handler prints to stdout and appends to
  // MUJOCO_LOG.TXT in the current directory, following a link planted
  // there; installed once here (the command boundary), a warning is one
  // line on stderr and no file. A warning during a trial also ends it as
  // diverged (trial/mujoco_warnings.h).
  mju_user_warning = [](const char* message) {
    std::cerr << "hbird: warning: MuJoCo: " << message << std::endl;
  };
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

  // --plugin PATH on every subcommand that reads laws; repeatable. A
  // plugin a file names (plugins:) is opened only with --allow-plugins
  // (docs/trust.md).
  std::vector<std::string> plugin_files;
  bool allow_plugins = false;
  const auto add_plugin_option = [&plugin_files,
                                  &allow_plugins](CLI::App* command) {
    command
        ->add_option("--plugin", plugin_files,
                     "Load learning laws from a plugin shared library "
                     "(repeatable)")
        ->type_name("PATH")
        ->allow_extra_args(false);
    command->add_flag("--allow-plugins", allow_plugins,
                      "Open the law plugins the files name (plugins:); "
                      "their code runs (docs/trust.md)");
  };

  CLI::App* laws =
      app.add_subcommand("laws", "List the learning laws and their settings");
  add_plugin_option(laws);

  CLI::App* learn = app.add_subcommand(
      "learn", "The rig's learning step: the next trial's input from a log");
  hbird::LearnOptions learn_options;
  learn->add_option("FILE", learn_options.scenario_file, "Scenario YAML file")
      ->required();
  learn
      ->add_option("--state", learn_options.state_file,
                   "Learning state (JSON), created by the first call")
      ->required();
  learn->add_option("--log", learn_options.log_file,
                    "The trial the rig flew (rig log CSV); omit to start");
  learn
      ->add_option("--out", learn_options.input_file,
                   "The next trial's input (CSV), must not exist")
      ->required();
  learn
      ->add_option("--input-from", learn_options.input_from,
                   "The input the law learns with: commanded (the one hbird "
                   "gave) or log (the torque the rig logged it applied); "
                   "fixed by the first call")
      ->check(CLI::IsMember({"commanded", "log"}));
  learn->add_option("--set", learn_options.overrides, kSetHelp)
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);

  add_plugin_option(learn);

  CLI::App* replay =
      app.add_subcommand("replay", "Fly an input file on the simulated stand");
  hbird::ReplayOptions replay_options;
  replay->add_option("FILE", replay_options.scenario_file, "Scenario YAML file")
      ->required();
  replay
      ->add_option("--input", replay_options.input_file,
                   "Input file (CSV, as hbird learn writes it)")
      ->required();
  replay
      ->add_option("--out", replay_options.log_file,
                   "Simulated log (rig log CSV), must not exist")
      ->required();
  replay->add_option("--compare", replay_options.compare_file,
                     "A measured rig log to compare with");
  replay
      ->add_option("--trial", replay_options.trial,
                   "Trial number whose disturbance realisation to use")
      ->check(CLI::Range(1, 1000000));
  replay->add_option("--set", replay_options.overrides, kSetHelp)
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);

  add_plugin_option(replay);

  CLI::App* robust = app.add_subcommand(
      "robust",
      "Where in the scenario's uncertainty set the law is certified to "
      "converge monotonically");
  hbird::RobustOptions robust_options;
  robust->add_option("FILE", robust_options.scenario_file, "Scenario YAML file")
      ->required();
  robust->add_option("--set", robust_options.overrides, kSetHelp)
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  robust->add_option("--json", robust_options.json_file,
                     "Also write the region as JSON to this file");
  robust->add_option("--csv", robust_options.csv_file,
                     "Also write one row per grid point as CSV to this file");
  add_plugin_option(robust);

  CLI::App* new_scenario = app.add_subcommand(
      "new", "Start a scenario of your own from a shipped one (NAME.yaml)");
  hbird::NewOptions new_options;
  new_scenario->add_option("NAME", new_options.name, "The scenario's name")
      ->required();
  new_scenario->add_option(
      "--from", new_options.from,
      "A shipped scenario's name (default paper_noilc) or a scenario file");
  new_scenario->add_option("--out", new_options.output_file,
                           "The file to write (default NAME.yaml here)");

  CLI::App* schema = app.add_subcommand(
      "schema", "List every scenario key with its type, default and unit");
  bool schema_markdown = false;
  schema->add_flag("--markdown", schema_markdown, "As a Markdown table");

  CLI::App* validate =
      app.add_subcommand("validate", "Check scenario files without running");
  std::vector<std::string> validate_files;
  std::vector<std::string> validate_overrides;
  validate->add_option("FILE", validate_files, "Scenario YAML file(s)")
      ->required();
  validate->add_option("--set", validate_overrides, kSetHelp)
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  add_plugin_option(validate);
  hbird::FeasibilityOptions validate_feasibility;
  constexpr const char* kPredictHelp =
      "Predict a law that is not u + L e (form other) by running its own "
      "update on the controller's model, for at most SECONDS of wall time";
  validate
      ->add_option("--predict-by-update",
                   validate_feasibility.predict_by_update_s, kPredictHelp)
      ->type_name("SECONDS")
      ->check(CLI::Range(0.0, 86400.0));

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
  run->add_option("--predict-by-update",
                  run_options.feasibility.predict_by_update_s, kPredictHelp)
      ->type_name("SECONDS")
      ->check(CLI::Range(0.0, 86400.0));
  add_plugin_option(run);
  bool run_render = false;
  run->add_flag("--render", run_render,
                "Also render videos of render.trials when the run is written");
  bool run_no_plots = false;
  run->add_flag("--no-plots", run_no_plots,
                "Skip the plots (convergence, tracking, error, input)");

  run->add_flag("--mat", run_options.mat,
                "Also write run.mat (MATLAB/Octave) into the run directory");

  CLI::App* render = app.add_subcommand(
      "render", "Render videos of a run directory from its recorded states");
  add_plugin_option(render);
  hbird::RenderOptions render_options;
  std::string render_layout;
  render
      ->add_option("RUN_DIR", render_options.run_directory,
                   "Run directory written by hbird run")
      ->required();
  render->add_option("--trials", render_options.trials,
                     "Trials to render, e.g. 1,16 or 1,last (default: "
                     "render.trials)");
  render
      ->add_option("--layout", render_layout,
                   "single (a video per trial) or side-by-side (two trials "
                   "in one video); default: render.layout")
      ->check(CLI::IsMember({"single", "side-by-side"}));
  render->add_option("--out", render_options.output_file,
                     "Output file (one video or still only)");
  render->add_option("--still", render_options.still_time_s,
                     "Write one PNG frame at this time (s, within the trial) "
                     "instead of a video");
  render
      ->add_option("--jobs,-j", render_options.jobs,
                   "Videos rendered at once (default: one per 2 cores; not "
                   "with --still)")
      ->check(CLI::Range(1, 256));
  render->add_flag("--quiet,-q", render_options.quiet,
                   "No progress bar (shown only when stderr is a terminal)");
  render
      ->add_option("--set", render_options.overrides,
                   "Override a setting of the run's scenario, e.g. --set "
                   "render.width_px=1280 (repeatable)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);

  CLI::App* sweep = app.add_subcommand(
      "sweep", "Run a model-mismatch sweep: many campaigns, in parallel");
  hbird::SweepOptions sweep_options;
  std::string sweep_shard;
  sweep->add_option("FILE", sweep_options.file, "Sweep YAML file")->required();
  sweep->add_option("--out", sweep_options.output_directory,
                    "Output directory (default: <output.directory>_sweep)");
  // --jobs as render has it; --workers, the first name, stays an alias.
  sweep->add_option("--jobs,-j,--workers", sweep_options.workers,
                    "Campaigns at once (default: every hardware thread)");
  sweep
      ->add_option("--shard", sweep_shard,
                   "Run only shard i of N (cases with index % N == i - 1)")
      ->type_name("i/N");
  sweep->add_flag("--resume", sweep_options.resume,
                  "Skip cases whose case file is already written");
  sweep->add_option("--set", sweep_options.overrides, kSetHelp)
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  sweep->add_flag("--quiet,-q", sweep_options.quiet, "No progress bar");
  add_plugin_option(sweep);
  bool sweep_mat = false;
  sweep->add_flag("--mat", sweep_mat,
                  "Also write sweep.mat (MATLAB/Octave) into the directory");

  CLI::App* fit = app.add_subcommand(
      "fit",
      "Fit scenario parameters (a fit: section) to a measured convergence "
      "curve");
  hbird::FitOptions fit_options;
  fit->add_option("FILE", fit_options.file,
                  "Fit YAML file (a scenario with "
                  "a fit: section)")
      ->required();
  fit->add_option("--out", fit_options.output_directory,
                  "Output directory (default: <output.directory>_fit)");
  fit->add_option("--set", fit_options.overrides, kSetHelp)
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  fit->add_flag("--quiet,-q", fit_options.quiet, "No progress bar");
  add_plugin_option(fit);

  CLI::App* merge = app.add_subcommand(
      "merge", "Combine the outputs of a sweep's shards into one table");
  std::vector<std::string> merge_directories;
  std::string merge_output;
  merge->add_option("DIR", merge_directories, "Shard output directories")
      ->required();
  merge->add_option("--out", merge_output, "Output directory")->required();
  bool merge_mat = false;
  merge->add_flag("--mat", merge_mat, "Also write sweep.mat");

  CLI::App* report = app.add_subcommand(
      "report", "Rewrite report.html of a run or sweep directory");
  hbird::ReportOptions report_options;
  report->add_option("DIR", report_options.directory, "Run or sweep directory")
      ->required();
  report->add_flag("--mat", report_options.mat,
                   "Also write run.mat or sweep.mat (MATLAB/Octave)");
  report->add_option("--sweep-file", report_options.sweep_source.file,
                     "The sweep's YAML file, for the re-run commands (a "
                     "sweep directory does not record it)");

  hbird::PaperOptions paper_options;
  // Installed, the shipped scenarios are in <prefix>/share/hbird/scenarios,
  // beside bin/hbird; from a source tree, in ./scenarios.
  {
    std::error_code error;
    const std::filesystem::path installed =
        std::filesystem::read_symlink("/proc/self/exe", error)
            .parent_path()
            .parent_path() /
        "share/hbird/scenarios";
    if (!std::filesystem::is_directory(paper_options.scenario_directory,
                                       error) &&
        std::filesystem::is_directory(installed, error)) {
      paper_options.scenario_directory = installed.string();
    }
  }
  CLI::App* paper = app.add_subcommand(
      "paper",
      "Run the paper scenarios and print Tables 3 and 4 beside the paper's");
  paper
      ->add_option("--scenarios", paper_options.scenario_directory,
                   "Directory of the paper scenarios")
      ->capture_default_str();
  paper
      ->add_option(
          "--out", paper_options.output_directory,
          "Output directory (a run per scenario, table3.csv, table4.csv)")
      ->capture_default_str();
  paper->add_flag("--quiet,-q", paper_options.quiet, "No per-trial progress");

  const std::vector<std::string> command_line(argv, argv + argc);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    if (error.get_exit_code() == 0) return app.exit(error);  // help, version
    // A misspelled command or option: the nearest known one.
    const std::optional<std::string> misspelled = hbird::MisspelledWord(
        KnownWords(app), {command_line.begin() + 1, command_line.end()});
    hbird::PrintError(
        std::cerr, misspelled.value_or(error.what()) + " (see hbird --help)");
    return hbird::kExitBadInput;
  }
  sweep_options.resume_command = hbird::ResumeCommand(command_line);

  // The one registry of this run: built-in laws and --plugin files.
  std::optional<hbird::LawRegistry> registry =
      hbird::LoadRegistry(plugin_files, {allow_plugins}, std::cerr);
  if (!registry) return hbird::kExitBadInput;
  return hbird::RunReportingErrors(
      std::cerr, hbird::kExitRuntimeFailure, [&]() -> int {
        if (laws->parsed()) {
          hbird::PrintLaws(*registry, std::cout);
          return hbird::kExitOk;
        }
        if (learn->parsed()) {
          return hbird::LearnCommand(learn_options, *registry, std::cout,
                                     std::cerr);
        }
        if (replay->parsed()) {
          return hbird::ReplayCommand(replay_options, *registry, std::cout,
                                      std::cerr);
        }
        if (robust->parsed()) {
          return hbird::RobustCommand(robust_options, *registry, std::cout,
                                      std::cerr);
        }
        if (new_scenario->parsed()) {
          return hbird::NewCommand(new_options, *registry, std::cout,
                                   std::cerr);
        }
        if (schema->parsed()) {
          hbird::PrintSchema(std::cout, schema_markdown,
                             schema_markdown ? 0 : hbird::TerminalColumns());
          return hbird::kExitOk;
        }
        if (paper->parsed()) {
          return hbird::PaperCommand(paper_options, *registry, std::cout,
                                     std::cerr);
        }
        if (validate->parsed()) {
          return hbird::ValidateCommand(validate_files, validate_overrides,
                                        *registry, std::cout, std::cerr,
                                        validate_feasibility);
        }
        if (sweep->parsed()) {
          return hbird::SweepCommand(sweep_options, sweep_shard, *registry,
                                     std::cout, std::cerr, sweep_mat);
        }
        if (fit->parsed()) {
          return hbird::FitCommand(fit_options, *registry, std::cout,
                                   std::cerr);
        }
        if (merge->parsed()) {
          return hbird::MergeCommand(merge_directories, merge_output, std::cout,
                                     std::cerr, merge_mat);
        }
        if (report->parsed()) {
          return hbird::ReportCommand(report_options, std::cout, std::cerr);
        }
        if (render->parsed()) {
          if (!render_layout.empty()) {
            render_options.layout = render_layout == "single"
                                        ? hbird::RenderLayout::kSingle
                                        : hbird::RenderLayout::kSideBySide;
          }
          render_options.laws = &*registry;
          return hbird::RenderCommand(render_options, std::cout, std::cerr);
        }
        run_options.plots = !run_no_plots;
        if (run_render) {
          // After the campaign, from the files it wrote: one replay path for
          // `run --render` and `render`.
          run_options.after_run = [&registry](const std::string& run_directory,
                                              std::ostream& out,
                                              std::ostream& err) {
            hbird::RenderOptions options;
            options.run_directory = run_directory;
            options.laws = &*registry;
            options.directory_already_locked = true;  // RunCommand holds it
            options.update_report = false;  // RunCommand writes it after
            return hbird::RenderCommand(options, out, err);
          };
        }
        return hbird::RunCommand(run_options, *registry, std::cout, std::cerr);
      });
}
