// `hbird fit`'s starts and bootstrap replicas as separate processes, for a
// study too large for one machine's threads (a Slurm array,
// docs/how-to/fitting.md): which task a process runs (`--task start:I`,
// `--task replica:I`, 1-based as array task ids are), each outcome in its
// own file under DIRECTORY/fit_tasks/ (written atomically; tasks of one fit
// run at once, so none takes the directory's lock), and the files read back
// for the merge (`--merge-tasks`, FinishFit), whose fit.json is the one a
// run on threads writes. A replica starts from the starts' optimum, so the
// replicas run after every start. Doubles are stored as hexadecimal floats:
// read back to the bit.
#ifndef HBIRD_FIT_FIT_TASKS_H_
#define HBIRD_FIT_FIT_TASKS_H_

#include <string>
#include <string_view>
#include <vector>

#include "hbird/base/error_kinds.h"
#include "hbird/fit/fit_runner.h"
#include "hbird/fit/fit_spec.h"

namespace hbird {

// A task word, or task files that are missing, unreadable or of another
// fit: bad input (exit 1).
class FitTaskError : public InputError {
 public:
  using InputError::InputError;
};

struct FitTask {
  enum class Kind { kStart, kReplica };
  Kind kind = Kind::kStart;
  int number = 1;  // 1-based
};

// "start:I" or "replica:I" (I >= 1 and at most the fit's starts or
// replicas). Throws FitTaskError naming `--task` and what was expected.
FitTask ParseFitTask(std::string_view text, const FitSpec& spec);

// DIRECTORY/fit_tasks/start_001.json, replica_001.json, ...
std::string FitTaskPath(const std::string& directory, const FitTask& task);

// What decides every task's outcome: the fit file as read, its --set
// overrides, held-out trials and --allow-underdetermined (SHA-256, hex).
std::string FitFingerprint(const FitSpec& spec);

void WriteFitTaskFile(const std::string& directory, const FitSpec& spec,
                      const FitTask& task, const OptimisationOutcome& outcome);

// Every start's (kind kStart: spec.starts files) or replica's outcome, in
// order. Throws FitTaskError naming the first file that is missing (and the
// `--task` that writes it), unreadable, or of another fit.
std::vector<OptimisationOutcome> ReadFitTaskFiles(const std::string& directory,
                                                  const FitSpec& spec,
                                                  FitTask::Kind kind);

}  // namespace hbird

#endif  // HBIRD_FIT_FIT_TASKS_H_
