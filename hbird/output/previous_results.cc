#include "hbird/output/previous_results.h"

#include <fmt/chrono.h>
#include <fmt/format.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <vector>

#include "hbird/base/atomic_file.h"

namespace hbird {
namespace {

namespace fs = std::filesystem;

// A free name DIR.prev-YYYYmmddTHHMMSSZ[-k] beside `directory`.
fs::path FreeSibling(const fs::path& directory) {
  const std::time_t now =
      std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  fs::path absolute = fs::absolute(directory).lexically_normal();
  if (absolute.filename().empty()) absolute = absolute.parent_path();
  const std::string base = fmt::format("{}.prev-{:%Y%m%dT%H%M%SZ}",
                                       absolute.string(), fmt::gmtime(now));
  std::error_code error;
  fs::path candidate = base;
  for (int k = 2; fs::exists(fs::symlink_status(candidate, error)); ++k) {
    candidate = fmt::format("{}-{}", base, k);
  }
  return candidate;
}

}  // namespace

namespace {

// A writer's leftovers, whatever file they belong to: a temporary of
// WriteFileAtomically (NAME.tmp.<pid>.<random>; NAME.tmp of older hbirds) or
// an older hbird's .mat in progress (NAME.partial), a report or .mat that
// could not be rewritten (NAME.stale, cli/report_command.cc).
constexpr const char* kLeftoverSuffix =
    R"((\.tmp(\.[0-9]+\.[0-9a-f]+)?|\.partial|\.stale)?)";
// A private workspace a crashed writer left (base/private_workspace.h and
// the plots' PlotWorkspace).
constexpr const char* kWorkspaceNames = R"(\.hbird-(work|plot)-[A-Za-z0-9]{6})";

// One of `files` (an alternation), with or without a leftover suffix, or a
// workspace.
std::regex ResultNames(const std::string& files) {
  return std::regex("((" + files + ")" + kLeftoverSuffix + ")|" +
                    kWorkspaceNames);
}

}  // namespace

const std::regex& RunResultNames() {
  static const std::regex names = ResultNames(
      R"(scenario\.yaml|summary\.json|trials\.csv|timing\.json|)"
      R"((convergence|convergence_relative|tracking|error|input)\.(png|svg)|)"
      R"(model_geometry\.json|trial_[0-9]+\.csv|)"
      R"(report\.html|run\.mat|trials?_[0-9][0-9a-z_.]*\.(mp4|png))");
  return names;
}

const std::regex& SweepResultNames() {
  static const std::regex names = ResultNames(
      R"(cases|sweep\.csv|sweep\.json|robustness\.png|timing\.json|)"
      R"(report\.html|sweep\.mat)");
  return names;
}

const std::regex& FitResultNames() {
  static const std::regex names =
      ResultNames(R"(fitted\.yaml|fit\.json|residuals\.csv)");
  return names;
}

std::optional<std::string> MovePreviousResultsAside(
    const std::string& directory, const std::regex& names) {
  std::error_code error;
  std::vector<fs::path> entries;
  for (const fs::directory_entry& entry :
       fs::directory_iterator(directory, error)) {
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, names)) entries.push_back(entry.path());
  }
  if (error) {
    throw OutputError(
        fmt::format("cannot list '{}': {}", directory, error.message()));
  }
  if (entries.empty()) return std::nullopt;
  const fs::path aside = FreeSibling(directory);
  fs::create_directory(aside, error);
  if (error) {
    throw OutputError(fmt::format(
        "cannot create '{}' to keep the previous results of '{}': {}",
        aside.string(), directory, error.message()));
  }
  for (const fs::path& entry : entries) {
    fs::rename(entry, aside / entry.filename(), error);
    if (error) {
      throw OutputError(fmt::format("cannot move '{}' to '{}': {}",
                                    entry.string(), aside.string(),
                                    error.message()));
    }
  }
  return aside.string();
}

}  // namespace hbird
