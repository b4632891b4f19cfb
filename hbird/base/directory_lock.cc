#include "hbird/base/directory_lock.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace hbird {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxHolderBytes = 4096;

// This process's command line, arguments separated by spaces.
std::string OwnCommandLine() {
  const int fd = ::open("/proc/self/cmdline", O_RDONLY | O_CLOEXEC);
  if (fd < 0) return "hbird";
  std::string text(kMaxHolderBytes, '\0');
  const ssize_t count = ::read(fd, text.data(), text.size());
  ::close(fd);
  if (count <= 0) return "hbird";
  text.resize(static_cast<std::size_t>(count));
  while (!text.empty() && text.back() == '\0') text.pop_back();
  for (char& c : text) {
    if (c == '\0') c = ' ';
  }
  return text;
}

// What the holder wrote into the lock file, on one printable line.
std::string Holder(int fd) {
  std::string text(kMaxHolderBytes, '\0');
  const ssize_t count = ::pread(fd, text.data(), text.size(), 0);
  if (count <= 0) return "another hbird process";
  text.resize(static_cast<std::size_t>(count));
  while (!text.empty() && (text.back() == '\n' || text.back() == '\0')) {
    text.pop_back();
  }
  for (char& c : text) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  }
  return text;
}

}  // namespace

DirectoryLock::DirectoryLock(const std::string& directory)
    : directory_(directory) {
  std::error_code error;
  fs::create_directories(directory, error);
  if (error || !fs::is_directory(directory)) {
    throw OutputError(
        fmt::format("cannot create output directory '{}': {}", directory,
                    error ? error.message() : std::string("not a directory")));
  }
  const std::string path = (fs::path(directory) / kLockFileName).string();
  // Never through a link, never blocking on a FIFO, and only a plain file
  // with no other name: the holder line is written into it, so a hard link
  // to another file, a device or a FIFO planted as the lock is refused.
  fd_ = ::open(
      path.c_str(),
      O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK | O_NOCTTY, 0644);
  if (fd_ < 0) {
    const int error_number = errno;
    throw OutputError(fmt::format(
        "cannot create lock file '{}': {}", path,
        error_number == ELOOP ? std::string("it is a symbolic link (remove it)")
                              : std::string(std::strerror(error_number))));
  }
  struct stat status {};
  if (::fstat(fd_, &status) != 0 || !S_ISREG(status.st_mode) ||
      status.st_nlink != 1) {
    ::close(fd_);
    fd_ = -1;
    throw OutputError(fmt::format(
        "cannot use lock file '{}': it is not a plain file of its own ({}); "
        "remove it",
        path,
        S_ISREG(status.st_mode) ? "another name links to it"
                                : "a FIFO, socket or device"));
  }
  while (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    if (errno == EINTR) continue;
    const int error_number = errno;
    const std::string holder = Holder(fd_);
    ::close(fd_);
    fd_ = -1;
    if (error_number == EWOULDBLOCK) {
      throw DirectoryBusy(fmt::format(
          "'{}' is in use by {}; wait for it to finish or choose another "
          "--out",
          directory, holder));
    }
    throw OutputError(
        fmt::format("cannot lock '{}': {}", path, std::strerror(error_number)));
  }
  const std::string holder =
      fmt::format("pid {} ({})\n", ::getpid(), OwnCommandLine());
  // Best effort: the lock is the flock, the text only names its holder.
  if (::ftruncate(fd_, 0) == 0) {
    [[maybe_unused]] const ssize_t ignored =
        ::pwrite(fd_, holder.data(), holder.size(), 0);
  }
}

DirectoryLock::~DirectoryLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

}  // namespace hbird
