#include "hbird/rig/state_lock.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace hbird {
namespace {

constexpr std::size_t kMaxHolderBytes = 4096;

// A file's first bytes on one printable line (the holder's note, or this
// process's command line with its NULs as spaces).
std::string PrintableLine(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\0')) {
    text.pop_back();
  }
  for (char& c : text) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  }
  return text;
}

std::string ReadUpTo(int fd) {
  std::string text(kMaxHolderBytes, '\0');
  const ssize_t count = ::pread(fd, text.data(), text.size(), 0);
  text.resize(count > 0 ? static_cast<std::size_t>(count) : 0);
  return text;
}

std::string OwnCommandLine() {
  const int fd = ::open("/proc/self/cmdline", O_RDONLY | O_CLOEXEC);
  if (fd < 0) return "hbird";
  const std::string text = PrintableLine(ReadUpTo(fd));
  ::close(fd);
  return text.empty() ? "hbird" : text;
}

}  // namespace

StateLock::StateLock(const std::string& state_path) {
  const std::string path = LockPathOf(state_path);
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  struct stat info {};
  if (fd_ >= 0 && (::fstat(fd_, &info) != 0 || !S_ISREG(info.st_mode) ||
                   info.st_nlink != 1)) {
    ::close(fd_);
    throw OutputError(fmt::format(
        "--state {}: the lock file '{}' is not a plain file of its own",
        state_path, path));
  }
  if (fd_ < 0) {
    throw OutputError(
        fmt::format("--state {}: cannot create lock file '{}': {}", state_path,
                    path, std::strerror(errno)));
  }
  while (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    if (errno == EINTR) continue;
    const int error_number = errno;
    // The holder writes its name just after it takes the lock: give it a
    // moment rather than name nobody.
    std::string holder = PrintableLine(ReadUpTo(fd_));
    for (int wait = 0; holder.empty() && wait < 20; ++wait) {
      ::usleep(10'000);
      holder = PrintableLine(ReadUpTo(fd_));
    }
    if (holder.empty()) holder = "another hbird process";
    ::close(fd_);
    fd_ = -1;
    if (error_number == EWOULDBLOCK) {
      throw StateBusy(fmt::format(
          "--state {}: in use by {}; wait for that learn to finish (its "
          "trial is then learnt, so check which log comes next)",
          state_path, holder));
    }
    throw OutputError(fmt::format("--state {}: cannot lock '{}': {}",
                                  state_path, path,
                                  std::strerror(error_number)));
  }
  const std::string holder =
      fmt::format("pid {} ({})\n", ::getpid(), OwnCommandLine());
  // Best effort: the lock is the flock, the text only names its holder.
  if (::ftruncate(fd_, 0) == 0) {
    [[maybe_unused]] const ssize_t ignored =
        ::pwrite(fd_, holder.data(), holder.size(), 0);
  }
}

StateLock::~StateLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

}  // namespace hbird
