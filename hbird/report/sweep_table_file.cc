#include "hbird/report/sweep_table_file.h"

#include <fmt/format.h>

#include <filesystem>

#include "hbird/report/report_directory.h"

namespace hbird {

SweepTableFile ReadSweepTableFile(const std::string& directory) {
  if (DetectReportKind(directory) != ReportKind::kSweep) {
    throw ReportInputError(fmt::format(
        "'{}': expected a sweep directory (sweep.json)", directory));
  }
  SweepTableFile file;
  file.path = (std::filesystem::path(directory) / "sweep.json").string();
  file.table = ReadJsonFile(file.path);
  const nlohmann::json& table = file.table;
  if (!table.is_object() || !table.contains("cases") ||
      !table["cases"].is_array()) {
    throw ReportInputError(fmt::format(
        "'{}': key 'cases': expected an array of cases", file.path));
  }
  for (const nlohmann::json& c : table["cases"]) {
    if (!c.is_object() || !c.contains("case") ||
        !c["case"].is_number_integer()) {
      throw ReportInputError(fmt::format(
          "'{}': key 'cases': expected objects with an integer 'case'",
          file.path));
    }
  }
  for (const nlohmann::json& key :
       table.value("keys", nlohmann::json::array())) {
    file.keys.push_back(key.is_string() ? key.get<std::string>() : key.dump());
  }
  return file;
}

}  // namespace hbird
