#include "hbird/report/replay_data.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <regex>

#include "hbird/base/numeric_csv.h"
#include "hbird/report/html_text.h"
#include "hbird/report/report_directory.h"

namespace hbird {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr double kInt16Max = 32767.0;

// "trial 5 (gust starts)" where an event starts, else "trial 5".
std::string ReplayTrialLabel(const Json& summary, int trial) {
  std::string starts;
  for (const Json& event : summary.value("events", Json::array())) {
    if (event.is_object() && event.value("from_trial", 0) == trial) {
      const Json name = event.value("name", Json(""));
      starts += (starts.empty() ? "" : ", ") +
                (name.is_string() ? name.get<std::string>() : name.dump());
    }
  }
  return starts.empty() ? fmt::format("trial {}", trial)
                        : fmt::format("trial {} ({} starts)", trial, starts);
}

std::vector<std::vector<double>> ReplayColumns(
    const NumericCsv& csv, const std::vector<std::string>& names) {
  std::vector<std::vector<double>> columns;
  for (const std::string& name : names) columns.push_back(csv.Column(name));
  return columns;
}

}  // namespace

Json QuantisedColumns(const std::vector<std::vector<double>>& columns) {
  Json scales = Json::array();
  for (const std::vector<double>& column : columns) {
    double largest = 0.0;
    for (double v : column) largest = std::max(largest, std::abs(v));
    scales.push_back(largest > 0 ? largest / kInt16Max : 1.0);
  }
  const std::size_t samples = columns.empty() ? 0 : columns[0].size();
  std::string bytes;
  bytes.reserve(samples * columns.size() * 2);
  for (std::size_t n = 0; n < samples; ++n) {
    for (std::size_t j = 0; j < columns.size(); ++j) {
      const double q = std::round(columns[j][n] / scales[j].get<double>());
      const auto v =
          static_cast<std::int16_t>(std::clamp(q, -kInt16Max, kInt16Max));
      const auto u = static_cast<std::uint16_t>(v);
      bytes += static_cast<char>(u & 0xff);
      bytes += static_cast<char>(u >> 8);
    }
  }
  return {
      {"count", columns.size()}, {"scale", scales}, {"data", Base64(bytes)}};
}

std::string ScriptSafeJson(const Json& value) {
  const std::string text = value.dump();
  std::string safe;
  safe.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '<':
        safe += "\\u003c";
        break;
      case '>':
        safe += "\\u003e";
        break;
      case '&':
        safe += "\\u0026";
        break;
      default:
        safe += c;
    }
  }
  return safe;
}

ReplayData ReadReplayData(const std::string& directory, const Json& summary) {
  ReplayData data;
  const fs::path geometry_path = fs::path(directory) / "model_geometry.json";
  std::error_code error;
  if (!fs::is_regular_file(geometry_path, error)) {
    data.problem =
        "no model_geometry.json in the run directory (written by hbird run "
        "since the replay exists: run the scenario again)";
    return data;
  }
  Json geometry = ReadJsonFile(geometry_path.string());
  if (!geometry.is_object() ||
      geometry.value("format", "") != "hbird-model-geometry-1" ||
      !geometry.contains("nq") || !geometry["nq"].is_number_integer()) {
    data.problem = "model_geometry.json is not hbird's model geometry";
    return data;
  }
  const int nq = geometry["nq"].get<int>();
  std::vector<std::string> qpos_names;
  for (int j = 0; j < nq; ++j) qpos_names.push_back(fmt::format("qpos_{}", j));

  static const std::regex kTrialFile(R"(trial_([0-9]+)\.csv)");
  Json trials = Json::array();
  for (const std::string& name : FilesEndingWith(directory, ".csv")) {
    std::smatch match;
    if (!std::regex_match(name, match, kTrialFile)) continue;
    const int trial = std::stoi(match[1]);
    try {
      const NumericCsv csv =
          ReadNumericCsv((fs::path(directory) / name).string());
      const std::vector<double>& time = csv.Column("t_s");
      if (time.size() < 2) throw CsvError(name + ": fewer than two samples");
      Json entry = {
          {"trial", trial},
          {"label", ReplayTrialLabel(summary, trial)},
          {"samples", time.size()},
          {"t0", time.front()},
          // Uniform ILC samples: the player needs no time column.
          {"dt", (time.back() - time.front()) / (time.size() - 1.0)},
          {"qpos", QuantisedColumns(ReplayColumns(csv, qpos_names))},
          {"reference", QuantisedColumns(ReplayColumns(
                            csv, {"r_roll_rad", "r_pitch_rad", "r_yaw_rad"}))},
          {"force",
           QuantisedColumns(ReplayColumns(csv, {"fx_n", "fy_n", "fz_n"}))}};
      trials.push_back(std::move(entry));
    } catch (const CsvError& csv_error) {
      // A diverged trial's file has empty cells: not replayable.
      data.notes.push_back(
          fmt::format("trial {} not replayed: {}", trial, csv_error.what()));
    }
  }
  if (trials.empty()) {
    data.problem =
        "no replayable trial_NNN.csv (output.time_series: false, or every "
        "trial diverged)";
    return data;
  }
  std::sort(trials.begin(), trials.end(), [](const Json& a, const Json& b) {
    return a["trial"].get<int>() < b["trial"].get<int>();
  });
  Json event_trials = Json::array();
  for (const Json& event : summary.value("events", Json::array())) {
    if (event.is_object() && event.contains("from_trial")) {
      event_trials.push_back(event["from_trial"]);
    }
  }
  data.json = {{"geometry", std::move(geometry)},
               {"trials", std::move(trials)},
               {"event_trials", std::move(event_trials)},
               {"scenario", summary.value("scenario", Json(""))}};
  return data;
}

}  // namespace hbird
