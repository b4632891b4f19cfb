// sweep.json as its readers take it (the sweep report, sweep.mat): the one
// place that finds it in a directory, parses it and checks its shape, so
// the report and the .mat writer refuse the same files with the same
// one-line messages.
#ifndef HBIRD_REPORT_SWEEP_TABLE_FILE_H_
#define HBIRD_REPORT_SWEEP_TABLE_FILE_H_

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hbird {

struct SweepTableFile {
  std::string path;               // DIRECTORY/sweep.json
  nlohmann::json table;           // the document: "cases" is an array
  std::vector<std::string> keys;  // the swept keys ("keys"), as text
  const nlohmann::json& cases() const { return table["cases"]; }
};

// Throws ReportInputError (report_directory.h) if `directory` is not a
// sweep directory, or its sweep.json is not JSON, has no "cases" array, or
// a case is not an object with an integer "case".
SweepTableFile ReadSweepTableFile(const std::string& directory);

}  // namespace hbird

#endif  // HBIRD_REPORT_SWEEP_TABLE_FILE_H_
