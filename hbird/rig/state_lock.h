// One `hbird learn` per state file: an advisory lock (flock) on STATE.lock,
// held from before the state is read until after it is written, so reading
// the state, reading the log, updating, writing the input and writing the
// state are one transaction. A second `learn` on the same state is refused
// at once with one line naming the holder (its PID and command line). The
// kernel releases the lock however the holder exits; the lock file stays
// (removing it would let a third process lock a different file).
//
// The lock sits beside the state rather than on it because the state is
// replaced by rename: a lock on the state's own inode would be lost with it.
#ifndef HBIRD_RIG_STATE_LOCK_H_
#define HBIRD_RIG_STATE_LOCK_H_

#include <string>

#include "hbird/base/atomic_file.h"

namespace hbird {

// Another process holds the state; what() is one line naming it.
class StateBusy : public OutputError {
 public:
  using OutputError::OutputError;
};

class StateLock {
 public:
  // Takes the lock of `state_path` (creating STATE.lock if needed). Throws
  // StateBusy if another process holds it, OutputError if the lock file
  // cannot be created (or is not a plain file of its own).
  explicit StateLock(const std::string& state_path);
  ~StateLock();
  StateLock(const StateLock&) = delete;
  StateLock& operator=(const StateLock&) = delete;

  static std::string LockPathOf(const std::string& state_path) {
    return state_path + ".lock";
  }

 private:
  int fd_ = -1;
};

}  // namespace hbird

#endif  // HBIRD_RIG_STATE_LOCK_H_
