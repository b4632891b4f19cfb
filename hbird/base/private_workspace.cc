#include "hbird/base/private_workspace.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "hbird/base/atomic_file.h"

namespace hbird {
namespace fs = std::filesystem;

PrivateWorkspace::PrivateWorkspace(const std::string& parent) {
  std::string pattern =
      (fs::path(parent.empty() ? "." : parent) / kWorkspacePrefix).string() +
      "XXXXXX";
  if (::mkdtemp(pattern.data()) == nullptr) {
    throw OutputError(fmt::format("cannot write into '{}': {}", parent,
                                  std::strerror(errno)));
  }
  path_ = pattern;
}

PrivateWorkspace::~PrivateWorkspace() {
  std::error_code ignored;
  fs::remove_all(path_, ignored);
}

std::string PrivateWorkspace::PathOf(const std::string& name) const {
  return (fs::path(path_) / name).string();
}

void PrivateWorkspace::Install(const std::string& name,
                               const std::string& destination) const {
  const std::string from = PathOf(name);
  const int fd = ::open(from.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) {
    throw OutputError(fmt::format("cannot write '{}': {}", destination,
                                  std::strerror(errno)));
  }
  struct stat status {};
  const bool plain = ::fstat(fd, &status) == 0 && S_ISREG(status.st_mode);
  // Data on disk before the rename, as WriteFileAtomically does.
  const int synced = plain ? ::fsync(fd) : 0;
  const int sync_error = errno;
  ::close(fd);
  if (!plain) {
    throw OutputError(fmt::format(
        "cannot write '{}': the library wrote something other than a file",
        destination));
  }
  if (synced != 0) {
    throw OutputError(fmt::format("cannot write '{}': {}", destination,
                                  std::strerror(sync_error)));
  }
  RequirePlainFileOrAbsent(destination);
  if (std::rename(from.c_str(), destination.c_str()) != 0) {
    throw OutputError(fmt::format("cannot write '{}': {}", destination,
                                  std::strerror(errno)));
  }
}

}  // namespace hbird
