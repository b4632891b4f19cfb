#include "hbird/report/sweep_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <set>

#include "hbird/base/atomic_file.h"
#include "hbird/report/html_text.h"
#include "hbird/report/ratio_chart.h"
#include "hbird/report/report_directory.h"
#include "hbird/report/report_page.h"
#include "hbird/report/sweep_columns.h"
#include "hbird/report/sweep_table_file.h"

namespace hbird {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr const char* kPlaceholderFile = "SWEEP_FILE.yaml";

// A JSON number, a flag as 1 or 0 (so a column of them sorts), or NaN.
double NumberOrFlag(const Json& object, const char* key) {
  if (!object.is_object() || !object.contains(key)) return std::nan("");
  const Json& value = object.at(key);
  if (value.is_boolean()) return value.get<bool>() ? 1.0 : 0.0;
  return value.is_number() ? value.get<double>() : std::nan("");
}

std::string TextOf(const Json& object, const char* key) {
  if (!object.is_object() || !object.contains(key)) return "";
  const Json& value = object.at(key);
  return value.is_string() ? value.get<std::string>() : value.dump();
}

const Json& Section(const Json& c, const char* key) {
  static const Json kEmpty = Json::object();
  return c.contains(key) && c[key].is_object() ? c[key] : kEmpty;
}

// A swept value's label as the table shows it: a number, or a [list] of
// numbers, to 4 significant digits (sweep.json keeps them whole); anything
// else (a law's name) as written.
std::string ParameterLabel(const Json& parameter) {
  const std::string label = TextOf(parameter, "label");
  static const std::regex kNumber(
      R"([-+]?[0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?)");
  static const std::regex kNumbers(
      R"(\[?\s*[-+]?[0-9.]+(?:[eE][-+]?[0-9]+)?(?:\s*,\s*[-+]?[0-9.]+(?:[eE][-+]?[0-9]+)?)*\s*\]?)");
  if (!std::regex_match(label, kNumbers)) return label;
  std::string shown;
  std::size_t from = 0;
  for (auto m = std::sregex_iterator(label.begin(), label.end(), kNumber);
       m != std::sregex_iterator(); ++m) {
    shown += label.substr(from, m->position() - from);
    shown += FormatNumber(std::strtod(m->str().c_str(), nullptr));
    from = m->position() + m->length();
  }
  return shown + label.substr(from);
}

// "case 3 (inertia x2.0, norm-optimal)".
std::string CaseName(const Json& c) {
  std::string labels;
  for (const Json& p : c.value("parameters", Json::array())) {
    labels += (labels.empty() ? "" : ", ") + TextOf(p, "key") + " = " +
              ParameterLabel(p);
  }
  bool law_is_a_key = false;
  for (const Json& p : c.value("parameters", Json::array())) {
    law_is_a_key = law_is_a_key || TextOf(p, "key") == "law";
  }
  if (!law_is_a_key) {
    labels += (labels.empty() ? "law " : "; law ") + TextOf(c, "law");
  }
  return fmt::format("case {} ({})", c.value("case", -1), labels);
}

std::string RerunCommand(const Json& c, const std::string& directory,
                         const SweepSource& source) {
  std::string command =
      "hbird run " +
      ShellQuote(source.file.empty() ? kPlaceholderFile : source.file);
  for (const std::string& o : source.overrides) {
    command += " --set " + ShellQuote(o);
  }
  for (const Json& o : c.value("overrides", Json::array())) {
    command +=
        " --set " + ShellQuote(o.is_string() ? o.get<std::string>() : o.dump());
  }
  const std::string out =
      (fs::path(directory) / fmt::format("case_{:05}_run", c.value("case", -1)))
          .string();
  return command + " --out " + ShellQuote(out) + " --render";
}

// Worst first: failed to run, diverged, then by final ratio (NaN as worst).
double Badness(const Json& c) {
  if (!TextOf(c, "error").empty()) return 3e300;
  const Json& measured = Section(c, "measured");
  if (measured.value("diverged", false)) return 2e300;
  const double ratio = NumberOrFlag(measured, "final_ratio");
  return std::isnan(ratio) ? 1e300 : ratio;
}

// What robustness.png groups a case under: the labels of the swept settings
// that are not numbers and take more than one value, or "" (one group).
std::vector<std::string> SeriesOfCases(const Json& cases,
                                       std::size_t num_keys) {
  std::vector<bool> numeric(num_keys, true);
  std::vector<std::set<std::string>> labels(num_keys);
  for (const Json& c : cases) {
    const Json parameters = c.value("parameters", Json::array());
    for (std::size_t a = 0; a < num_keys && a < parameters.size(); ++a) {
      if (!parameters[a].value("value", Json()).is_number()) numeric[a] = false;
      labels[a].insert(TextOf(parameters[a], "label"));
    }
  }
  std::vector<std::string> series;
  for (const Json& c : cases) {
    const Json parameters = c.value("parameters", Json::array());
    std::string group;
    for (std::size_t a = 0; a < num_keys && a < parameters.size(); ++a) {
      if (numeric[a] || labels[a].size() < 2) continue;
      group += (group.empty() ? "" : ", ") + TextOf(parameters[a], "label");
    }
    series.push_back(group);
  }
  return series;
}

// How the certified region (docs/robustness.md) met the measured outcome.
std::string CertificateParagraph(const Json& cases) {
  int certified = 0, broken = 0, without = 0;
  for (const Json& c : cases) {
    const Json& p = Section(c, "predicted");
    const Json v =
        p.is_object() ? p.value("certified_monotone", Json()) : Json();
    if (!v.is_boolean()) {
      ++without;
      continue;
    }
    if (!v.get<bool>()) continue;
    ++certified;
    if (!Section(c, "measured").value("monotone", false)) ++broken;
  }
  std::string text = fmt::format(
      "<p id=\"certified\">Certified monotone (||I - G_true L||_2 &lt; 1 on "
      "the case's linearised plant, a fixed linear law only; squares in "
      "robustness.png): {} of {} cases",
      certified, cases.size());
  if (without > 0) {
    text += fmt::format(
        "; {} without a certificate (a law whose gain varies or that is not "
        "u + L e, or E not formed)",
        without);
  }
  text += broken == 0 ? ". No certified case was measured non-monotone."
                      : fmt::format(
                            ". <strong>{} certified case(s) were "
                            "measured non-monotone</strong> (the "
                            "nonlinear plant or noise left the "
                            "linear model).",
                            broken);
  return text + "</p>\n";
}

}  // namespace

