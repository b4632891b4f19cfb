// `hbird sweep` and `hbird merge` as functions (see commands.h for the exit
// codes). Never throw.
#ifndef HBIRD_CLI_SWEEP_COMMANDS_H_
#define HBIRD_CLI_SWEEP_COMMANDS_H_

#include <iosfwd>
#include <string>
#include <vector>

#include "hbird/sweep/sweep_runner.h"

namespace hbird {

// The command line that resumes a sweep started by `command_line` (argv as
// typed): the same words, shell-quoted, with --resume added if missing. The
// output directory is the same one (the same --out, or the same default).
std::string ResumeCommand(const std::vector<std::string>& command_line);

// `shard_text` is --shard's "i/N" (empty: the whole sweep). Both write
// report.html into the sweep directory, and sweep.mat if `write_mat`.
int SweepCommand(SweepOptions options, const std::string& shard_text,
                 LawRegistry& registry, std::ostream& out, std::ostream& err,
                 bool write_mat = false);

int MergeCommand(const std::vector<std::string>& directories,
                 const std::string& output, std::ostream& out,
                 std::ostream& err, bool write_mat = false);

}  // namespace hbird

#endif  // HBIRD_CLI_SWEEP_COMMANDS_H_
