#include "hbird/cli/fit_command.h"

#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <ostream>

#include "hbird/base/atomic_file.h"
#include "hbird/base/shell_quote.h"
#include "hbird/cli/command_errors.h"
#include "hbird/cli/command_set.h"
#include "hbird/cli/commands.h"
#include "hbird/fit/fit_runner.h"
#include "hbird/fit/fit_slurm_script.h"
#include "hbird/fit/fit_spec.h"
#include "hbird/fit/fit_tasks.h"

namespace hbird {
namespace {

namespace fs = std::filesystem;

std::string FitAbsolutePath(const std::string& path) {
  return fs::absolute(path).lexically_normal().string();
}

ExitCode EmitSlurm(const FitOptions& options, const FitSpec& spec,
                   const std::string& directory, std::ostream& out) {
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  if (error) {
    throw OutputError("--emit-slurm: cannot find the hbird executable: " +
                      error.message());
  }
  FitSlurmJob job;
  job.hbird = self.string();
  job.fit_file = FitAbsolutePath(options.file);
  job.overrides = options.overrides;
  job.holdout_trials = options.holdout_trials;
  job.allow_underdetermined = options.allow_underdetermined;
  job.directory = FitAbsolutePath(directory);
  job.starts = spec.starts;
  job.replicas = spec.bootstrap_replicas;
  job.merge_cpus = options.workers;
  const std::string submit = WriteFitSlurmScripts(job);
  out << fmt::format(
      "slurm scripts: {} start task(s), {} replica task(s), then the merge "
      "({} CPU(s))\nsubmit with: bash {}\n",
      job.starts, job.replicas, job.merge_cpus, ShellQuote(submit));
  return kExitOk;
}

ExitCode RunTask(const FitOptions& options, const FitSpec& spec,
                 LawRegistry& registry, const std::string& directory,
                 std::ostream& out, std::ostream& err) {
  const FitTask task = ParseFitTask(options.task, spec);
  OptimisationOutcome outcome;
  if (task.kind == FitTask::Kind::kStart) {
    outcome = RunFitStart(spec, registry, task.number - 1, err, options.quiet);
  } else {
    outcome =
        RunFitReplica(spec, registry,
                      ReadFitTaskFiles(directory, spec, FitTask::Kind::kStart),
                      task.number - 1, err, options.quiet);
  }
  WriteFitTaskFile(directory, spec, task, outcome);
  out << fmt::format("task {}: objective {:.6g} after {} campaigns ({})\n",
                     options.task, outcome.best.objective, outcome.evaluations,
                     outcome.stop_reason);
  out << "written: " << FitAbsolutePath(FitTaskPath(directory, task)) << "\n";
  return kExitOk;
}

}  // namespace

int FitCommand(const FitOptions& options, LawRegistry& registry,
               std::ostream& out, std::ostream& err) {
  return RunReportingErrors(err, kExitRuntimeFailure, [&] {
    FitSpec spec = LoadFitSpec(options.file, options.overrides, registry);
    HoldOutTrials(spec, options.holdout_trials);
    if (options.allow_underdetermined) spec.allow_underdetermined = true;
    CheckFitIsPosed(spec);  // before the output directory is touched
    std::string directory = options.output_directory;
    if (directory.empty()) {
      std::vector<double> starts;
      for (const FitParameter& p : spec.parameters) starts.push_back(p.start);
      directory = FitScenario(spec, starts, registry).output.directory + "_fit";
    }
    if ((options.task.empty() ? 0 : 1) + (options.merge_tasks ? 1 : 0) +
            (options.emit_slurm ? 1 : 0) >
        1) {
      throw UsageError(
          "--task, --merge-tasks and --emit-slurm: expected at most one");
    }
    if (options.emit_slurm) return EmitSlurm(options, spec, directory, out);
    if (!options.task.empty()) {
      return RunTask(options, spec, registry, directory, out, err);
    }
    FitResult result;
    if (options.merge_tasks) {
      // Starts first: a missing start is named before any replica.
      std::vector<OptimisationOutcome> starts =
          ReadFitTaskFiles(directory, spec, FitTask::Kind::kStart);
      std::vector<OptimisationOutcome> replicas =
          ReadFitTaskFiles(directory, spec, FitTask::Kind::kReplica);
      result = FinishFit(spec, registry, std::move(starts), std::move(replicas),
                         err, options.quiet, options.workers);
    } else {
      result = RunFit(spec, registry, err, options.quiet, options.workers);
    }
    WriteFitResults(spec, result, directory);
    out << FitSummaryText(spec, result);
    out << "fitted scenario: "
        << (std::filesystem::absolute(directory) / "fitted.yaml")
               .lexically_normal()
               .string()
        << "\n";
    if (!result.best.failure.empty()) return kExitRuntimeFailure;
    return kExitOk;
  });
}

void AddFitCommand(CommandSet& commands) {
  auto options = std::make_shared<FitOptions>();
  CLI::App* command = commands.Add(
      "fit",
      "Fit scenario parameters (a fit: section) to a measured convergence "
      "curve",
      [options](CommandContext& context) {
        return FitCommand(*options, context.laws, context.out, context.err);
      });
  command
      ->add_option("FILE", options->file,
                   "Fit YAML file (a scenario with a fit: section)")
      ->required();
  command->add_option("-o,--out", options->output_directory,
                      "Output directory (default: <output.directory>_fit)");
  CommandSet::AddSetOption(command, &options->overrides);
  command->add_flag("--quiet,-q", options->quiet, "No progress bar");
  command
      ->add_option("--jobs,-j", options->workers,
                   "Campaigns at once: starts, bootstrap replicas and the "
                   "Jacobian's (default 1; the result is the same for any)")
      ->check(CLI::Range(1, 256));
  command
      ->add_option("--holdout-trials", options->holdout_trials,
                   "Target trials left out of the objective and predicted "
                   "(with fit.target.holdout_trials)")
      ->delimiter(',')
      ->type_name("TRIAL,...");
  command->add_flag("--allow-underdetermined", options->allow_underdetermined,
                    "Fit at least as many parameters as fitted ratios "
                    "(refused otherwise: the data cannot determine them)");
  command
      ->add_option("--task", options->task,
                   "Run one start or bootstrap replica of the fit alone "
                   "(start:I or replica:I, from 1; replicas after every "
                   "start) into <out>/fit_tasks/")
      ->type_name("KIND:I");
  command->add_flag("--merge-tasks", options->merge_tasks,
                    "Finish the fit from every task's outcome in "
                    "<out>/fit_tasks/ (fit.json as without tasks)");
  command->add_flag("--emit-slurm", options->emit_slurm,
                    "Write Slurm scripts into <out>/slurm/ that run the "
                    "starts and replicas as array tasks and merge them "
                    "(-j: the merge's CPUs); nothing is run");
  commands.AddLawOptions(command);
}

}  // namespace hbird
