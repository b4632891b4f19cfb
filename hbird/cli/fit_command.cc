#include "hbird/cli/fit_command.h"

#include <filesystem>
#include <ostream>

#include "hbird/cli/command_errors.h"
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

}  // namespace hbird
