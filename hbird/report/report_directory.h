// What a report reads from a run or sweep directory, with one-line errors:
// which kind of directory it is, its JSON and text files.
#ifndef HBIRD_REPORT_REPORT_DIRECTORY_H_
#define HBIRD_REPORT_REPORT_DIRECTORY_H_

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "hbird/base/error_kinds.h"

namespace hbird {

// The directory is missing, is neither a run nor a sweep directory, or one
// of its files is malformed (bad input: exit code 1). what() is one line
// naming the path and what was expected.
class ReportInputError : public InputError {
 public:
  using InputError::InputError;
};

enum class ReportKind { kRun, kSweep };

// kRun if `directory` holds summary.json, kSweep if it holds sweep.json.
ReportKind DetectReportKind(const std::string& directory);

// Parses `path` as JSON; throws ReportInputError naming it.
nlohmann::json ReadJsonFile(const std::string& path);

// The file's bytes, or "" when it does not exist.
std::string ReadTextFileIfPresent(const std::string& path);

// Names of the regular files in `directory` ending in `suffix`, sorted.
std::vector<std::string> FilesEndingWith(const std::string& directory,
                                         const std::string& suffix);

}  // namespace hbird

#endif  // HBIRD_REPORT_REPORT_DIRECTORY_H_
