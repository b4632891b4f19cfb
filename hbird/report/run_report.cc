#include "hbird/report/run_report.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

#include "hbird/base/atomic_file.h"
#include "hbird/base/channels.h"
#include "hbird/base/round_off.h"
#include "hbird/base/sha256.h"
#include "hbird/base/time_plot_frame.h"
#include "hbird/report/html_text.h"
#include "hbird/report/replay_data.h"
#include "hbird/report/replay_section.h"
#include "hbird/report/report_directory.h"
#include "hbird/report/report_page.h"

namespace hbird {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// A JSON number, or NaN for null (how summary.json writes NaN and inf).
double NumberOf(const Json& object, const char* key) {
  if (!object.is_object() || !object.contains(key)) return std::nan("");
  const Json& value = object.at(key);
  return value.is_number() ? value.get<double>() : std::nan("");
}

std::string StringOf(const Json& object, const char* key) {
  if (!object.is_object() || !object.contains(key)) return "";
  const Json& value = object.at(key);
  return value.is_string() ? value.get<std::string>() : value.dump();
}

// The fields of summary.json the page needs, checked for their types.
struct RunSummary {
  Json json;
  std::string scenario;
  std::string law;
  Json trials;  // array
};

RunSummary ReadSummary(const std::string& directory) {
  const std::string path = (fs::path(directory) / "summary.json").string();
  RunSummary summary{ReadJsonFile(path), "", "", Json::array()};
  const Json& json = summary.json;
  const auto require = [&](const char* key, bool ok, const char* expected) {
    if (!json.is_object() || !json.contains(key) || !ok) {
      throw ReportInputError(
          fmt::format("'{}': key '{}': expected {}", path, key, expected));
    }
  };
  require("scenario",
          json.is_object() && json.contains("scenario") &&
              json["scenario"].is_string(),
          "a string");
  require(
      "trials",
      json.is_object() && json.contains("trials") && json["trials"].is_array(),
      "an array of trials");
  summary.scenario = json["scenario"].get<std::string>();
  summary.law = StringOf(json, "law");
  summary.trials = json["trials"];
  for (const Json& trial : summary.trials) {
    if (!trial.is_object() || !trial.contains("trial") ||
        !trial["trial"].is_number_integer()) {
      throw ReportInputError(fmt::format(
          "'{}': key 'trials': expected objects with an integer 'trial'",
          path));
    }
  }
  return summary;
}

// The scenario's description, from the resolved YAML ("" if none).
std::string DescriptionOf(const std::string& yaml_text) {
  try {
    const YAML::Node root = YAML::Load(yaml_text);
    if (root.IsMap() && root["description"] && root["description"].IsScalar()) {
      return root["description"].as<std::string>();
    }
  } catch (const YAML::Exception&) {
    // The page still shows the file as text.
  }
  return "";
}

// The paper table the resolved scenario declares (paper_table: 3 or 4), or
// 0 (none, or a scenario.yaml that does not parse).
int DeclaredPaperTable(const std::string& yaml_text) {
  try {
    const YAML::Node root = YAML::Load(yaml_text);
    if (root.IsMap() && root["paper_table"] && root["paper_table"].IsScalar()) {
      const std::string text = root["paper_table"].Scalar();
      if (text == "3" || text == "4") return std::stoi(text);
    }
  } catch (const YAML::Exception&) {
  }
  return 0;
}

std::string DefinitionList(
    const std::vector<std::pair<std::string, std::string>>& items) {
  std::string html = "<dl>\n";
  for (const auto& [term, html_value] : items) {
    html += "<dt>" + HtmlEscape(term) + "</dt><dd>" + html_value + "</dd>\n";
  }
  return html + "</dl>\n";
}

}  // namespace

