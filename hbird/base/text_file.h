// Reading a whole input file (scenario, sweep, summary, trial CSV) into
// memory: regular files only (a FIFO or device would hang or never end) and
// at most a given size, checked before anything is allocated.
#ifndef HBIRD_BASE_TEXT_FILE_H_
#define HBIRD_BASE_TEXT_FILE_H_

#include <cstddef>
#include <stdexcept>
#include <string>

#include "hbird/base/error_kinds.h"

namespace hbird {

// Scenario and sweep files: far above any real one (the shipped ones are a
// few kB), far below what would exhaust memory.
inline constexpr std::size_t kMaxScenarioFileBytes = std::size_t{16} << 20;
// Run outputs read back (summary.json, trial_NNN.csv): a trial CSV at the
// largest sample count scenario_limits.h allows stays below this.
inline constexpr std::size_t kMaxRunFileBytes = std::size_t{1} << 30;

// The file could not be read; what() is one line "PATH: REASON".
class TextFileError : public InputError {
 public:
  using InputError::InputError;
};

// The contents of `path`. Throws TextFileError if it does not exist, is not
// a regular file, is larger than `max_bytes`, or reading fails. `what` names
// the kind of file in messages ("scenario file").
std::string ReadTextFile(const std::string& path, std::size_t max_bytes,
                         const char* what = "file");

}  // namespace hbird

#endif  // HBIRD_BASE_TEXT_FILE_H_
