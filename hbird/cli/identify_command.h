// `hbird identify SOURCE... -o FILE`: the controller's lifted model
// estimated from trial records (ilc/markov_identification.h), written as
// the file a scenario's `controller_model: {source: identified, file: FILE}`
// reads (scenario/identified_model_file.h, docs/identify.md).
//
// SOURCE is one run directory (its trial_NNN.csv: the requested torque as
// input, the measured angles as output) or two or more rig logs in the
// `hbird learn` format (docs/rig.md: the applied torque and the measured
// angles). Trials must differ in their input: the estimate is from the
// differences to the first trial, so a free response and any disturbance
// that repeats every trial cancel.
#ifndef HBIRD_CLI_IDENTIFY_COMMAND_H_
#define HBIRD_CLI_IDENTIFY_COMMAND_H_

#include <iosfwd>
#include <string>
#include <vector>

#include "hbird/laws/law_registry.h"

namespace hbird {

class CommandSet;  // command_set.h

// Relative to the mean diagonal of Phi^T Phi (markov_identification.h):
// a direction whose singular value is 1e-4 of the mean one is shrunk by
// half, a better-excited one hardly at all (by 1e-8 / (s / s_mean)^2), so
// only directions the records barely excite are pulled to zero.
inline constexpr double kDefaultIdentificationRidge = 1e-8;

struct IdentifyOptions {
  std::vector<std::string> sources;  // a run directory, or rig logs
  std::string output_file;           // -o
  bool overwrite = false;            // replace an existing -o
  double ridge = kDefaultIdentificationRidge;
  int blocks = 0;  // truncation M of the impulse response; 0: N
  // One per output channel; empty: 1 each (a torque held over a sample
  // moves the angle within that sample).
  std::vector<int> relative_degrees;
  // Rig logs only (a run directory has its scenario's).
  double sample_period_s = 0.0;
  int samples = 0;                        // N
  std::vector<std::string> command_line;  // for provenance
};

// Bad input (a missing or malformed record, too few trials, an -o that
// exists) is one line naming the file and what was expected, kExitBadInput;
// nothing is written then.
int IdentifyCommand(const IdentifyOptions& options, LawRegistry& registry,
                    std::ostream& out, std::ostream& err);

// `hbird identify` (command_set.h).
void AddIdentifyCommand(CommandSet& commands);

}  // namespace hbird

#endif  // HBIRD_CLI_IDENTIFY_COMMAND_H_
