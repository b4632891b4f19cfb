#include "hbird/matfile/run_mat.h"

#include <fmt/format.h>

#include <filesystem>
#include <regex>

#include "hbird/base/channels.h"
#include "hbird/matfile/mat_json.h"
#include "hbird/matfile/mat_variable.h"
#include "hbird/output/run_directory.h"
#include "hbird/report/report_directory.h"

namespace hbird {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// K x 3 of a per-channel metric, column-major (a column per channel).
std::vector<double> ChannelColumns(const Json& trials, const char* metric) {
  std::vector<double> values;
  for (const char* channel : kChannelNames) {
    for (const Json& trial : trials) {
      values.push_back(
          JsonFieldNumber(trial.value(metric, Json::object()), channel));
    }
  }
  return values;
}

std::vector<double> Column(const Json& trials, const char* key) {
  std::vector<double> values;
  for (const Json& trial : trials)
    values.push_back(JsonFieldNumber(trial, key));
  return values;
}

MatVariable EigenMatrix(std::string_view name, const Eigen::MatrixXd& m) {
  // Eigen's default storage is column-major, as MATLAB's.
  return MatMatrix(name, m.rows(), m.cols(),
                   std::vector<double>(m.data(), m.data() + m.size()));
}

// The events covering each trial ("gust; heavy"), "" where none: a K x 1
// cell, present when the run has events (summary.json's "events").
std::vector<std::string> EventNames(const Json& trials) {
  std::vector<std::string> names;
  for (const Json& trial : trials) {
    std::string joined;
    for (const Json& name : trial.value("events", Json::array())) {
      joined += (joined.empty() ? "" : "; ") +
                (name.is_string() ? name.get<std::string>() : name.dump());
    }
    names.push_back(joined);
  }
  return names;
}

MatVariable TrialsStruct(const Json& trials, bool events) {
  std::vector<bool> diverged;
  for (const Json& trial : trials)
    diverged.push_back(trial.value("diverged", false));
  const std::size_t k = trials.size();
  std::vector<MatVariable> fields;
  fields.push_back(MatColumn("trial", Column(trials, "trial")));
  fields.push_back(MatMatrix("error_2norm_rad", k, 3,
                             ChannelColumns(trials, "error_2norm")));
  fields.push_back(MatMatrix("error_rms_rad", k, 3,
                             ChannelColumns(trials, "error_rms_rad")));
  fields.push_back(MatColumn("input_2norm_nm", Column(trials, "input_2norm")));
  fields.push_back(
      MatColumn("saturated_samples", Column(trials, "saturated_samples")));
  fields.push_back(MatLogicalColumn("diverged", diverged));
  fields.push_back(MatColumn("law_gain", Column(trials, "law_gain")));
  if (events) {
    fields.push_back(MatStringCell("events", k, 1, EventNames(trials)));
  }
  return MatStruct("trials", std::move(fields));
}

// The trial files present, in trial order.
std::vector<std::pair<int, std::string>> TrialFiles(const std::string& dir) {
  static const std::regex kTrialFile(R"(trial_([0-9]+)\.csv)");
  std::vector<std::pair<int, std::string>> files;
  for (const std::string& name : FilesEndingWith(dir, ".csv")) {
    std::smatch match;
    if (std::regex_match(name, match, kTrialFile)) {
      files.emplace_back(std::stoi(match[1]), (fs::path(dir) / name).string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

MatVariable TimeSeries(const std::string& directory) {
  std::vector<std::vector<MatVariable>> elements;
  for (const auto& [trial, path] : TrialFiles(directory)) {
    const TrialRecord r = ReadTrialCsv(path, trial);
    std::vector<MatVariable> fields;
    fields.push_back(MatScalar("trial", trial));
    fields.push_back(EigenMatrix("t_s", r.time_s));
    fields.push_back(EigenMatrix("reference_rad", r.reference_rad));
    fields.push_back(EigenMatrix("output_rad", r.output_rad));
    fields.push_back(EigenMatrix("measured_rad", r.measured_rad));
    fields.push_back(EigenMatrix("u_requested_nm", r.requested_torque_nm));
    fields.push_back(EigenMatrix("u_applied_nm", r.applied_torque_nm));
    fields.push_back(EigenMatrix("disturbance_wrench", r.disturbance_wrench));
    elements.push_back(std::move(fields));
  }
  return MatStructArray("time_series", std::move(elements));
}

MatVariable Units() {
  std::vector<MatVariable> fields;
  for (const auto& [field, unit] :
       std::vector<std::pair<const char*, const char*>>{
           {"error_2norm_rad", "rad (2-norm over the trial's N samples)"},
           {"error_rms_rad", "rad"},
           {"input_2norm_nm", "N m (2-norm of the lifted ILC input)"},
           {"saturated_samples", "ILC samples with a rotor clipped"},
           {"law_gain", "the law's own (e.g. beta_k)"},
           {"events", "names of the events covering the trial, ; between"},
           {"t_s", "s"},
           {"reference_rad", "rad (columns roll, pitch, yaw; ZYX Euler)"},
           {"output_rad", "rad"},
           {"measured_rad", "rad (what the law saw: delay and noise)"},
           {"u_requested_nm", "N m (ILC input, held over the sample)"},
           {"u_applied_nm", "N m (mean rotor torque over the sample)"},
           {"disturbance_wrench",
            "fx fy fz in N, tx ty tz in N m (world axes, at the CoM)"}}) {
    fields.push_back(MatString(field, unit));
  }
  return MatStruct("units", std::move(fields));
}

}  // namespace

std::string WriteRunMat(const std::string& directory) {
  if (DetectReportKind(directory) != ReportKind::kRun) {
    throw ReportInputError(fmt::format(
        "'{}': expected a run directory (summary.json)", directory));
  }
  const Json summary =
      ReadJsonFile((fs::path(directory) / "summary.json").string());
  const Json trials = summary.value("trials", Json::array());
  if (!trials.is_array()) {
    throw ReportInputError(
        fmt::format("'{}': key 'trials': expected an array",
                    (fs::path(directory) / "summary.json").string()));
  }
  std::vector<std::string> warnings;
  for (const Json& w : summary.value("warnings", Json::array())) {
    warnings.push_back(w.is_string() ? w.get<std::string>() : w.dump());
  }
  std::vector<MatVariable> fields;
  fields.push_back(
      MatFromJson("scenario", summary.value("scenario", Json(""))));
  fields.push_back(MatFromJson("law", summary.value("law", Json(""))));
  fields.push_back(MatStringCell("channels", 1, 3, {"roll", "pitch", "yaw"}));
  fields.push_back(TrialsStruct(trials, summary.contains("events")));
  fields.push_back(TimeSeries(directory));
  fields.push_back(Units());
  fields.push_back(MatString(
      "scenario_yaml",
      ReadTextFileIfPresent((fs::path(directory) / "scenario.yaml").string())));
  fields.push_back(MatStructFromJson(
      "provenance", summary.value("provenance", Json::object())));
  fields.push_back(
      MatLogicalColumn("finished", {summary.value("finished", false)}));
  fields.push_back(
      MatLogicalColumn("diverged", {summary.value("diverged", false)}));
  fields.push_back(MatFromJson("divergence_message",
                               summary.value("divergence_message", Json(""))));
  fields.push_back(MatStringCell("warnings", 1, warnings.size(), warnings));
  const MatVariable run = MatStruct("run", std::move(fields));

  const std::string path = (fs::path(directory) / "run.mat").string();
  WriteMatFile(path, MatHeader("run"), {run.get()});
  return path;
}

}  // namespace hbird