std::string ChannelRatiosHtml(const Json& trials) {
  if (trials.size() < 2) return "(one trial)";
  std::string html;
  for (const char* channel : kChannelNames) {
    const double first =
        NumberOf(trials.front().value("error_2norm", Json()), channel);
    const double last =
        NumberOf(trials.back().value("error_2norm", Json()), channel);
    // A ratio over round-off (yaw under a roll/pitch reference: 1e-15 over
    // 1e-15) or over nothing is no result: a dash, and why, on hover.
    std::string value;
    if (!std::isfinite(first) || !std::isfinite(last)) {
      value =
          "<abbr class=\"no-ratio\" title=\"no error norm recorded "
          "(diverged trial?)\">&ndash;</abbr>";
    } else if (first < kRoundOffErrorRad) {
      value = fmt::format(
          "<abbr class=\"no-ratio\" title=\"trial 1's error ({}) is "
          "below {:g} rad, round-off: no meaningful ratio\">&ndash;</abbr>",
          HtmlEscape(fmt::format("{:.3g} rad", first)), kRoundOffErrorRad);
    } else {
      value = HtmlEscape(FormatNumber(last / first));
    }
    html += fmt::format("{}{} {}", html.empty() ? "" : ", ", channel, value);
  }
  return html;
}

namespace {

std::string StatusSection(const RunSummary& summary) {
  const Json& json = summary.json;
  std::string html =
      "<h2 id=\"status\">Warnings, saturation, divergence</h2>\n";
  std::vector<std::string> items;
  if (json.contains("warnings") && json["warnings"].is_array()) {
    for (const Json& warning : json["warnings"]) {
      items.push_back("warning: " + (warning.is_string()
                                         ? warning.get<std::string>()
                                         : warning.dump()));
    }
  }
  long long saturated_total = 0;
  int saturated_trials = 0;
  for (const Json& trial : summary.trials) {
    const double samples = NumberOf(trial, "saturated_samples");
    if (samples > 0) {
      saturated_total += static_cast<long long>(samples);
      ++saturated_trials;
    }
    if (trial.value("diverged", false)) {
      items.push_back(fmt::format("trial {} diverged: {}",
                                  trial["trial"].get<int>(),
                                  StringOf(trial, "divergence_reason")));
    }
  }
  if (saturated_trials > 0) {
    items.push_back(
        fmt::format("rotor commands clipped in {} sample(s) over {} trial(s)",
                    saturated_total, saturated_trials));
  }
  const std::string message = StringOf(json, "divergence_message");
  if (!message.empty() && message != "\"\"") {
    items.push_back("divergence: " + message);
  }
  if (!json.value("finished", true)) {
    items.push_back(
        fmt::format("the campaign did not finish: {} of {} trials written",
                    summary.trials.size(), StringOf(json, "trials_planned")));
  }
  if (items.empty()) {
    return html +
           "<p id=\"status-ok\">No warnings, no saturated samples, no "
           "divergence.</p>\n";
  }
  html += "<ul class=\"warnings\">\n";
  for (const std::string& item : items) {
    html += "<li>" + HtmlEscape(item) + "</li>\n";
  }
  return html + "</ul>\n";
}

std::string TrialsSection(const RunSummary& summary, int paper_table,
                          const std::optional<PaperReference>& paper) {
  const bool events = summary.json.contains("events");
  std::vector<std::string> headings = {"trial (k)"};
  for (const char* channel : kChannelNames) {
    headings.push_back(fmt::format("error 2-norm {} (rad)", channel));
  }
  for (const char* channel : kChannelNames) {
    headings.push_back(fmt::format("RMS {} (rad)", channel));
  }
  headings.insert(headings.end(),
                  {"input 2-norm (N m)", "saturated samples (samples)",
                   "diverged (yes/no)", "law gain (the law's unit)"});
  if (events) headings.push_back("events (covering the trial)");
  if (paper) {
    for (const PaperReference::Column& column : paper->columns) {
      headings.push_back(
          fmt::format("paper: {} ({}, rad)", column.label, column.channel));
    }
  }
  std::vector<std::vector<TableCell>> rows;
  for (const Json& trial : summary.trials) {
    const int k = trial["trial"].get<int>();
    const bool diverged = trial.value("diverged", false);
    std::vector<TableCell> row = {NumberCell(k)};
    for (const char* metric : {"error_2norm", "error_rms_rad"}) {
      for (const char* channel : kChannelNames) {
        row.push_back(
            NumberCell(NumberOf(trial.value(metric, Json()), channel)));
      }
    }
    row.push_back(NumberCell(NumberOf(trial, "input_2norm")));
    TableCell saturated = NumberCell(NumberOf(trial, "saturated_samples"));
    if (saturated.sort_value.value_or(0) > 0) saturated.css_class = "warn";
    row.push_back(saturated);
    TableCell diverged_cell = TextCell(diverged ? "yes" : "no");
    if (diverged) diverged_cell.css_class = "text bad";
    row.push_back(diverged_cell);
    row.push_back(NumberCell(NumberOf(trial, "law_gain")));
    if (events) {
      std::string names;
      for (const Json& name : trial.value("events", Json::array())) {
        names += (names.empty() ? "" : "; ") +
                 (name.is_string() ? name.get<std::string>() : name.dump());
      }
      row.push_back(TextCell(names));
    }
    if (paper) {
      for (const PaperReference::Column& column : paper->columns) {
        TableCell cell = EmptyCell();
        for (std::size_t i = 0; i < paper->trials.size(); ++i) {
          if (paper->trials[i] == k && i < column.values.size()) {
            cell = NumberCell(column.values[i]);
          }
        }
        cell.css_class = "paper";
        row.push_back(cell);
      }
    }
    rows.push_back(std::move(row));
  }
  std::string html = "<h2 id=\"trials\">Trials</h2>\n";
  if (paper) {
    html += fmt::format(
        "<p id=\"paper-note\">Beside hbird's values: Foudeh, Luk &amp; "
        "Whidborne (2020), {}, {}, at the trials it reports (the scenario "
        "declares <code>paper_table: {}</code>).</p>\n",
        HtmlEscape(paper->table_title), HtmlEscape(paper->law_label),
        paper_table);
  } else if (paper_table != 0) {
    html += fmt::format(
        "<p id=\"paper-note\">The scenario declares <code>paper_table: "
        "{}</code>, but that table has no row for the law <code>{}</code>: "
        "no paper values to set beside these.</p>\n",
        paper_table, HtmlEscape(summary.law));
  }
  html += "<p>Click a heading to sort.</p>\n";
  std::vector<std::string> tooltips = {"trial number, 1-based"};
  for (const char* channel : kChannelNames) {
    tooltips.push_back(fmt::format(
        "2-norm of the {} tracking error r - y over the trial", channel));
  }
  for (const char* channel : kChannelNames) {
    tooltips.push_back(fmt::format("root mean square {} error", channel));
  }
  tooltips.insert(tooltips.end(),
                  {"2-norm of the lifted ILC input u_k",
                   "ILC samples in which a rotor command was clipped",
                   "the trial left the stand's limits or went non-finite",
                   "the law's own gain (e.g. beta_k), empty if it has none"});
  if (events) tooltips.push_back("the scenario's events flown in this trial");
  return html + SortableTable("trials-table", headings, rows, tooltips);
}

// The time plots carry their time axis (t0 t1 left right, the last two as
// fractions of the width, base/time_plot_frame.h) for the replay's cursor.
std::string PlotsSection(const std::string& directory,
                         const ReplayData& replay) {
  std::string time_axis;
  if (!replay.json.is_null()) {
    const nlohmann::json& first = replay.json["trials"][0];
    const double t0 = first["t0"].get<double>();
    const double t1 =
        t0 + first["dt"].get<double>() * (first["samples"].get<double>() - 1);
    time_axis = fmt::format("data-time-axis=\"{} {} {} {}\"", t0, t1,
                            kTimeAxisLeftFraction, kTimeAxisRightFraction);
  }
  std::string figures;
  for (const auto& [file, caption] :
       std::vector<std::pair<const char*, const char*>>{
           {"convergence.png", "Convergence: error 2-norm per trial"},
           {"convergence_relative.png",
            "Convergence relative to trial 1: e_k / e_1"},
           {"tracking.png", "Tracking: reference and output"},
           {"error.png", "Tracking error r - y of the same trials"},
           {"input.png", "Input: 2-norm per trial and the ILC input"}}) {
    const bool time_plot = std::string_view(file) == "tracking.png" ||
                           std::string_view(file) == "error.png";
    figures += EmbeddedPngFigure((fs::path(directory) / file).string(), caption,
                                 time_plot ? time_axis : "");
  }
  if (figures.empty()) {
    figures =
        "<p>No plots in this directory (run without --no-plots, with "
        "gnuplot installed).</p>\n";
  }
  return "<h2 id=\"plots\">Plots</h2>\n" + figures;
}

std::string VideosSection(const std::string& directory) {
  const std::vector<std::string> videos = FilesEndingWith(directory, ".mp4");
  std::string html = "<h2 id=\"videos\">Videos</h2>\n";
  if (videos.empty()) {
    return html +
           "<p>No videos rendered (<code>hbird run --render</code> or "
           "<code>hbird render DIR</code>, then <code>hbird report "
           "DIR</code>).</p>\n";
  }
  for (const std::string& video : videos) html += VideoFigure(video);
  return html;
}

std::string ProvenanceSection(const RunSummary& summary,
                              const std::string& scenario_text) {
  std::vector<std::pair<std::string, std::string>> items;
  const Json provenance = summary.json.value("provenance", Json::object());
  if (provenance.is_object()) {
    for (const auto& [key, value] : provenance.items()) {
      items.emplace_back(
          key, "<code>" +
                   HtmlEscape(value.is_string() ? value.get<std::string>()
                                                : value.dump()) +
                   "</code>");
    }
  }
  if (summary.json.contains("relative_degrees")) {
    items.emplace_back("relative degrees",
                       HtmlEscape(summary.json["relative_degrees"].dump()));
  }
  const std::string recorded = StringOf(provenance, "scenario_sha256");
  if (!scenario_text.empty() && !recorded.empty()) {
    items.emplace_back("scenario.yaml", Sha256Hex(scenario_text) == recorded
                                            ? "matches scenario_sha256"
                                            : "<span class=\"status-bad\">"
                                              "differs from scenario_sha256 "
                                              "(edited after the run)</span>");
  }
  return "<h2 id=\"provenance\">Provenance</h2>\n" + DefinitionList(items);
}

}  // namespace

