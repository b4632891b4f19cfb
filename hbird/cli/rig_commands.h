// The bridge to a real stand (rig/rig_files.h documents the files):
//
//   hbird learn SCENARIO --state S.json --out input_001.csv
//       starts a campaign: trial 1's input (zero) and the state file.
//   hbird learn SCENARIO --state S.json --log log_001.csv --out input_002.csv
//       learns from the trial the rig flew: the next input, the state moved on.
//   hbird replay SCENARIO --input input_002.csv --out sim_002.csv
//       flies an input on the simulated stand (check it before the rig does)
//       and writes the simulated twin of the rig's log; --compare LOG sets a
//       measured trial beside it.
//
// Neither overwrites a file: an existing --out is refused.
#ifndef HBIRD_CLI_RIG_COMMANDS_H_
#define HBIRD_CLI_RIG_COMMANDS_H_

#include <iosfwd>
#include <string>
#include <vector>

#include "hbird/laws/law_registry.h"

namespace hbird {

class CommandSet;  // command_set.h

struct LearnOptions {
  std::string scenario_file;
  std::vector<std::string> overrides;
  std::string state_file;
  std::string log_file;    // empty: start a campaign
  std::string input_file;  // the next trial's input, written
  // What the law's update takes as the trial's input: "commanded" (the
  // input hbird gave; the log's torque must match it) or "log" (the torque
  // the rig logged it applied). Fixed for a campaign by its first call.
  std::string input_from = "commanded";
};

struct ReplayOptions {
  std::string scenario_file;
  std::vector<std::string> overrides;
  std::string input_file;
  std::string log_file;      // the simulated log, written
  std::string compare_file;  // a measured log to compare with (optional)
  int trial = 1;             // which trial's disturbance realisation
};

// Return an ExitCode; messages on `err`, results on `out`.
int LearnCommand(const LearnOptions& options, LawRegistry& registry,
                 std::ostream& out, std::ostream& err);
int ReplayCommand(const ReplayOptions& options, LawRegistry& registry,
                  std::ostream& out, std::ostream& err);

// `hbird learn`, `hbird replay` (command_set.h).
void AddLearnCommand(CommandSet& commands);
void AddReplayCommand(CommandSet& commands);

}  // namespace hbird

#endif  // HBIRD_CLI_RIG_COMMANDS_H_
