#include "hbird/matfile/sweep_mat.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "hbird/matfile/mat_json.h"
#include "hbird/matfile/mat_variable.h"
#include "hbird/report/report_directory.h"
#include "hbird/report/sweep_table_file.h"

namespace hbird {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

const Json& Section(const Json& c, const char* key) {
  static const Json kEmpty = Json::object();
  return c.contains(key) && c[key].is_object() ? c[key] : kEmpty;
}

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
  std::vector<bool> diverged, monotone, agree;
  for (std::size_t i = 0; i < n; ++i) {
    const Json& c = cases[i];
    const Json& m = Section(c, "measured");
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
    diverged.push_back(m.value("diverged", false));
    monotone.push_back(m.value("monotone", false));
    agree.push_back(c.value("agree", false));
  }
  const auto column = [&](const char* section, const char* key) {
    std::vector<double> out;
    for (const Json& c : cases)
      out.push_back(JsonFieldNumber(Section(c, section), key));
    return out;
  };

  std::vector<MatVariable> case_fields;
  case_fields.push_back(MatColumn("case", index));
  case_fields.push_back(MatMatrix("parameter_value", n, p, values));
  case_fields.push_back(MatStringCell("parameter_label", n, p, labels));
  case_fields.push_back(MatStringCell("law", n, 1, laws));
  case_fields.push_back(MatLogicalColumn("diverged", diverged));
  case_fields.push_back(MatLogicalColumn("monotone", monotone));
  for (const char* key : {"final_ratio", "rate", "last_ratio",
                          "trials_to_10_percent", "trials_to_1_percent"}) {
    case_fields.push_back(MatColumn(key, column("measured", key)));
  }
  for (const char* key : {"final_ratio", "rate", "spectral_radius", "norm_2"}) {
    case_fields.push_back(
        MatColumn(fmt::format("predicted_{}", key), column("predicted", key)));
  }
  case_fields.push_back(MatLogicalColumn("agree", agree));
  case_fields.push_back(MatMatrix("error_2norm_rad", n, max_trials, norms));
  case_fields.push_back(MatStringCell("error", n, 1, errors));
  case_fields.push_back(MatStringCell("overrides", n, 1, overrides));

  std::vector<MatVariable> unit_fields;
  for (const auto& [field, unit] :
       std::vector<std::pair<const char*, const char*>>{
           {"final_ratio", "||e_K|| / ||e_1|| (all channels)"},
           {"rate", "per trial"},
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
