#include "hbird/report/sweep_columns.h"

#include <fmt/format.h>

#include <algorithm>

#include "hbird/base/csv_cell.h"

namespace hbird {

const nlohmann::json& SweepCellValue(const nlohmann::json& c,
                                     const SweepColumn& column) {
  static const nlohmann::json kNull;
  const nlohmann::json* object = &c;
  if (!column.section.empty()) {
    const auto section = c.find(column.section);
    if (section == c.end() || !section->is_object()) return kNull;
    object = &*section;
  }
  const auto value = object->find(column.key);
  return value == object->end() ? kNull : *value;
}

std::vector<SweepColumn> SweepColumnsOf(const nlohmann::json& cases) {
  std::vector<SweepColumn> columns;
  for (const SweepColumn& column : kSweepColumns) {
    const bool present =
        !column.only_when_present ||
        (cases.is_array() &&
         std::any_of(cases.begin(), cases.end(), [&](const nlohmann::json& c) {
           return !SweepCellValue(c, column).is_null();
         }));
    if (present) columns.push_back(column);
  }
  return columns;
}

std::string SweepCsvCell(const nlohmann::json& value, SweepValue kind) {
  if (value.is_null()) return "";
  if (value.is_boolean()) return value.get<bool>() ? "1" : "0";
  if (value.is_number_integer()) {
    if (kind == SweepValue::kTrials && value.get<long long>() < 0) return "";
    return fmt::format("{}", value.get<long long>());
  }
  if (value.is_number()) return CsvNumber(value.get<double>());
  return CsvText(value.is_string() ? value.get<std::string>() : value.dump());
}

bool SweepLawIsSwept(const std::vector<std::string>& keys) {
  return std::any_of(keys.begin(), keys.end(), [](const std::string& key) {
    return key == "law" || key == "law.name";
  });
}

}  // namespace hbird
