#include "hbird/base/atomic_file.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <random>

namespace hbird {
namespace {

[[noreturn]] void Fail(const std::string& path, int error_number) {
  throw OutputError(
      fmt::format("cannot write '{}': {}", path, std::strerror(error_number)));
}

// What a non-regular file is, for the message.
const char* KindOf(mode_t mode) {
  if (S_ISLNK(mode)) return "a symbolic link";
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "a device or special file";
}

}  // namespace

void RequirePlainFileOrAbsent(const std::string& path) {
  struct stat status {};
  if (::lstat(path.c_str(), &status) != 0) {
    if (errno == ENOENT) return;
    Fail(path, errno);
  }
  if (S_ISREG(status.st_mode)) return;
  throw OutputError(fmt::format(
      "cannot write '{}': it is {} (hbird writes only plain files; remove it "
      "or choose another directory)",
      path, KindOf(status.st_mode)));
}

std::string UniqueTemporaryName(const std::string& path) {
  // Two processes (or threads) writing one name never share a temporary.
  std::random_device random;
  return fmt::format("{}.tmp.{}.{:08x}{:08x}", path, ::getpid(), random(),
                     random());
}

void WriteFileAtomically(const std::string& path, std::string_view contents) {
  RequirePlainFileOrAbsent(path);
  const std::string temporary = UniqueTemporaryName(path);
  // O_EXCL | O_NOFOLLOW: never write through a file (or link) someone else
  // put there.
  const int fd =
      ::open(temporary.c_str(),
             O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) Fail(path, errno);
  auto abandon = [&](int error_number) {
    ::close(fd);
    ::unlink(temporary.c_str());
    Fail(path, error_number);
  };
  const char* data = contents.data();
  std::size_t remaining = contents.size();
  while (remaining > 0) {
    const ssize_t written = ::write(fd, data, remaining);
    if (written < 0) {
      if (errno == EINTR) continue;
      abandon(errno);
    }
    data += written;
    remaining -= static_cast<std::size_t>(written);
  }
  // Data on disk before the rename, or a crash could leave an empty file
  // under the final name.
  if (::fsync(fd) != 0) abandon(errno);
  if (::close(fd) != 0) {
    const int error_number = errno;
    ::unlink(temporary.c_str());
    Fail(path, error_number);
  }
  // Checked again just before the rename, which would replace a link
  // planted while the contents were written.
  try {
    RequirePlainFileOrAbsent(path);
  } catch (const OutputError&) {
    ::unlink(temporary.c_str());
    throw;
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error_number = errno;
    ::unlink(temporary.c_str());
    Fail(path, error_number);
  }
}

}  // namespace hbird
