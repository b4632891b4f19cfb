#include "hbird/matfile/sweep_mat.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "hbird/matfile/mat_json.h"
#include "hbird/matfile/mat_variable.h"
#include "hbird/report/report_directory.h"
#include "hbird/report/sweep_columns.h"
#include "hbird/report/sweep_table_file.h"

namespace hbird {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

std::string Text(const Json& value) {
  return value.is_string() ? value.get<std::string>() : value.dump();
}

}  // namespace

std::string WriteSweepMat(const std::string& directory) {
  const SweepTableFile file = ReadSweepTableFile(directory);
  const Json& table = file.table;
  const Json& cases = file.cases();
  const std::vector<std::string>& keys = file.keys;
  const std::size_t n = cases.size();
  const std::size_t p = keys.size();
  std::size_t max_trials = 0;
  for (const Json& c : cases) {
    max_trials =
        std::max(max_trials, c.value("error_2norm", Json::array()).size());
  }

  std::vector<double> index, values(n * p, std::nan("")),
      norms(n * max_trials, std::nan(""));
  std::vector<std::string> labels(n * p), laws, errors, overrides;
  for (std::size_t i = 0; i < n; ++i) {
    const Json& c = cases[i];
    index.push_back(JsonFieldNumber(c, "case"));
    const Json parameters = c.value("parameters", Json::array());
    for (std::size_t j = 0; j < p && j < parameters.size(); ++j) {
      values[j * n + i] =
          JsonFieldNumber(parameters[j], "value");  // column-major
      labels[j * n + i] = Text(parameters[j].value("label", Json("")));
    }
    const Json trial_norms = c.value("error_2norm", Json::array());
    for (std::size_t k = 0; k < trial_norms.size(); ++k) {
      if (trial_norms[k].is_number()) {
        norms[k * n + i] = trial_norms[k].get<double>();
      }
    }
    laws.push_back(Text(c.value("law", Json(""))));
    errors.push_back(Text(c.value("error", Json(""))));
    std::string joined;
    for (const Json& o : c.value("overrides", Json::array())) {
      if (!joined.empty()) joined += ' ';
      joined += Text(o);
    }
    overrides.push_back(joined);
  }

  std::vector<MatVariable> case_fields;
  case_fields.push_back(MatColumn("case", index));
  case_fields.push_back(MatMatrix("parameter_value", n, p, values));
  case_fields.push_back(MatStringCell("parameter_label", n, p, labels));
  case_fields.push_back(MatStringCell("law", n, 1, laws));
  // The table's columns (sweep_columns.h): a flag false where the case has
  // none, a number NaN.
  for (const SweepColumn& column : SweepColumnsOf(cases)) {
    if (!column.in_mat) continue;
    const std::string name(column.name);
    if (column.value == SweepValue::kFlag) {
      std::vector<bool> flags;
      for (const Json& c : cases) {
        const Json& value = SweepCellValue(c, column);
        flags.push_back(value.is_boolean() && value.get<bool>());
      }
      case_fields.push_back(MatLogicalColumn(name, flags));
    } else {
      std::vector<double> numbers;
      for (const Json& c : cases) {
        const Json& value = SweepCellValue(c, column);
        numbers.push_back(value.is_number() ? value.get<double>()
                                            : std::nan(""));  // null: none
      }
      case_fields.push_back(MatColumn(name, numbers));
    }
  }
  case_fields.push_back(MatMatrix("error_2norm_rad", n, max_trials, norms));
  case_fields.push_back(MatStringCell("error", n, 1, errors));
  case_fields.push_back(MatStringCell("overrides", n, 1, overrides));

  static_assert(kSweepColumns[2].name == "final_ratio" &&
                kSweepColumns[4].name == "rate");
  std::vector<MatVariable> unit_fields;
  for (const auto& [field, unit] :
       std::vector<std::pair<const char*, std::string_view>>{
           {"final_ratio", kSweepColumns[2].unit},
           {"rate", kSweepColumns[4].unit},
           {"error_2norm_rad", "rad (2-norm over samples and channels)"},
           {"parameter_value", "the unit of each key in sweep.keys"}}) {
    unit_fields.push_back(MatString(field, unit));
  }

  std::vector<MatVariable> fields;
  fields.push_back(MatFromJson("name", table.value("name", Json(""))));
  fields.push_back(MatFromJson("sweep_id", table.value("sweep_id", Json(""))));
  fields.push_back(MatFromJson("mode", table.value("mode", Json(""))));
  fields.push_back(MatStringCell("keys", 1, p, keys));
  fields.push_back(
      MatScalar("total_cases", JsonFieldNumber(table, "total_cases")));
  fields.push_back(MatStruct("cases", std::move(case_fields)));
  fields.push_back(MatStruct("units", std::move(unit_fields)));
  const MatVariable sweep = MatStruct("sweep", std::move(fields));

  const std::string path = (fs::path(directory) / "sweep.mat").string();
  WriteMatFile(path, MatHeader("sweep"), {sweep.get()});
  return path;
}

}  // namespace hbird
