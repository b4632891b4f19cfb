// `hbird fit FILE`: fits the scenario parameters a fit file names to its
// target curve (hbird/fit/fit_runner.h), prints the fitted values, which of
// them the data does not pin down and the residual per trial, and writes
// the fitted scenario. Never throws (see commands.h for the exit codes).
#ifndef HBIRD_CLI_FIT_COMMAND_H_
#define HBIRD_CLI_FIT_COMMAND_H_

#include <iosfwd>
#include <string>
#include <vector>

#include "hbird/laws/law_registry.h"

namespace hbird {

class CommandSet;  // command_set.h

struct FitOptions {
  std::string file;
  std::vector<std::string> overrides;  // --set, before every candidate's
  std::string output_directory;        // empty: <output.directory>_fit
  bool quiet = false;                  // no progress bar
  int workers = 1;                     // -j: starts and replicas in parallel
  std::vector<int> holdout_trials;     // --holdout-trials
  bool allow_underdetermined = false;  // --allow-underdetermined
  // As separate processes (fit_tasks.h): run one task ("start:I",
  // "replica:I"), merge every task's outcome, or write the Slurm scripts
  // that do both (fit_slurm_script.h). At most one of the three.
  std::string task;          // --task
  bool merge_tasks = false;  // --merge-tasks
  bool emit_slurm = false;   // --emit-slurm
};

int FitCommand(const FitOptions& options, LawRegistry& registry,
               std::ostream& out, std::ostream& err);

// `hbird fit` (command_set.h).
void AddFitCommand(CommandSet& commands);

}  // namespace hbird

#endif  // HBIRD_CLI_FIT_COMMAND_H_
