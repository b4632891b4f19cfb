#include "hbird/report/replay_data.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <regex>

#include "hbird/base/numeric_csv.h"
#include "hbird/base/text_file.h"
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

// The named columns of a trial CSV (hbird's own: a header row, then one
// number per cell). Only those cells are parsed (std::from_chars): the
// replay reads 10 of about 30 columns, and this is most of the time the
// replay adds to a run. Throws CsvError on a missing column or a cell that
// is not a finite number (a diverged trial's empty cells).
std::vector<std::vector<double>> ReplayColumns(
    const std::string& text, const std::string& source,
    const std::vector<std::string>& names) {
  std::size_t at = text.find('\n');
  if (at == std::string::npos) throw CsvError(source + ": no header row");
  std::vector<std::string> header;
  for (std::size_t from = 0; from <= at;) {
    std::size_t comma = text.find(',', from);
    if (comma == std::string::npos || comma > at) comma = at;
    std::string name = text.substr(from, comma - from);
    if (!name.empty() && name.back() == '\r') name.pop_back();
    header.push_back(name);
    from = comma + 1;
  }
  std::vector<int> wanted(header.size(), -1);  // header column -> output
  for (std::size_t j = 0; j < names.size(); ++j) {
    const auto it = std::find(header.begin(), header.end(), names[j]);
    if (it == header.end()) {
      throw CsvError(fmt::format("{}: no column {}", source, names[j]));
    }
    wanted[it - header.begin()] = static_cast<int>(j);
  }
  std::vector<std::vector<double>> columns(names.size());
  int line = 1;
  for (std::size_t from = at + 1; from < text.size();) {
    std::size_t end = text.find('\n', from);
    if (end == std::string::npos) end = text.size();
    ++line;
    if (end > from) {
      std::size_t cell = from;
      for (std::size_t j = 0; j < header.size(); ++j) {
        std::size_t stop = text.find(',', cell);
        if (stop == std::string::npos || stop > end) stop = end;
        if (wanted[j] >= 0) {
          double value = 0.0;
          const auto [ptr, ec] =
              std::from_chars(text.data() + cell, text.data() + stop, value);
          if (ec != std::errc() || !std::isfinite(value) ||
              ptr == text.data() + cell) {
            throw CsvError(fmt::format("{}:{}: column {}: expected a number",
                                       source, line, header[j]));
          }
          columns[wanted[j]].push_back(value);
        }
        cell = stop + 1;
        if (stop == end) break;
      }
    }
    from = end + 1;
  }
  for (const std::vector<double>& column : columns) {
    if (column.size() != columns[0].size()) {
      throw CsvError(source + ": rows of different lengths");
    }
  }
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
      const std::string path = (fs::path(directory) / name).string();
      const std::string text =
          ReadTextFile(path, kMaxNumericCsvBytes, "trial time series");
      std::vector<std::string> columns = {"t_s"};
      columns.insert(columns.end(), qpos_names.begin(), qpos_names.end());
      for (const char* column :
           {"r_roll_rad", "r_pitch_rad", "r_yaw_rad", "fx_n", "fy_n", "fz_n"}) {
        columns.push_back(column);
      }
      const std::vector<std::vector<double>> values =
          ReplayColumns(text, name, columns);
      const auto range = [&](std::size_t first, std::size_t count) {
        return std::vector<std::vector<double>>(values.begin() + first,
                                                values.begin() + first + count);
      };
      const std::vector<double>& time = values[0];
      if (time.size() < 2) throw CsvError(name + ": fewer than two samples");
      Json entry = {{"trial", trial},
                    {"label", ReplayTrialLabel(summary, trial)},
                    {"samples", time.size()},
                    {"t0", time.front()},
                    // Uniform ILC samples: the player needs no time column.
                    {"dt", (time.back() - time.front()) / (time.size() - 1.0)},
                    {"qpos", QuantisedColumns(range(1, nq))},
                    {"reference", QuantisedColumns(range(1 + nq, 3))},
                    {"force", QuantisedColumns(range(4 + nq, 3))}};
      trials.push_back(std::move(entry));
    } catch (const std::runtime_error& csv_error) {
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
