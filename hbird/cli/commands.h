// The command-line subcommands (hbird laws / validate / run) as functions of
// their options and output streams, so tests can call them without a
// process. hbird_main.cc only parses arguments and calls these.
#ifndef HBIRD_CLI_COMMANDS_H_
#define HBIRD_CLI_COMMANDS_H_

#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "hbird/base/exit_code.h"
#include "hbird/laws/law_registry.h"
#include "hbird/scenario/scenario.h"
#include "hbird/trial/campaign.h"
#include "hbird/trial/feasibility.h"

namespace hbird {

class CommandSet;  // command_set.h

// Every law with its summary and settings (key, default, description).
void PrintLaws(const LawRegistry& registry, std::ostream& out);

// What reading the scenario noted (Scenario::notes), one "hbird: note:"
// line each.
void PrintNotes(const Scenario& scenario, std::ostream& err);

// Checks each file (with the same overrides) as deeply as `run` or `sweep`
// would before flying: the scenario and its size limits, a sweep file's
// every case, the MJCF compiled, the render camera, the law reset on the
// controller's model. "FILE: ok (...)" on `out` and the run's warnings on
// `err`, or "hbird: error: <one line>" on `err`. kExitBadInput if any file
// is bad.
struct ValidateOptions {
  std::vector<std::string> files;      // scenario, sweep or fit files
  std::vector<std::string> overrides;  // --set, applied to each file
  // How the prediction before trial 1 is made (as `run`'s).
  FeasibilityOptions feasibility;  // --predict-by-update
};
int ValidateCommand(const ValidateOptions& options, LawRegistry& registry,
                    std::ostream& out, std::ostream& err);

// Builds the registry of a run: the built-in laws plus every `--plugin`
// file, in order, with `consent` for the plugins files name (plugin_consent.h).
// On a bad plugin prints "hbird: error: <one line>" on `err` and returns
// nullopt (exit kExitBadInput).
std::optional<LawRegistry> LoadRegistry(const std::vector<std::string>& plugins,
                                        PluginConsent consent,
                                        std::ostream& err);

struct RunOptions {
  std::string scenario_file;
  std::vector<std::string> overrides;  // --set key=value, in order
  std::string output_directory;        // --out; empty: output.directory
  bool quiet = false;                  // no per-trial progress lines
  bool plots = true;  // convergence.png, tracking.png, input.png (gnuplot)
  bool mat = false;   // also run.mat (report.html is always written)
  FeasibilityOptions feasibility;  // --predict-by-update
  // Called with the run directory once the campaign has written it, e.g. to
  // render videos (`hbird run --render`; rendering lives outside this
  // library), while this command still holds the directory's lock.
  // Returns an ExitCode.
  std::function<int(const std::string& run_directory, std::ostream& out,
                    std::ostream& err)>
      after_run;
};

// Same signature as RunCampaign (tests substitute a fake).
using CampaignRunner = std::function<CampaignResult(
    const Scenario&, const LawRegistry&, const TrialObserver&)>;

// Loads the scenario (a sweep file is refused: bad input), locks the output
// directory (directory_lock.h; busy: kExitRuntimeFailure), runs the
// campaign and writes the run directory as trials finish; the first
// trial's results move an earlier run's aside (previous_results.h).
// Plugins the scenario lists are loaded into `registry`; their paths and
// SHA-256 go into summary.json's provenance. Progress and errors on `err`
// ("hbird: error: ..."), the results path on `out`. Never throws; returns
// an ExitCode.
int RunCommand(const RunOptions& options, LawRegistry& registry,
               std::ostream& out, std::ostream& err,
               const CampaignRunner& campaign = RunCampaign);

// `hbird laws`, `hbird validate`, `hbird run` (command_set.h).
void AddLawsCommand(CommandSet& commands);
void AddValidateCommand(CommandSet& commands);
void AddRunCommand(CommandSet& commands);

}  // namespace hbird

#endif  // HBIRD_CLI_COMMANDS_H_
