#include "hbird/cli/sweep_commands.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <ostream>

#include "hbird/base/atomic_file.h"
#include "hbird/base/interrupt_watch.h"
#include "hbird/base/shell_quote.h"
#include "hbird/cli/command_errors.h"
#include "hbird/cli/command_set.h"
#include "hbird/cli/commands.h"
#include "hbird/cli/report_command.h"
#include "hbird/plant/plant.h"
#include "hbird/scenario/scenario_file.h"

namespace hbird {
namespace {

int Report(const SweepOutcome& outcome, const std::string& resume_command,
           std::ostream& out, std::ostream& err) {
  for (const std::string& warning : outcome.warnings) {
    err << "hbird: warning: " << warning << "\n";
  }
  const std::string table =
      (std::filesystem::absolute(outcome.directory) / "sweep.csv")
          .lexically_normal()
          .string();
  out << "results: " << table << "\n";
  const std::string resume =
      resume_command.empty() ? "" : "; resume with: " + resume_command;
  if (outcome.interrupted_by != 0) {
    PrintError(
        err, fmt::format("sweep interrupted by {} after {} of {} "
                         "case(s) to run{}",
                         SignalName(outcome.interrupted_by), outcome.cases_run,
                         outcome.cases_total - outcome.cases_skipped, resume));
    return kExitRuntimeFailure;
  }
  if (outcome.cases_failed > 0) {
    PrintError(err,
               fmt::format("{} case(s) failed to run (see the error column){}",
                           outcome.cases_failed,
                           resume.empty() ? "" : resume + " (reruns them)"));
    return kExitRuntimeFailure;
  }
  return kExitOk;
}

}  // namespace

std::string ResumeCommand(const std::vector<std::string>& command_line) {
  std::vector<std::string> words = command_line;
  if (std::find(words.begin(), words.end(), "--resume") == words.end()) {
    words.push_back("--resume");
  }
  return ShellCommand(words);
}

int SweepCommand(const SweepCommandOptions& command, LawRegistry& registry,
                 std::ostream& out, std::ostream& err) {
  return RunReportingErrors(err, kExitRuntimeFailure, [&] {
    SweepOptions options = command.sweep;
    if (!command.shard.empty()) options.shard = ParseShard(command.shard);
    if (options.workers < 0) {
      throw ScenarioError(
          fmt::format("--jobs {}: expected an integer >= 1", options.workers));
    }
    const SweepOutcome outcome = RunSweep(options, registry, err);
    const int code = Report(outcome, options.resume_command, out, err);
    // Under the sweep's own lock (the outcome holds it until here).
    const int report_code = WriteReportsAfterRun(
        {outcome.directory,
         command.mat,
         {options.file, options.overrides},
         /*directory_already_locked=*/outcome.lock != nullptr},
        err);
    PrintReportPath(outcome.directory, out);
    return code != kExitOk ? code : report_code;
  });
}

int MergeCommand(const MergeOptions& options, std::ostream& out,
                 std::ostream& err) {
  return RunReportingErrors(err, kExitRuntimeFailure, [&] {
    const SweepOutcome outcome =
        MergeSweepDirectories(options.directories, options.output);
    const int code = Report(outcome, "", out, err);
    const int report_code = WriteReportsAfterRun(
        {outcome.directory,
         options.mat,
         {},
         /*directory_already_locked=*/outcome.lock != nullptr},
        err);
    PrintReportPath(outcome.directory, out);
    return code != kExitOk ? code : report_code;
  });
}

void AddSweepCommand(CommandSet& commands) {
  auto options = std::make_shared<SweepCommandOptions>();
  CLI::App* command = commands.Add(
      "sweep", "Run a model-mismatch sweep: many campaigns, in parallel",
      [options](CommandContext& context) {
        SweepCommandOptions given = *options;
        given.sweep.resume_command = ResumeCommand(context.command_line);
        return SweepCommand(given, context.laws, context.out, context.err);
      });
  SweepOptions& sweep = options->sweep;
  command->add_option("FILE", sweep.file, "Sweep YAML file")->required();
  command->add_option("-o,--out", sweep.output_directory,
                      "Output directory (default: <output.directory>_sweep)");
  // --jobs as render has it; --workers, the first name, stays an alias.
  command->add_option("--jobs,-j,--workers", sweep.workers,
                      "Campaigns at once (default: every hardware thread)");
  command
      ->add_option("--shard", options->shard,
                   "Run only shard i of N (cases with index % N == i - 1)")
      ->type_name("i/N");
  command->add_flag("--resume", sweep.resume,
                    "Skip cases whose case file is already written");
  CommandSet::AddSetOption(command, &sweep.overrides);
  command->add_flag("--quiet,-q", sweep.quiet, "No progress bar");
  commands.AddLawOptions(command);
  command->add_flag("--mat", options->mat,
                    "Also write sweep.mat (MATLAB/Octave) into the directory");
}

void AddMergeCommand(CommandSet& commands) {
  auto options = std::make_shared<MergeOptions>();
  CLI::App* command = commands.Add(
      "merge", "Combine the outputs of a sweep's shards into one table",
      [options](CommandContext& context) {
        return MergeCommand(*options, context.out, context.err);
      });
  command->add_option("DIR", options->directories, "Shard output directories")
      ->required();
  command->add_option("-o,--out", options->output, "Output directory")->required();
  command->add_flag("--mat", options->mat, "Also write sweep.mat");
}

}  // namespace hbird
