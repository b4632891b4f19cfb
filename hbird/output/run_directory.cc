#include "hbird/output/run_directory.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <string_view>

#include "hbird/base/csv_split.h"
#include "hbird/base/text_file.h"
#include "hbird/output/trial_csv_columns.h"
#include "hbird/scenario/scenario_file.h"

namespace hbird {
namespace {

namespace fs = std::filesystem;

std::string ReadText(const fs::path& path) {
  try {
    return ReadTextFile(path.string(), kMaxRunFileBytes, "run file");
  } catch (const TextFileError& error) {
    throw RunDirectoryError(
        fmt::format("{} (not a run directory?)", error.what()));
  }
}

// summary.json writes NaN and infinity as null.
double NumberOrNan(const nlohmann::json& value) {
  return value.is_number() ? value.get<double>() : NAN;
}

std::vector<TrialMetrics> ReadSummary(const fs::path& path) {
  nlohmann::json summary;
  try {
    summary = nlohmann::json::parse(ReadText(path));
  } catch (const nlohmann::json::parse_error& error) {
    // Not error.what(): it quotes the text last read, and the file may be
    // anything a downloaded directory links to.
    throw RunDirectoryError(
        fmt::format("'{}': not valid JSON (syntax error at byte {})",
                    path.string(), error.byte));
  } catch (const nlohmann::json::exception& error) {
    throw RunDirectoryError(
        fmt::format("'{}': not valid JSON: {}", path.string(), error.what()));
  }
  std::vector<TrialMetrics> trials;
  if (!summary.contains("trials") || !summary["trials"].is_array()) {
    throw RunDirectoryError(
        fmt::format("'{}': expected a \"trials\" list", path.string()));
  }
  for (const nlohmann::json& entry : summary["trials"]) {
    TrialMetrics m;
    m.trial = entry.value("trial", 0);
    for (std::size_t i = 0; i < kChannelNames.size(); ++i) {
      m.error_2norm[i] = NumberOrNan(entry["error_2norm"][kChannelNames[i]]);
      m.error_rms_rad[i] =
          NumberOrNan(entry["error_rms_rad"][kChannelNames[i]]);
    }
    if (entry.contains("full_error_2norm")) {
      m.weighted = true;
      for (std::size_t i = 0; i < kChannelNames.size(); ++i) {
        m.full_error_2norm[i] =
            NumberOrNan(entry["full_error_2norm"][kChannelNames[i]]);
      }
    }
    m.input_2norm = NumberOrNan(entry["input_2norm"]);
    m.saturated_samples = entry.value("saturated_samples", 0);
    m.diverged = entry.value("diverged", false);
    m.law_gain = NumberOrNan(entry["law_gain"]);
    trials.push_back(m);
  }
  return trials;
}

}  // namespace

RunDirectory ReadRunDirectory(const std::string& path,
                              const std::vector<std::string>& overrides,
                              const LawRegistry* laws) {
  std::error_code error;
  if (!fs::is_directory(path, error)) {
    throw RunDirectoryError(
        fmt::format("'{}': not a directory (expected a run directory)", path));
  }
  RunDirectory run;
  run.path = path;
  const fs::path scenario_file = fs::path(path) / "scenario.yaml";
  if (!fs::is_regular_file(scenario_file, error)) {
    throw RunDirectoryError(
        fmt::format("'{}': no scenario.yaml (not a run directory?)", path));
  }
  // A finished run's scenario.yaml lists the plugins it used (plugins:):
  // opened only with the command's consent (a run directory may come from
  // anyone).
  LawRegistry registry = laws != nullptr ? *laws : LawRegistry::Builtin();
  run.scenario = LoadScenarioFile(scenario_file.string(), registry, overrides);
  run.trials = ReadSummary(fs::path(path) / "summary.json");
  static const std::regex kTrialFile(R"(trial_([0-9]+)\.csv)");
  for (const fs::directory_entry& entry : fs::directory_iterator(path, error)) {
    const std::string name = entry.path().filename().string();
    std::smatch match;
    if (entry.is_regular_file() && std::regex_match(name, match, kTrialFile)) {
      run.trial_files[std::stoi(match[1].str())] = entry.path().string();
    }
  }
  return run;
}

TrialRecord ReadTrialCsv(const std::string& path, int trial) {
  const std::string text = ReadText(path);
  std::string_view rest(text);
  auto next_line = [&rest]() {
    const std::size_t end = rest.find('\n');
    std::string_view line = rest.substr(0, end);
    rest = end == std::string_view::npos ? std::string_view()
                                         : rest.substr(end + 1);
    return line;
  };
  const std::vector<std::string_view> header = SplitCsvLine(next_line());
  std::map<std::string_view, std::size_t> column;
  int nq = 0;
  for (std::size_t j = 0; j < header.size(); ++j) {
    column[header[j]] = j;
    if (header[j].starts_with("qpos_")) ++nq;
  }
  auto index_of = [&](const std::string& name) {
    const auto it = column.find(name);
    if (it == column.end()) {
      throw RunDirectoryError(fmt::format("'{}': no column '{}'", path, name));
    }
    return it->second;
  };
  std::vector<std::vector<double>> rows;
  int line_number = 1;
  while (!rest.empty()) {
    const std::string_view line = next_line();
    ++line_number;
    if (line.empty()) continue;
    const std::vector<std::string_view> fields = SplitCsvLine(line);
    if (fields.size() != header.size()) {
      throw RunDirectoryError(fmt::format("'{}':{}: expected {} fields, got {}",
                                          path, line_number, header.size(),
                                          fields.size()));
    }
    std::vector<double> values(fields.size());
    for (std::size_t j = 0; j < fields.size(); ++j) {
      const auto [end, status] = std::from_chars(
          fields[j].data(), fields[j].data() + fields[j].size(), values[j]);
      if (status != std::errc() || end != fields[j].data() + fields[j].size()) {
        // inf and nan are written as such by fmt.
        if (fields[j] == "nan" || fields[j] == "-nan") {
          values[j] = NAN;
        } else if (fields[j] == "inf" || fields[j] == "-inf") {
          values[j] = fields[j][0] == '-' ? -INFINITY : INFINITY;
        } else {
          throw RunDirectoryError(fmt::format("'{}':{}: '{}' is not a number",
                                              path, line_number, fields[j]));
        }
      }
    }
    rows.push_back(std::move(values));
  }
  const Eigen::Index samples = static_cast<Eigen::Index>(rows.size());
  auto matrix = [&](const std::vector<std::string>& names) {
    Eigen::MatrixXd out(samples, static_cast<Eigen::Index>(names.size()));
    for (std::size_t j = 0; j < names.size(); ++j) {
      const std::size_t c = index_of(names[j]);
      for (Eigen::Index n = 0; n < samples; ++n) out(n, j) = rows[n][c];
    }
    return out;
  };
  TrialRecord record;
  record.trial = trial;
  for (const TrialCsvGroup& group : TrialCsvGroups(nq)) {
    if (group.matrix == nullptr) {
      record.time_s = matrix(group.names).col(0);
    } else {
      record.*group.matrix = matrix(group.names);
    }
  }
  return record;
}

TrialRecord ReadTrial(const RunDirectory& run, int trial) {
  const auto it = run.trial_files.find(trial);
  if (it == run.trial_files.end()) {
    throw RunDirectoryError(fmt::format(
        "'{}': no time series of trial {} "
        "(run has {}; output.time_series must be on)",
        run.path, trial,
        run.trial_files.empty()
            ? std::string("none")
            : fmt::format("trials {}..{}", run.trial_files.begin()->first,
                          run.trial_files.rbegin()->first)));
  }
  return ReadTrialCsv(it->second, trial);
}

}  // namespace hbird