std::string SweepReportHtml(const std::string& directory,
                            const SweepSource& source) {
  const SweepTableFile file = ReadSweepTableFile(directory);
  const Json& table = file.table;
  const Json& cases = file.cases();
  const std::vector<std::string>& keys = file.keys;
  const std::string name = TextOf(table, "name");

  std::string html = PageBegin("hbird sweep: " + name);
  html += "<h1 id=\"sweep-name\">" + HtmlEscape(name) + "</h1>\n<dl>\n";
  std::string keys_text;
  for (const std::string& key : keys) {
    keys_text += (keys_text.empty() ? "" : ", ") + key;
  }
  for (const auto& [term, value] :
       std::vector<std::pair<std::string, std::string>>{
           {"sweep id", TextOf(table, "sweep_id")},
           {"mode", TextOf(table, "mode")},
           {"keys", keys_text},
           {"cases", fmt::format("{} here of {}", cases.size(),
                                 TextOf(table, "total_cases"))},
           {"sweep file", source.file.empty()
                              ? std::string("not recorded in sweep.json; "
                                            "replace SWEEP_FILE.yaml below")
                              : source.file}}) {
    html +=
        "<dt>" + HtmlEscape(term) + "</dt><dd>" + HtmlEscape(value) + "</dd>\n";
  }
  html += "</dl>\n";

  html += "<h2 id=\"robustness\">Robustness map</h2>\n";
  const std::string figure = EmbeddedPngFigure(
      (fs::path(directory) / "robustness.png").string(),
      "Measured final error ratio ||e_K|| / ||e_1|| over the sweep");
  html += figure.empty() ? "<p>No robustness.png (gnuplot missing?).</p>\n"
                         : figure;
  html += CertificateParagraph(cases);
  std::vector<RatioPoint> points;
  const std::vector<std::string> series = SeriesOfCases(cases, keys.size());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Json& c = cases[i];
    points.push_back({series[i].empty() ? TextOf(c, "law") : series[i],
                      NumberOrFlag(Section(c, "predicted"), "final_ratio"),
                      NumberOrFlag(Section(c, "measured"), "final_ratio")});
  }
  int left_out = 0;
  const std::string chart = PredictedVsMeasuredSvg(points, &left_out);
  if (!chart.empty()) {
    html += "<figure>" + chart +
            "<figcaption id=\"ratio-chart-caption\">Predicted against "
            "measured final ratio, a point per case, coloured as in "
            "robustness.png (on the dashed diagonal they agree)." +
            (left_out > 0
                 ? fmt::format(" {} case(s) not drawn (diverged, failed or no "
                               "prediction).",
                               left_out)
                 : std::string()) +
            "</figcaption></figure>\n";
  }

  std::vector<const Json*> ranked;
  for (const Json& c : cases) ranked.push_back(&c);
  std::stable_sort(
      ranked.begin(), ranked.end(),
      [](const Json* a, const Json* b) { return Badness(*a) > Badness(*b); });
  html += "<h2 id=\"worst\">Worst cases</h2>\n<ol id=\"worst-cases\">\n";
  const std::size_t named =
      std::min<std::size_t>(ranked.size(), kWorstCasesNamed);
  for (std::size_t i = 0; i < named; ++i) {
    const Json& c = *ranked[i];
    const Json& measured = Section(c, "measured");
    std::string verdict =
        !TextOf(c, "error").empty() ? "failed: " + TextOf(c, "error")
        : measured.value("diverged", false)
            ? "diverged: " + TextOf(measured, "divergence")
            : "final ratio " +
                  FormatNumber(NumberOrFlag(measured, "final_ratio")) +
                  (measured.value("monotone", false) ? ", monotone"
                                                     : ", not monotone");
    html += fmt::format("<li>{}: {}<br><code>{}</code></li>\n",
                        HtmlEscape(CaseName(c)), HtmlEscape(verdict),
                        HtmlEscape(RerunCommand(c, directory, source)));
  }
  html += "</ol>\n";

  std::vector<std::string> headings = {"case"};
  headings.insert(headings.end(), keys.begin(), keys.end());
  // A swept law already has its column (as in sweep.csv).
  const bool law_column = !SweepLawIsSwept(keys);
  if (law_column) headings.push_back("law");
  const std::vector<SweepColumn> columns = SweepColumnsOf(cases);
  for (const SweepColumn& column : columns) {
    if (!column.heading.empty()) headings.emplace_back(column.heading);
  }
  headings.push_back("re-run and render");
  std::vector<std::vector<TableCell>> rows;
  for (const Json& c : cases) {
    const Json& m = Section(c, "measured");
    std::vector<TableCell> row = {NumberCell(c["case"].get<int>())};
    const Json parameters = c.value("parameters", Json::array());
    for (std::size_t i = 0; i < keys.size(); ++i) {
      if (i >= parameters.size()) {
        row.push_back(EmptyCell());
        continue;
      }
      TableCell cell = TextCell(ParameterLabel(parameters[i]));
      const double value = NumberOrFlag(parameters[i], "value");
      if (!std::isnan(value)) cell.sort_value = value;
      row.push_back(cell);
    }
    if (law_column) row.push_back(TextCell(TextOf(c, "law")));
    for (const SweepColumn& column : columns) {
      if (column.heading.empty()) continue;
      const Json& value = SweepCellValue(c, column);
      TableCell cell;
      switch (column.value) {
        case SweepValue::kFlag:
          cell = TextCell(
              value.is_boolean() ? (value.get<bool>() ? "yes" : "no") : "");
          break;
        case SweepValue::kNumber:
        case SweepValue::kTrials:
          cell = NumberCell(value.is_boolean() ? (value.get<bool>() ? 1.0 : 0.0)
                            : value.is_number() ? value.get<double>()
                                                : std::nan(""));
          break;
        case SweepValue::kText:
          cell = TextCell(value.is_null()     ? ""
                          : value.is_string() ? value.get<std::string>()
                                              : value.dump());
          break;
      }
      // What a reader should see at once: a diverged case, a ratio that
      // did not fall, a certificate the case broke, a disagreement, an
      // error.
      const std::string_view name = column.name;
      if (name == "diverged" && m.value("diverged", false)) {
        cell.css_class = "text bad";
      } else if (name == "final_ratio" &&
                 !(cell.sort_value.value_or(NAN) < 1.0)) {
        cell.css_class = "bad";
      } else if (name == "certified_monotone" && cell.html == "yes" &&
                 !m.value("monotone", false)) {
        cell.css_class = "text bad";
      } else if (name == "agree" && cell.html == "no") {
        cell.css_class = "text warn";
      } else if (name == "error" && !cell.html.empty()) {
        cell.css_class = "text bad";
      }
      row.push_back(cell);
    }
    // A case re-run with its command has its own page (with the replay).
    const std::string case_page =
        fmt::format("case_{:05}_run/report.html", c.value("case", -1));
    std::error_code missing;
    const std::string link =
        fs::is_regular_file(fs::path(directory) / case_page, missing)
            ? "<br><a class=\"case-report\" href=\"" +
                  HtmlEscape(UrlPathEscape(case_page)) +
                  "\">its report and 3D replay</a>"
            : "";
    row.push_back({"<code>" + HtmlEscape(RerunCommand(c, directory, source)) +
                       "</code>" + link,
                   std::nullopt, "text cmd"});
    rows.push_back(std::move(row));
  }
  html +=
      "<h2 id=\"cases\">Cases</h2>\n<p>Click a heading to sort. Ratios "
      "are ||e_K|| / ||e_1|| (all channels); red: not below 1.</p>\n";
  std::vector<std::string> tooltips = {"case number in sweep.json"};
  for (const std::string& key : keys) {
    tooltips.push_back("the swept value of " + key +
                       " (4 significant digits; sweep.json has it whole)");
  }
  if (law_column) tooltips.push_back("the law the case ran");
  tooltips.insert(
      tooltips.end(),
      {"a trial left the stand's limits or went non-finite",
       "every trial's error 2-norm below the one before",
       "||e_K|| / ||e_1||, last trial over first, all channels",
       "mean contraction per trial, (||e_K|| / ||e_1||)^(1/(K-1))",
       "the last trial's error over the one before it",
       "the first trial whose error is below 10% of trial 1's",
       "the first trial whose error is below 1% of trial 1's",
       "final ratio the lifted model predicts (before running)",
       "contraction per trial the model predicts",
       "spectral radius of the model's error map E (below 1: converges)",
       "2-norm of E (below 1: monotone convergence)",
       "||I - G_true L||_2 < 1 for a fixed linear law: monotone convergence "
       "guaranteed on the linearised plant (docs/robustness.md); empty: the "
       "law has no such certificate",
       "prediction and measurement agree on convergence",
       "why the case could not run",
       "the shell command that re-runs this case and renders its videos"});
  html += "<div class=\"wide\">\n" +
          SortableTable("cases-table", headings, rows, tooltips) + "</div>\n";
  return html + PageEnd();
}

std::string WriteSweepReport(const std::string& directory,
                             const SweepSource& source) {
  const std::string path = (fs::path(directory) / "report.html").string();
  WriteFileAtomically(path, SweepReportHtml(directory, source));
  return path;
}

}  // namespace hbird
