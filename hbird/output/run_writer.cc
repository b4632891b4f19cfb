#include "hbird/output/run_writer.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <system_error>

#include "hbird/base/csv_cell.h"
#include "hbird/base/json_number.h"
#include "hbird/base/sha256.h"
#include "hbird/base/text_file.h"
#include "hbird/base/version.h"
#include "hbird/output/previous_results.h"
#include "hbird/output/trial_csv_columns.h"
#include "hbird/plant/mujoco_messages.h"
#include "hbird/scenario/scenario_file.h"

namespace hbird {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;  // keys in the documented order

constexpr const char* kScenarioFile = "scenario.yaml";
constexpr const char* kSummaryFile = "summary.json";
constexpr const char* kTrialsFile = "trials.csv";
constexpr const char* kTimingFile = "timing.json";

Json ChannelObject(const std::array<double, 3>& values) {
  Json out = Json::object();
  for (std::size_t i = 0; i < kChannelNames.size(); ++i) {
    out[kChannelNames[i]] = JsonNumber<Json>(values[i]);
  }
  return out;
}

std::string Dump(const Json& json) {
  // Replace invalid UTF-8 (e.g. in a divergence message) instead of throwing.
  return json.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

void CheckRows(const Eigen::MatrixXd& matrix, Eigen::Index rows,
               Eigen::Index cols, const char* name, bool may_be_empty) {
  if (may_be_empty && matrix.size() == 0) return;
  if (matrix.rows() != rows || (cols >= 0 && matrix.cols() != cols)) {
    throw std::invalid_argument(fmt::format(
        "trial record: {} is {}x{}, expected {}x{}", name, matrix.rows(),
        matrix.cols(), rows, cols >= 0 ? fmt::format("{}", cols) : "nq"));
  }
}

// One row per sample; the columns are trial_csv_columns.h's.
std::string TimeSeriesCsv(const TrialRecord& record) {
  const Eigen::Index samples = record.time_s.size();
  CheckRows(record.reference_rad, samples, 3, "reference_rad", false);
  CheckRows(record.output_rad, samples, 3, "output_rad", false);
  CheckRows(record.requested_torque_nm, samples, 3, "requested_torque_nm",
            false);
  CheckRows(record.applied_torque_nm, samples, 3, "applied_torque_nm", false);
  CheckRows(record.disturbance_wrench, samples, 6, "disturbance_wrench", true);
  CheckRows(record.qpos, samples, -1, "qpos", true);

  const Eigen::Index nq = record.qpos.size() == 0 ? 0 : record.qpos.cols();
  const std::vector<TrialCsvGroup> groups =
      TrialCsvGroups(static_cast<int>(nq));
  // The matrix behind each group (nullptr: time_s). No wrench recorded is
  // no wrench; without a measurement model the law saw the output itself.
  const Eigen::MatrixXd no_wrench = Eigen::MatrixXd::Zero(samples, 6);
  const auto source_of =
      [&](const TrialCsvGroup& group) -> const Eigen::MatrixXd* {
    if (group.matrix == nullptr) return nullptr;
    if (group.matrix == &TrialRecord::disturbance_wrench &&
        record.disturbance_wrench.size() == 0) {
      return &no_wrench;
    }
    if (group.matrix == &TrialRecord::measured_rad &&
        record.measured_rad.rows() != samples) {
      return &record.output_rad;
    }
    return &(record.*group.matrix);
  };
  std::vector<const Eigen::MatrixXd*> sources;
  for (const TrialCsvGroup& group : groups) sources.push_back(source_of(group));

  fmt::memory_buffer out;
  auto inserter = std::back_inserter(out);
  const char* separator = "";
  for (const TrialCsvGroup& group : groups) {
    for (const std::string& name : group.names) {
      fmt::format_to(inserter, "{}{}", separator, name);
      separator = ",";
    }
  }
  fmt::format_to(inserter, "\n");
  for (Eigen::Index n = 0; n < samples; ++n) {
    separator = "";
    for (std::size_t g = 0; g < groups.size(); ++g) {
      for (std::size_t j = 0; j < groups[g].names.size(); ++j) {
        fmt::format_to(
            inserter, "{}{}", separator,
            sources[g] == nullptr ? record.time_s(n) : (*sources[g])(n, j));
        separator = ",";
      }
    }
    fmt::format_to(inserter, "\n");
  }
  return fmt::to_string(out);
}

// The names of the events covering a trial, ';'-separated.
std::string EventsCell(const std::vector<std::string>& names) {
  std::string joined;
  for (const std::string& name : names) {
    joined += (joined.empty() ? "" : ";") + name;
  }
  return CsvText(joined);
}

// Units in the names, like trial_NNN.csv's; law_gain is the law's own (its
// unit depends on the law).
// With `tracking:`, error_* are weighted and full_error_2norm_* follow
// (the unweighted norm over the whole trial); without, the columns a run
// always had.
std::string TrialsCsvHeader(bool weighted) {
  std::string header = "trial";
  for (const char* metric : {"error_2norm", "error_rms", "full_error_2norm"}) {
    if (!weighted && std::string_view(metric) == "full_error_2norm") break;
    for (const char* channel : kChannelNames) {
      header += fmt::format(",{}_{}_rad", metric, channel);
    }
  }
  return header + ",input_2norm_nm,saturated_samples,diverged,law_gain\n";
}

// A NaN (a diverged trial's norms, the last trial's law gain) is empty.
std::string TrialsCsvRow(const TrialMetrics& m, bool weighted) {
  std::string row = fmt::format("{}", m.trial);
  for (const auto* values : {&m.error_2norm, &m.error_rms_rad}) {
    for (double value : *values) row += "," + CsvNumber(value);
  }
  if (weighted) {
    for (double value : m.full_error_2norm) row += "," + CsvNumber(value);
  }
  return row + fmt::format(",{},{},{},{}\n", CsvNumber(m.input_2norm),
                           m.saturated_samples, m.diverged ? 1 : 0,
                           CsvNumber(m.law_gain));
}

void CreateDirectory(const std::string& directory) {
  std::error_code error;
  fs::create_directories(directory, error);
  if (error || !fs::is_directory(directory)) {
    throw OutputError(
        fmt::format("cannot create run directory '{}': {}", directory,
                    error ? error.message() : std::string("not a directory")));
  }
}

// The plant read this file a moment ago; a writer built without a flyable
// model (a test's record) has no model to hash, and says so by "".
std::string ModelSha256(const std::string& model_file) {
  try {
    return Sha256Hex(
        ReadTextFile(model_file, kMaxScenarioFileBytes, "model file"));
  } catch (const TextFileError&) {
    return "";
  }
}

}  // namespace

RunWriter::RunWriter(const Scenario& scenario, std::string directory,
                     std::vector<PluginRecord> plugins)
    : directory_(std::move(directory)),
      scenario_name_(scenario.name),
      law_name_(scenario.law.name),
      planned_trials_(scenario.trials),
      time_series_(scenario.output.time_series),
      events_(scenario.events),
      weighted_(scenario.tracking.Active()),
      trials_csv_(TrialsCsvHeader(weighted_)) {
  // Runs without events keep the columns they always had.
  if (!events_.empty()) {
    trials_csv_.back() = ',';
    trials_csv_ += "events\n";
  }
  CreateDirectory(directory_);
  // An earlier run's files are kept, not removed (previous_results.h).
  previous_results_ = MovePreviousResultsAside(directory_, RunResultNames());
  // Without output.directory: where a run is written is not part of it.
  const std::string resolved =
      EmitResolved(scenario, /*include_output_directory=*/false);
  provenance_ = Provenance{kVersion, MujocoVersion(), Sha256Hex(resolved),
                           scenario.seed, std::move(plugins)};
  provenance_.model_sha256 = ModelSha256(scenario.plant.model_file);
  WriteFileAtomically(PathOf(kScenarioFile), resolved);
  WriteTrialsCsv();
  WriteTiming();
  WriteSummary();
}

std::string RunWriter::PathOf(const std::string& file_name) const {
  return (fs::path(directory_) / file_name).string();
}

std::string RunWriter::summary_path() const { return PathOf(kSummaryFile); }

std::string RunWriter::TrialFileName(int trial) const {
  // Zero-padded so the files sort in trial order.
  const int width =
      std::max(3, static_cast<int>(fmt::format("{}", planned_trials_).size()));
  return fmt::format("trial_{:0{}}.csv", trial, width);
}

void RunWriter::AddTrial(const TrialRecord& record,
                         const TrialMetrics& metrics) {
  if (time_series_) {
    WriteFileAtomically(PathOf(TrialFileName(metrics.trial)),
                        TimeSeriesCsv(record));
  }
  trials_.push_back({metrics, record.divergence_reason, record.mujoco_warning,
                     record.mujoco_warning_time_s, record.disturbance_seeds,
                     record.measurement_seed});
  std::string row = TrialsCsvRow(metrics, weighted_);
  if (!events_.empty()) {
    row.back() = ',';
    row += EventsCell(metrics.events) + "\n";
  }
  trials_csv_ += row;
  WriteTrialsCsv();
  WriteTiming();
  WriteSummary();
}

void RunWriter::Finish(const CampaignResult& result, double total_elapsed_s) {
  finished_ = true;
  result_ = result;
  total_elapsed_s_ = total_elapsed_s;
  WriteTiming();
  WriteSummary();
}

void RunWriter::Fail(const std::string& message, double total_elapsed_s) {
  error_message_ = message.empty() ? "an error without a message" : message;
  total_elapsed_s_ = total_elapsed_s;
  WriteTiming();
  WriteSummary();
}

void RunWriter::WriteSummary() const {
  Json summary = Json::object();
  summary["scenario"] = scenario_name_;
  summary["law"] = law_name_;
  summary["provenance"] = {
      {"hbird_version", provenance_.hbird_version},
      {"mujoco_version", provenance_.mujoco_version},
      {"scenario_sha256", provenance_.scenario_sha256},
      {"model_sha256", provenance_.model_sha256},
      {"seed", provenance_.seed},
  };
  // Only when there are any: runs without plugins read as before.
  if (!provenance_.plugins.empty()) {
    Json plugins = Json::array();
    for (const PluginRecord& plugin : provenance_.plugins) {
      plugins.push_back({{"path", plugin.path},
                         {"sha256", plugin.sha256},
                         {"laws", plugin.law_names}});
    }
    summary["provenance"]["plugins"] = plugins;
  }
  Json trials = Json::array();
  bool any_diverged = false;
  for (const TrialEntry& entry : trials_) {
    const TrialMetrics& m = entry.metrics;
    Json trial = Json::object();
    trial["trial"] = m.trial;
    trial["error_2norm"] = ChannelObject(m.error_2norm);
    trial["error_rms_rad"] = ChannelObject(m.error_rms_rad);
    if (weighted_) trial["full_error_2norm"] = ChannelObject(m.full_error_2norm);
    trial["input_2norm"] = JsonNumber<Json>(m.input_2norm);
    trial["saturated_samples"] = m.saturated_samples;
    trial["diverged"] = m.diverged;
    // Extras, after the documented keys.
    trial["law_gain"] = JsonNumber<Json>(m.law_gain);
    if (m.diverged) trial["divergence_reason"] = entry.divergence_reason;
    if (!entry.mujoco_warning.empty()) {
      trial["mujoco_warning"] = {
          {"name", entry.mujoco_warning},
          {"time_s", JsonNumber<Json>(entry.mujoco_warning_time_s)}};
    }
    trial["disturbance_seeds"] = entry.disturbance_seeds;
    trial["measurement_seed"] = entry.measurement_seed;
    if (!events_.empty()) trial["events"] = m.events;
    any_diverged = any_diverged || m.diverged;
    trials.push_back(std::move(trial));
  }
  summary["trials"] = std::move(trials);
  if (weighted_) {
    summary["tracking"] = {
        {"weighted", true},
        {"note",
         "error_2norm and error_rms_rad are weighted by tracking: "
         "sqrt(sum w e^2) and sqrt(sum w e^2 / sum w), the error the law "
         "learns; full_error_2norm is the unweighted norm over the trial"}};
  }
  if (!events_.empty()) {
    Json events = Json::array();
    for (const EventSettings& event : events_) {
      Json set = Json::object();
      for (const EventAssignment& a : event.set) set[a.key] = a.value_yaml;
      events.push_back(
          {{"name", event.name},
           {"from_trial", event.from_trial},
           {"to_trial", event.to_trial},
           {"set", set},
           {"reset_law", event.reset_law},
           {"model_follows", event.model == EventModel::kFollows}});
    }
    summary["events"] = std::move(events);
  }
  summary["trials_planned"] = planned_trials_;
  summary["finished"] = finished_;
  summary["diverged"] = any_diverged || result_.diverged;
  summary["divergence_message"] = result_.divergence_message;
  summary["warnings"] = result_.warnings;
  summary["relative_degrees"] = result_.relative_degrees;
  // Why the trials end where they do, whoever reads the file: "running"
  // (written mid-campaign), "finished", "diverged" or "error".
  const bool diverged = any_diverged || result_.diverged;
  std::string reason = "running";
  std::string message;
  if (!error_message_.empty()) {
    reason = "error";
    message = error_message_;
  } else if (diverged) {
    reason = "diverged";
    message = result_.divergence_message;
    for (const TrialEntry& entry : trials_) {
      if (message.empty() && entry.metrics.diverged) {
        message = entry.divergence_reason;
      }
    }
  } else if (finished_) {
    reason = "finished";
  }
  summary["stopped"] = {{"reason", reason}, {"message", message}};
  WriteFileAtomically(PathOf(kSummaryFile), Dump(summary));
}

void RunWriter::WriteTrialsCsv() const {
  WriteFileAtomically(PathOf(kTrialsFile), trials_csv_);
}

void RunWriter::WriteTiming() const {
  Json timing = Json::object();
  Json trials = Json::array();
  for (const TrialEntry& entry : trials_) {
    trials.push_back(
        {{"trial", entry.metrics.trial},
         {"elapsed_s", JsonNumber<Json>(entry.metrics.elapsed_s)}});
  }
  timing["trials"] = std::move(trials);
  timing["total_elapsed_s"] =
      total_elapsed_s_ < 0 ? Json(nullptr) : JsonNumber<Json>(total_elapsed_s_);
  WriteFileAtomically(PathOf(kTimingFile), Dump(timing));
}

}  // namespace hbird
