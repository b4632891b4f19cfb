#include "hbird/cli/fit_command.h"

#include <filesystem>
#include <memory>
#include <ostream>

#include "hbird/cli/command_errors.h"
#include "hbird/cli/command_set.h"
#include "hbird/cli/commands.h"
#include "hbird/fit/fit_runner.h"
#include "hbird/fit/fit_spec.h"

namespace hbird {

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
    const FitResult result =
        RunFit(spec, registry, err, options.quiet, options.workers);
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
  commands.AddLawOptions(command);
}

}  // namespace hbird
