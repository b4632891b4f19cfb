// One writer per output directory: an advisory lock (flock) on
// DIR/.hbird.lock, held by a run, sweep, merge or render for as long as it
// writes there. A second hbird aiming at the same directory is refused at
// once with a message naming the holder (its PID and command line) instead
// of interleaving its files with the first one's. The lock is released by
// the kernel when the holder exits, however it exits; the lock file itself
// stays (removing it would let a third process lock a different file).
#ifndef HBIRD_BASE_DIRECTORY_LOCK_H_
#define HBIRD_BASE_DIRECTORY_LOCK_H_

#include <string>

#include "hbird/base/atomic_file.h"

namespace hbird {

inline constexpr const char* kLockFileName = ".hbird.lock";

// Another process holds the directory; what() is one line naming it. An
// environment problem, not bad input: exit code kExitRuntimeFailure.
class DirectoryBusy : public OutputError {
 public:
  using OutputError::OutputError;
};

class DirectoryLock {
 public:
  // Creates `directory` (and its parents) if needed and takes its lock.
  // Throws DirectoryBusy if another process holds it, OutputError if the
  // directory or lock file cannot be created or the lock file is not a
  // plain file of its own (a symbolic link, a hard link to another file, a
  // FIFO or device planted as DIR/.hbird.lock is refused, never written).
  explicit DirectoryLock(const std::string& directory);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

  const std::string& directory() const { return directory_; }

 private:
  std::string directory_;
  int fd_ = -1;
};

}  // namespace hbird

#endif  // HBIRD_BASE_DIRECTORY_LOCK_H_
