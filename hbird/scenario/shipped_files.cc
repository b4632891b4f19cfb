#include "hbird/scenario/shipped_files.h"

#include <system_error>

namespace hbird {
namespace fs = std::filesystem;

namespace {

// Set by hbird/scenario/CMakeLists.txt: the installed data directory
// (PREFIX/share/hbird) and the source tree, each holding models/ and
// scenarios/.
constexpr const char* kInstalledDataDir = HBIRD_INSTALLED_DATA_DIR;
constexpr const char* kSourceDataDir = HBIRD_SOURCE_DATA_DIR;

bool IsRegularFile(const fs::path& path) {
  std::error_code error;
  return fs::is_regular_file(path, error);
}

// The directories hbird itself installs or ships models in (not the
// scenario's own directory, where any user's model may be).
std::vector<fs::path> OwnModelDirectories() {
  return {fs::path(kInstalledDataDir) / "models",
          fs::path(kSourceDataDir) / "models"};
}

bool SameFile(const fs::path& a, const fs::path& b) {
  std::error_code error;
  return fs::equivalent(a, b, error) && !error;
}

}  // namespace

std::vector<fs::path> ModelSearchDirectories(const fs::path& scenario_dir) {
  std::vector<fs::path> directories = {scenario_dir.parent_path() / "models"};
  for (const fs::path& own : OwnModelDirectories()) {
    directories.push_back(own);
  }
  return directories;
}

std::string ResolveModelPath(const std::string& name,
                             const fs::path& scenario_dir,
                             bool from_command_line) {
  fs::path path(name);
  if (path.is_relative() && !from_command_line) path = scenario_dir / path;
  path = fs::absolute(path).lexically_normal();
  const bool bare = !fs::path(name).has_parent_path();
  if (IsRegularFile(path) || !bare) return path.string();
  for (const fs::path& directory : ModelSearchDirectories(scenario_dir)) {
    const fs::path candidate =
        fs::absolute(directory / name).lexically_normal();
    if (IsRegularFile(candidate)) return candidate.string();
  }
  return path.string();
}

std::string PortableModelPath(const std::string& absolute_path) {
  const fs::path path(absolute_path);
  for (const fs::path& directory : OwnModelDirectories()) {
    if (SameFile(path, directory / path.filename())) {
      return path.filename().string();
    }
  }
  return absolute_path;
}

std::string FindShippedScenario(const std::string& name) {
  for (const char* root : {kInstalledDataDir, kSourceDataDir}) {
    const fs::path candidate = fs::path(root) / "scenarios" / (name + ".yaml");
    if (IsRegularFile(candidate)) return candidate.string();
  }
  return "";
}

}  // namespace hbird
