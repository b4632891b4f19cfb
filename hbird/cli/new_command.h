// `hbird new NAME [--from SCENARIO] [--out FILE]`: a scenario of one's own,
// started from a shipped one (its comments kept), that runs from any
// directory: the stand model is found by name (scenario/shipped_files.h),
// not by a path of the machine that wrote it.
#ifndef HBIRD_CLI_NEW_COMMAND_H_
#define HBIRD_CLI_NEW_COMMAND_H_

#include <iosfwd>
#include <string>

#include "hbird/laws/law_registry.h"

namespace hbird {

class CommandSet;  // command_set.h

struct NewOptions {
  std::string name;                  // the new scenario's name (and file stem)
  std::string from = "paper_noilc";  // a shipped scenario's name, or a file
  std::string output_file;           // default: NAME.yaml here
};

// Writes the scenario (never over an existing file), reads it back as `run`
// would, and prints its path and the commands to go on with. Bad input
// (a name that cannot be a file name, an unknown --from, an existing file)
// is one line and kExitBadInput.
int NewCommand(const NewOptions& options, LawRegistry& registry,
               std::ostream& out, std::ostream& err);

// `hbird new` (command_set.h).
void AddNewCommand(CommandSet& commands);

}  // namespace hbird

#endif  // HBIRD_CLI_NEW_COMMAND_H_
