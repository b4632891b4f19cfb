// hbird merge: the case files of a sweep's shards combined into one table.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "hbird/base/atomic_file.h"
#include "hbird/base/directory_lock.h"
#include "hbird/output/previous_results.h"
#include "hbird/scenario/scenario_file.h"
#include "hbird/sweep/case_files.h"
#include "hbird/sweep/sweep_runner.h"

namespace hbird {

namespace fs = std::filesystem;
using Json = nlohmann::json;

SweepOutcome MergeSweepDirectories(const std::vector<std::string>& directories,
                                   const std::string& output) {
  std::map<int, Json> cases;
  std::string sweep_id;
  int total = -1;
  for (const std::string& directory : directories) {
    const fs::path cases_dir = fs::path(directory) / "cases";
    std::error_code error;
    if (!fs::is_directory(cases_dir, error)) {
      throw ScenarioError(fmt::format(
          "{}: not a sweep output directory (no cases/)", directory));
    }
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(cases_dir)) {
      const std::string name = entry.path().filename().string();
      if (name.starts_with("case_") && name.ends_with(".json"))
        files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& file : files) {
      auto c = ReadCaseFile(file);
      if (!c) {
        throw ScenarioError(
            fmt::format("{}: not a sweep case file (not JSON)", file.string()));
      }
      CheckCaseFile(*c, file.string());
      const std::string id = (*c)["sweep_id"];
      if (sweep_id.empty()) {
        sweep_id = id;
        total = (*c)["total_cases"];
      } else if (id != sweep_id) {
        throw ScenarioError(fmt::format(
            "{}: belongs to another sweep (sweep_id {}, expected {}): merge "
            "only shards of one sweep file with the same --set",
            file.string(), id.substr(0, 12), sweep_id.substr(0, 12)));
      }
      const int index = (*c)["case"];
      if ((*c)["total_cases"] != total || index >= total) {
        throw ScenarioError(fmt::format(
            "{}: case: expected an index in [0, {}) of a sweep of {} cases, "
            "got case {} of {}",
            file.string(), total, total, index,
            (*c)["total_cases"].get<int>()));
      }
      if (auto seen = cases.find(index);
          seen != cases.end() && seen->second != *c) {
        throw ScenarioError(
            fmt::format("{}: case {} differs from the copy already read",
                        file.string(), index));
      }
      cases[index] = std::move(*c);
    }
  }
  if (cases.empty()) throw ScenarioError("merge: no case files found");
  if (static_cast<int>(cases.size()) != total) {
    int missing = -1;
    for (int i = 0; i < total; ++i) {
      if (!cases.count(i)) {
        missing = i;
        break;
      }
    }
    throw ScenarioError(fmt::format(
        "merge: {} of {} cases present (first missing: case {}); run the "
        "missing shards (or --resume them) first",
        cases.size(), total, missing));
  }
  // Everything read and checked: only now is the output touched. The lock
  // goes to the caller with the outcome, for the report.
  auto lock = std::make_shared<const DirectoryLock>(output);
  bool output_is_input = false;
  for (const std::string& directory : directories) {
    std::error_code ignored;
    output_is_input =
        output_is_input || fs::equivalent(directory, output, ignored);
  }
  SweepOutcome outcome;
  outcome.lock = std::move(lock);
  if (!output_is_input) {
    if (auto aside = MovePreviousResultsAside(output, SweepResultNames())) {
      outcome.warnings.push_back(fmt::format(
          "the previous results in {} were moved to {}", output, *aside));
    }
  }
  const fs::path out_cases = fs::path(output) / "cases";
  std::error_code error;
  fs::create_directories(out_cases, error);
  if (error) {
    throw OutputError(fmt::format("cannot create '{}': {}", out_cases.string(),
                                  error.message()));
  }
  outcome.directory = output;
  outcome.cases_total = total;
  std::vector<Json> all;
  for (auto& [index, c] : cases) {
    WriteFileAtomically((out_cases / CaseFileName(index)).string(),
                        c.dump(1) + "\n");
    if (!c["error"].get<std::string>().empty()) ++outcome.cases_failed;
    all.push_back(std::move(c));
  }
  for (std::string& warning : WriteSweepTable(std::move(all), output)) {
    outcome.warnings.push_back(std::move(warning));
  }
  return outcome;
}

}  // namespace hbird
