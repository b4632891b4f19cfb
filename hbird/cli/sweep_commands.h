// `hbird sweep` and `hbird merge` as functions (see commands.h for the exit
// codes). Never throw.
#ifndef HBIRD_CLI_SWEEP_COMMANDS_H_
#define HBIRD_CLI_SWEEP_COMMANDS_H_

#include <iosfwd>
#include <string>
#include <vector>

#include "hbird/sweep/sweep_runner.h"

namespace hbird {

class CommandSet;  // command_set.h

// The command line that resumes a sweep started by `command_line` (argv as
// typed): the same words, shell-quoted, with --resume added if missing. The
// output directory is the same one (the same --out, or the same default).
std::string ResumeCommand(const std::vector<std::string>& command_line);

// What `hbird sweep` is given: the sweep's own options, --shard's "i/N"
// (empty: the whole sweep) and --mat.
struct SweepCommandOptions {
  SweepOptions sweep;
  std::string shard;
  bool mat = false;  // also sweep.mat
};

// What `hbird merge` is given.
struct MergeOptions {
  std::vector<std::string> directories;  // the shards' output directories
  std::string output;                    // --out
  bool mat = false;                      // also sweep.mat
};

// Both write report.html into the sweep directory (and sweep.mat if asked).
int SweepCommand(const SweepCommandOptions& options, LawRegistry& registry,
                 std::ostream& out, std::ostream& err);
int MergeCommand(const MergeOptions& options, std::ostream& out,
                 std::ostream& err);

// `hbird sweep`, `hbird merge` (command_set.h).
void AddSweepCommand(CommandSet& commands);
void AddMergeCommand(CommandSet& commands);

}  // namespace hbird

#endif  // HBIRD_CLI_SWEEP_COMMANDS_H_
