#include "hbird/cli/sweep_commands.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <ostream>

#include "hbird/base/atomic_file.h"
#include "hbird/base/interrupt_watch.h"
#include "hbird/base/shell_quote.h"
#include "hbird/cli/command_errors.h"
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

int SweepCommand(SweepOptions options, const std::string& shard_text,
                 LawRegistry& registry, std::ostream& out, std::ostream& err,
                 bool write_mat) {
  return RunReportingErrors(err, kExitRuntimeFailure, [&] {
    if (!shard_text.empty()) options.shard = ParseShard(shard_text);
    if (options.workers < 0) {
      throw ScenarioError(
          fmt::format("--jobs {}: expected an integer >= 1", options.workers));
    }
    const SweepOutcome outcome = RunSweep(options, registry, err);
    const int code = Report(outcome, options.resume_command, out, err);
    // Under the sweep's own lock (the outcome holds it until here).
    const int report_code = WriteReportsAfterRun(
        {outcome.directory,
         write_mat,
         {options.file, options.overrides},
         /*directory_already_locked=*/outcome.lock != nullptr},
        err);
    PrintReportPath(outcome.directory, out);
    return code != kExitOk ? code : report_code;
  });
}

int MergeCommand(const std::vector<std::string>& directories,
                 const std::string& output, std::ostream& out,
                 std::ostream& err, bool write_mat) {
  return RunReportingErrors(err, kExitRuntimeFailure, [&] {
    const SweepOutcome outcome = MergeSweepDirectories(directories, output);
    const int code = Report(outcome, "", out, err);
    const int report_code = WriteReportsAfterRun(
        {outcome.directory,
         write_mat,
         {},
         /*directory_already_locked=*/outcome.lock != nullptr},
        err);
    PrintReportPath(outcome.directory, out);
    return code != kExitOk ? code : report_code;
  });
}

}  // namespace hbird
