// A private directory for libraries that open their output by name and
// follow links doing it (libmatio, FFmpeg): DIR/.hbird-work-XXXXXX, made by
// mkdtemp (mode 0700), so no other user can plant a link where the library
// writes. A finished file is renamed out of it into place (same file
// system, so atomic), refusing a destination that is not a plain file; the
// directory and whatever is left in it are removed with the workspace. A
// crashed writer's workspace is one of hbird's names (previous_results.h),
// moved aside with the rest of the run on the next one.
#ifndef HBIRD_BASE_PRIVATE_WORKSPACE_H_
#define HBIRD_BASE_PRIVATE_WORKSPACE_H_

#include <string>

namespace hbird {

inline constexpr const char* kWorkspacePrefix = ".hbird-work-";

class PrivateWorkspace {
 public:
  // Creates the workspace inside `parent` (which must exist). Throws
  // OutputError naming `parent` if it cannot.
  explicit PrivateWorkspace(const std::string& parent);
  ~PrivateWorkspace();
  PrivateWorkspace(const PrivateWorkspace&) = delete;
  PrivateWorkspace& operator=(const PrivateWorkspace&) = delete;

  const std::string& path() const { return path_; }
  // Where a library may write `name` (a plain file name).
  std::string PathOf(const std::string& name) const;

  // Flushes workspace file `name` to disk and renames it to `destination`.
  // Throws OutputError "cannot write 'DESTINATION': ..." if `name` is not a
  // plain file, `destination` is anything but absent or a plain file
  // (RequirePlainFileOrAbsent), or the rename fails.
  void Install(const std::string& name, const std::string& destination) const;

 private:
  std::string path_;
};

}  // namespace hbird

#endif  // HBIRD_BASE_PRIVATE_WORKSPACE_H_