std::string RunReportHtml(const std::string& directory,
                          const PaperReferenceLookup& paper) {
  if (DetectReportKind(directory) != ReportKind::kRun) {
    throw ReportInputError(fmt::format(
        "'{}': expected a run directory (summary.json)", directory));
  }
  const RunSummary summary = ReadSummary(directory);
  const std::string scenario_text =
      ReadTextFileIfPresent((fs::path(directory) / "scenario.yaml").string());
  const std::string description = DescriptionOf(scenario_text);
  const int paper_table = DeclaredPaperTable(scenario_text);
  const std::optional<PaperReference> reference =
      paper && paper_table != 0 ? paper(paper_table, summary.law)
                                : std::nullopt;

  const bool diverged = summary.json.value("diverged", false);
  std::string html = PageBegin("hbird run: " + summary.scenario);
  html +=
      "<h1 id=\"scenario-name\">" + HtmlEscape(summary.scenario) + "</h1>\n";
  html += "<p class=\"description\" id=\"scenario-description\">" +
          HtmlEscape(description) + "</p>\n";
  html += DefinitionList({
      {"law", "<code>" + HtmlEscape(summary.law) + "</code>"},
      {"trials",
       HtmlEscape(fmt::format("{} written of {} planned", summary.trials.size(),
                              StringOf(summary.json, "trials_planned")))},
      {"result", diverged ? "<span class=\"status-bad\">diverged</span>"
                          : HtmlEscape(summary.json.value("finished", false)
                                           ? "finished"
                                           : "not finished")},
      {"last / first error 2-norm", ChannelRatiosHtml(summary.trials)},
  });
  html += StatusSection(summary);
  html += TrialsSection(summary, paper_table, reference);
  ReplayData replay;
  try {
    replay = ReadReplayData(directory, summary.json);
  } catch (const std::exception& error) {
    replay = ReplayData{nlohmann::json(), error.what(), {}};
  }
  html += ReplaySection(replay);
  html += PlotsSection(directory, replay);
  html += VideosSection(directory);
  html += ProvenanceSection(summary, scenario_text);
  html +=
      "<h2 id=\"scenario\">Resolved scenario (scenario.yaml)</h2>\n<pre "
      "id=\"scenario-yaml\">" +
      HtmlEscape(scenario_text) + "</pre>\n";
  return html + PageEnd();
}

std::string WriteRunReport(const std::string& directory,
                           const PaperReferenceLookup& paper) {
  const std::string path = (fs::path(directory) / "report.html").string();
  WriteFileAtomically(path, RunReportHtml(directory, paper));
  return path;
}

}  // namespace hbird
