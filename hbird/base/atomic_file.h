// Writing files so that a reader (or an interrupted run) only ever sees the
// old contents or the new, never a half-written file.
#ifndef HBIRD_BASE_ATOMIC_FILE_H_
#define HBIRD_BASE_ATOMIC_FILE_H_

#include <stdexcept>
#include <string>
#include <string_view>

#include "hbird/base/error_kinds.h"

namespace hbird {

// A file or directory could not be written; what() is one line naming it.
class OutputError : public RunError {
 public:
  using RunError::RunError;
};

// A fresh temporary name beside `path`: PATH.tmp.<pid>.<random>.
std::string UniqueTemporaryName(const std::string& path);

// Throws OutputError unless `path` is absent or a plain file (not a
// symbolic link, directory, FIFO or device): hbird replaces only plain files,
// so a link planted under one of its names is refused, never followed nor
// silently replaced. "cannot write 'PATH': it is a symbolic link (hbird
// writes only plain files; remove it or choose another directory)".
void RequirePlainFileOrAbsent(const std::string& path);

// Writes `contents` to a unique temporary (UniqueTemporaryName) in the same
// directory, flushes it to disk and renames it over `path` (rename is atomic
// within a file system). The temporary is created with O_EXCL | O_NOFOLLOW
// (never an existing file or link) and `path` must be absent or a plain file
// (RequirePlainFileOrAbsent). Throws OutputError "cannot write 'PATH':
// REASON"; the temporary is removed on failure.
void WriteFileAtomically(const std::string& path, std::string_view contents);

}  // namespace hbird

#endif  // HBIRD_BASE_ATOMIC_FILE_H_
