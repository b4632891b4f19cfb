// report.html from hand-written run and sweep directories: user text is
// escaped, the tables carry summary.json's / sweep.json's numbers exactly,
// the worst sweep cases come first, and bad directories are one-line
// errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "hbird/report/html_text.h"
#include "hbird/report/ratio_chart.h"
#include "hbird/report/replay_data.h"
#include "hbird/report/replay_section.h"
#include "hbird/report/report_directory.h"
#include "hbird/report/run_report.h"
#include "hbird/report/sweep_report.h"
#include "tests/support/temp_dir.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr const char* kHostileName = "<script>alert(\"name\")</script> & 'co'";
constexpr const char* kHostileDescription =
    "<img src=x onerror=alert(1)> \"quoted\" & <b>bold</b>";

class ReportTest : public ::testing::Test {
 protected:
  void SetUp() override { root_ = temp_.path(); }

  // A run directory as RunWriter lays it out, with two trials.
  fs::path WriteRun(const std::string& name, const std::string& description) {
    const fs::path dir = root_ / "run";
    fs::create_directories(dir);
    Json summary = {
        {"scenario", name},
        {"law", "gradient-optimal"},
        {"provenance",
         {{"hbird_version", "0.1.0+test"},
          {"mujoco_version", "2.2.2"},
          {"scenario_sha256", "00"},
          {"seed", 7}}},
        {"trials", Json::array()},
        {"trials_planned", 2},
        {"finished", true},
        {"diverged", false},
        {"divergence_message", ""},
        {"warnings", {"beta is large & <unsafe>"}},
    };
    for (int k = 1; k <= 2; ++k) {
      summary["trials"].push_back(
          {{"trial", k},
           {"error_2norm",
            {{"roll", 1.9200000000000002 / k},
             {"pitch", 0.1 / (3.0 * k)},
             {"yaw", 0.0}}},
           {"error_rms_rad",
            {{"roll", 0.06}, {"pitch", 0.05}, {"yaw", nullptr}}},
           {"input_2norm", 0.3 * k},
           {"saturated_samples", k == 2 ? 4 : 0},
           {"diverged", false},
           {"law_gain", 12.5}});
    }
    std::ofstream(dir / "summary.json") << summary.dump(2);
    YamlFile(dir / "scenario.yaml", name, description);
    return dir;
  }

  static void YamlFile(const fs::path& path, const std::string& name,
                       const std::string& description) {
    // Double-quoted YAML scalars: escape backslash and quote.
    const auto quoted = [](const std::string& text) {
      std::string out = "\"";
      for (char c : text) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
      }
      return out + "\"";
    };
    std::ofstream(path) << "name: " << quoted(name)
                        << "\ndescription: " << quoted(description)
                        << "\ntrials: 2\n";
  }

  ::hbird::testing::TemporaryDirectory temp_{"hbird_report_"};
  fs::path root_;
};

TEST(HtmlTextTest, EscapesEveryMarkupCharacter) {
  EXPECT_EQ(HtmlEscape("<a href=\"x\">Tom & 'Jerry'</a>"),
            "&lt;a href=&quot;x&quot;&gt;Tom &amp; &#39;Jerry&#39;&lt;/a&gt;");
  EXPECT_EQ(UrlPathEscape("a b/c?.mp4"), "./a%20b/c%3F.mp4");
  EXPECT_EQ(ShellQuote("plain-word_1.yaml"), "plain-word_1.yaml");
  EXPECT_EQ(ShellQuote("x=[1, 2]"), "'x=[1, 2]'");
  EXPECT_EQ(ShellQuote("it's"), "'it'\\''s'");
}

TEST(HtmlTextTest, Base64MatchesRfc4648Vectors) {
  // RFC 4648, section 10.
  EXPECT_EQ(Base64(""), "");
  EXPECT_EQ(Base64("f"), "Zg==");
  EXPECT_EQ(Base64("fo"), "Zm8=");
  EXPECT_EQ(Base64("foo"), "Zm9v");
  EXPECT_EQ(Base64("foobar"), "Zm9vYmFy");
}

TEST_F(ReportTest, UserTextIsEscapedAndInjectsNoElement) {
  const fs::path dir = WriteRun(kHostileName, kHostileDescription);
  const std::string html = RunReportHtml(dir.string());
  EXPECT_THAT(html, HasSubstr(HtmlEscape(kHostileName)));
  EXPECT_THAT(html, HasSubstr(HtmlEscape(kHostileDescription)));
  EXPECT_THAT(html,
              HasSubstr("&lt;script&gt;alert(&quot;name&quot;)&lt;/script&gt; "
                        "&amp; &#39;co&#39;"));
  EXPECT_THAT(html, Not(HasSubstr("<img src=x")));
  EXPECT_THAT(html, Not(HasSubstr("<b>bold")));
  EXPECT_THAT(html, Not(HasSubstr("<unsafe>")));
  // The page's own script is the only one.
  const std::regex script_tag("<script", std::regex::icase);
  EXPECT_EQ(
      std::distance(std::sregex_iterator(html.begin(), html.end(), script_tag),
                    std::sregex_iterator()),
      1);
}

TEST_F(ReportTest, TrialTableCarriesSummaryNumbersExactly) {
  const fs::path dir = WriteRun("plain", "d");
  const std::string html = RunReportHtml(dir.string());
  std::ifstream in(dir / "summary.json");
  const Json summary = Json::parse(in);
  // Rows in order; the sort key of each numeric cell is the number itself.
  const std::regex row("<tr>(.*?)</tr>");
  const std::regex value("data-v=\"([^\"]*)\"");
  int k = 0;
  for (auto r = std::sregex_iterator(html.begin(), html.end(), row);
       r != std::sregex_iterator(); ++r) {
    const std::string cells = (*r)[1];
    if (cells.find("<td") == std::string::npos) continue;  // heading
    std::vector<double> values;
    for (auto v = std::sregex_iterator(cells.begin(), cells.end(), value);
         v != std::sregex_iterator(); ++v) {
      values.push_back(std::stod((*v)[1]));
    }
    const Json& trial = summary["trials"][k++];
    ASSERT_GE(values.size(), 9u);
    EXPECT_EQ(values[0], trial["trial"].get<double>());
    EXPECT_EQ(values[1], trial["error_2norm"]["roll"].get<double>());
    EXPECT_EQ(values[2], trial["error_2norm"]["pitch"].get<double>());
    EXPECT_EQ(values[3], trial["error_2norm"]["yaw"].get<double>());
    EXPECT_TRUE(std::isnan(values[6]));  // null in JSON
    EXPECT_EQ(values[7], trial["input_2norm"].get<double>());
    EXPECT_EQ(values[8], trial["saturated_samples"].get<double>());
  }
  EXPECT_EQ(k, 2);
  EXPECT_THAT(
      html, HasSubstr("rotor commands clipped in 4 sample(s) over 1 trial(s)"));
  EXPECT_THAT(html, HasSubstr("No videos rendered"));
}

TEST_F(ReportTest, PaperValuesStandBesideTheirTrialsWhereTheScenarioSaysSo) {
  const fs::path dir = WriteRun("any_name", "d");
  PaperReference reference{"Table X", "law L", {1, 2}, {}};
  reference.columns.push_back({"pitch", "theta error", {1.5, 0.25}});
  int asked_table = -1;
  const PaperReferenceLookup lookup = [&](int table, const std::string& law) {
    asked_table = table;
    return table == 4 && law == "gradient-optimal" ? std::optional(reference)
                                                   : std::nullopt;
  };
  // No paper_table: the lookup is not asked, whatever the name says.
  EXPECT_THAT(RunReportHtml(dir.string(), lookup), Not(HasSubstr("paper:")));
  EXPECT_EQ(asked_table, -1);

  std::ofstream(dir / "scenario.yaml", std::ios::app) << "paper_table: 4\n";
  const std::string html = RunReportHtml(dir.string(), lookup);
  EXPECT_EQ(asked_table, 4);
  EXPECT_THAT(html, HasSubstr("paper: theta error (pitch, rad)"));
  EXPECT_THAT(html, HasSubstr("<td class=\"paper\" data-v=\"1.5\">1.5</td>"));
  EXPECT_THAT(html, HasSubstr("<td class=\"paper\" data-v=\"0.25\">0.25</td>"));
  EXPECT_THAT(html, HasSubstr("<code>paper_table: 4</code>"));
  EXPECT_THAT(RunReportHtml(dir.string(), {}), Not(HasSubstr("paper:")));

  // A table without a row for the run's law: a note, no columns.
  const std::string other = RunReportHtml(
      dir.string(), [](int, const std::string&) { return std::nullopt; });
  EXPECT_THAT(other, Not(HasSubstr("paper:")));
  EXPECT_THAT(other, HasSubstr("has no row for the law"));
}

TEST_F(ReportTest, VideosAreReferencedRelativelyAndEscaped) {
  const fs::path dir = WriteRun("plain", "d");
  std::ofstream(dir / "a \"b\" <c>.mp4") << "not a real video";
  const std::string html = RunReportHtml(dir.string());
  EXPECT_THAT(html, HasSubstr("src=\"./a%20%22b%22%20%3Cc%3E.mp4\"")) << html;
}

Json SweepCase(int index, double scale, double ratio, bool diverged) {
  return {
      {"case", index},
      {"parameters",
       {{{"key", "perturbation.inertia_scale"},
         {"label", "[" + std::to_string(scale) + ", 1, 1]"},
         {"value", scale}}}},
      {"overrides",
       {"perturbation.inertia_scale=[" + std::to_string(scale) + ", 1, 1]"}},
      {"law", "norm-optimal"},
      {"error", ""},
      {"error_2norm", {1.0, ratio}},
      {"measured",
       {{"diverged", diverged},
        {"divergence", diverged ? "tilt > 0.7 rad" : ""},
        {"final_ratio", diverged ? Json(nullptr) : Json(ratio)},
        {"monotone", !diverged && ratio < 1}}},
      {"predicted", {{"final_ratio", ratio}}},
      {"agree", true}};
}

TEST_F(ReportTest, SweepPageNamesWorstCasesFirstWithRerunCommands) {
  const fs::path dir = root_ / "sweep";
  fs::create_directories(dir);
  const Json table = {
      {"sweep_id", "abc"},
      {"name", "inertia <sweep>"},
      {"mode", "grid"},
      {"keys", {"perturbation.inertia_scale"}},
      {"total_cases", 3},
      {"cases",
       {SweepCase(0, 0.5, 0.4, false), SweepCase(1, 1.0, 0, true),
        SweepCase(2, 2.0, 1.3, false)}}};
  std::ofstream(dir / "sweep.json") << table.dump();
  const std::string html =
      SweepReportHtml(dir.string(), {"scenarios/my sweep.yaml", {"trials=3"}});
  const std::size_t worst = html.find("<ol id=\"worst-cases\">");
  ASSERT_NE(worst, std::string::npos);
  const std::size_t c1 = html.find("case 1 (", worst);
  const std::size_t c2 = html.find("case 2 (", worst);
  const std::size_t c0 = html.find("case 0 (", worst);
  ASSERT_NE(c0, std::string::npos);
  EXPECT_LT(c1, c2);  // diverged before ratio 1.3
  EXPECT_LT(c2, c0);  // ratio 1.3 before 0.4
  EXPECT_THAT(
      html, HasSubstr("hbird run &#39;scenarios/my sweep.yaml&#39; --set "
                      "trials=3 --set &#39;perturbation.inertia_scale=[2.000000"
                      ", 1, 1]&#39; --out "));
  EXPECT_THAT(html, HasSubstr("inertia &lt;sweep&gt;"));
  EXPECT_THAT(html, Not(HasSubstr("<sweep>")));
  EXPECT_THAT(html, HasSubstr("<table class=\"sortable\" id=\"cases-table\">"));
}

// A case re-run with its own command has its own report (and replay): the
// sweep page links it, and only it.
TEST_F(ReportTest, SweepPageLinksTheReportOfEveryRerunCase) {
  const fs::path dir = root_ / "sweep_rerun";
  fs::create_directories(dir / "case_00002_run");
  std::ofstream(dir / "case_00002_run" / "report.html") << "<html></html>";
  fs::create_directories(dir / "case_00000_run");  // a run without a page
  const Json table = {
      {"sweep_id", "abc"},
      {"name", "inertia"},
      {"mode", "grid"},
      {"keys", {"perturbation.inertia_scale"}},
      {"total_cases", 3},
      {"cases",
       {SweepCase(0, 0.5, 0.4, false), SweepCase(1, 1.0, 0, true),
        SweepCase(2, 2.0, 1.3, false)}}};
  std::ofstream(dir / "sweep.json") << table.dump();
  const std::string html = SweepReportHtml(dir.string(), {"s.yaml", {}});
  EXPECT_THAT(html, HasSubstr("<a class=\"case-report\" "
                              "href=\"./case_00002_run/report.html\">"));
  std::size_t links = 0;
  for (std::size_t at = html.find("class=\"case-report\"");
       at != std::string::npos;
       at = html.find("class=\"case-report\"", at + 1)) {
    ++links;
  }
  EXPECT_EQ(links, 1u);
}

// The cells of the table with `id`, row by row (the heading row first, its
// <th> contents), markup removed.
std::vector<std::vector<std::string>> TableCells(const std::string& html,
                                                 const std::string& id) {
  const std::size_t from = html.find("id=\"" + id + "\"");
  const std::size_t to = html.find("</table>", from);
  const std::string table = html.substr(from, to - from);
  std::vector<std::vector<std::string>> rows;
  const std::regex row("<tr>(.*?)</tr>");
  const std::regex cell("<t[hd][^>]*>(.*?)</t[hd]>");
  const std::regex tag("<[^>]*>");
  for (auto r = std::sregex_iterator(table.begin(), table.end(), row);
       r != std::sregex_iterator(); ++r) {
    const std::string cells = (*r)[1];
    std::vector<std::string> texts;
    for (auto c = std::sregex_iterator(cells.begin(), cells.end(), cell);
         c != std::sregex_iterator(); ++c) {
      texts.push_back(std::regex_replace(std::string((*c)[1]), tag, ""));
    }
    rows.push_back(texts);
  }
  return rows;
}

// Yaw's first error is exactly zero in WriteRun and 1e-15 here: no ratio
// over it, a dash saying why; a real first error keeps its ratio.
TEST_F(ReportTest, NoRatioOverRoundOff) {
  const std::string html = RunReportHtml(WriteRun("plain", "d").string());
  EXPECT_THAT(html,
              HasSubstr("roll 0.5, pitch 0.5, yaw <abbr class=\"no-ratio\" "
                        "title=\"trial 1's error (0 rad) is below 1e-09 rad, "
                        "round-off: no meaningful ratio\">&ndash;</abbr>"))
      << html;
  Json trials = Json::array();
  trials.push_back(
      {{"error_2norm", {{"roll", 2e-15}, {"pitch", 1e-3}, {"yaw", 1.0}}}});
  trials.push_back(
      {{"error_2norm", {{"roll", 1e-3}, {"pitch", 1e-4}, {"yaw", nullptr}}}});
  const std::string ratios = ChannelRatiosHtml(trials);
  // 1e-3 / 2e-15 would read 5e+11: a dash.
  EXPECT_THAT(ratios, Not(HasSubstr("5e+11")));
  EXPECT_THAT(ratios, HasSubstr("roll <abbr"));
  EXPECT_THAT(ratios, HasSubstr("pitch 0.1,"));
  EXPECT_THAT(ratios,
              HasSubstr("yaw <abbr class=\"no-ratio\" title=\"no error norm"));
}

// Every column of the run's table names its unit; a missing value is an
// empty cell, never "nan"; a run with events says which cover each trial.
TEST_F(ReportTest, TrialTableHasUnitsEmptyCellsAndEvents) {
  const fs::path dir = WriteRun("plain", "d");
  std::ifstream in(dir / "summary.json");
  Json summary = Json::parse(in);
  in.close();
  summary["events"] = {{{"name", "gust <1>"}, {"from_trial", 2}}};
  summary["trials"][0]["events"] = Json::array();
  summary["trials"][1]["events"] = {"gust <1>"};
  summary["trials"][1]["law_gain"] = nullptr;
  std::ofstream(dir / "summary.json") << summary.dump();
  const std::string html = RunReportHtml(dir.string());
  const auto rows = TableCells(html, "trials-table");
  ASSERT_EQ(rows.size(), 3u);
  const std::vector<std::string>& headings = rows[0];
  for (const std::string& heading : headings) {
    EXPECT_THAT(heading, HasSubstr(" (")) << "no unit: " << heading;
  }
  EXPECT_EQ(headings[7], "input 2-norm (N m)");
  ASSERT_EQ(headings.back(), "events (covering the trial)");
  EXPECT_EQ(rows[1].back(), "");
  EXPECT_EQ(rows[2].back(), "gust &lt;1&gt;");
  EXPECT_EQ(rows[1][6], "");   // yaw RMS null: empty
  EXPECT_EQ(rows[2][10], "");  // law gain null: empty
  EXPECT_EQ(rows[1][10], "12.5");
  const std::regex nan(">\\s*nan\\s*<", std::regex::icase);
  EXPECT_FALSE(std::regex_search(html, nan));
  // Every heading says what it holds on hover.
  EXPECT_THAT(html, Not(HasSubstr("<th title=\"click to sort\">")));
}

TEST_F(ReportTest, SweepTableIsReadableAndShortensNumbers) {
  const fs::path dir = root_ / "sweep";
  fs::create_directories(dir);
  Json odd = SweepCase(3, 0.300000000000004, 0.5, false);
  odd["parameters"][0]["label"] = "0.300000000000004";
  odd["measured"]["rate"] = nullptr;
  const Json table = {{"name", "s"},
                      {"mode", "grid"},
                      {"keys", {"perturbation.inertia_scale"}},
                      {"total_cases", 2},
                      {"cases", {SweepCase(0, 2.0, 0.4, false), odd}}};
  std::ofstream(dir / "sweep.json") << table.dump();
  const std::string html = SweepReportHtml(dir.string(), {});
  const auto rows = TableCells(html, "cases-table");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1][1], "[2, 1, 1]");  // "[2.000000, 1, 1]" in sweep.json
  EXPECT_EQ(rows[2][1], "0.3");
  EXPECT_THAT(html, Not(HasSubstr("0.300000000000004<")));
  EXPECT_EQ(rows[2][6], "");  // rate null: empty, not nan
  const std::regex nan(">\\s*nan\\s*<", std::regex::icase);
  EXPECT_FALSE(std::regex_search(html, nan));
  // Tooltips on every heading; the re-run command wraps in a column of its
  // own width; the table scrolls sideways rather than squeezing it.
  const std::regex tooltip("<th title=\"[^\"]+ \\(click to sort\\)\">");
  EXPECT_EQ(
      std::distance(std::sregex_iterator(html.begin(), html.end(), tooltip),
                    std::sregex_iterator()),
      static_cast<long>(rows[0].size()));
  EXPECT_THAT(html, HasSubstr("<td class=\"text cmd\"><code>hbird run"));
  EXPECT_THAT(html, HasSubstr("td.cmd{min-width:26em"));
  EXPECT_THAT(html, HasSubstr("<div class=\"wide\">\n<table class=\"sortable\" "
                              "id=\"cases-table\">"));
}

// Base64 back to bytes (RFC 4648, padded), independent of the encoder.
std::string FromBase64(const std::string& text) {
  const std::string alphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string bytes;
  unsigned buffer = 0;
  int bits = 0;
  for (char c : text) {
    if (c == '=') break;
    buffer = buffer << 6 | static_cast<unsigned>(alphabet.find(c));
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      bytes += static_cast<char>((buffer >> bits) & 0xff);
    }
  }
  return bytes;
}

// What the player decodes is the recorded value to within half a step of
// 16 bits of the column's largest magnitude.
TEST(ReplayDataTest, QuantisedColumnsDecodeToTheValuesWithinHalfAStep) {
  const std::vector<std::vector<double>> columns = {
      {0.0, 0.5, -1.0, 0.25}, {1e-6, -3e-6, 2e-6, 0.0}, {0.0, 0.0, 0.0, 0.0}};
  const Json quantised = QuantisedColumns(columns);
  ASSERT_EQ(quantised["count"], 3);
  const std::string bytes = FromBase64(quantised["data"].get<std::string>());
  ASSERT_EQ(bytes.size(), 4u * 3u * 2u);
  for (std::size_t n = 0; n < 4; ++n) {
    for (std::size_t j = 0; j < 3; ++j) {
      const std::size_t at = 2 * (n * 3 + j);
      const auto raw = static_cast<std::int16_t>(
          static_cast<unsigned char>(bytes[at]) |
          static_cast<unsigned char>(bytes[at + 1]) << 8);
      const double scale = quantised["scale"][j].get<double>();
      EXPECT_LE(std::abs(raw * scale - columns[j][n]), 0.5 * scale + 1e-18)
          << n << " " << j;
    }
  }
  // Full range used: the largest magnitude is 32767 steps.
  EXPECT_DOUBLE_EQ(quantised["scale"][0].get<double>(), 1.0 / 32767);
  EXPECT_DOUBLE_EQ(quantised["scale"][1].get<double>(), 3e-6 / 32767);
}

TEST(ReplayDataTest, UserTextCannotCloseTheDataScript) {
  const std::string text =
      ScriptSafeJson(Json{{"label", "</script><script>alert(1)</script>&"}});
  EXPECT_THAT(text, Not(HasSubstr("<")));
  EXPECT_THAT(text, Not(HasSubstr(">")));
  EXPECT_THAT(text, Not(HasSubstr("&")));
  // Still the same JSON.
  EXPECT_EQ(Json::parse(text)["label"], "</script><script>alert(1)</script>&");
}

TEST_F(ReportTest, ReplayReadsGeometryAndTrialsAndSaysWhatItLeavesOut) {
  const fs::path dir = WriteRun("plain", "d");
  std::ifstream in(dir / "summary.json");
  Json summary = Json::parse(in);
  summary["events"] = {{{"name", "gust"}, {"from_trial", 2}}};
  // Without model_geometry.json: no replay, and the page says why.
  EXPECT_THAT(ReadReplayData(dir.string(), summary).problem,
              HasSubstr("no model_geometry.json"));
  std::ofstream(dir / "model_geometry.json")
      << R"({"format":"hbird-model-geometry-1","nq":4,"bodies":[],"geoms":[],"cameras":[]})";
  const std::string header =
      "t_s,r_roll_rad,r_pitch_rad,r_yaw_rad,y_roll_rad,qpos_0,qpos_1,qpos_2,"
      "qpos_3,fx_n,fy_n,fz_n\n";
  std::ofstream(dir / "trial_001.csv") << header
                                       << "0,0,0,0,0,1,0,0,0,0,0,0\n"
                                          "0.01,0.1,0,0,0,0.99,0.1,0,0,2,0,0\n"
                                          "0.02,0.2,0,0,0,0.98,0.2,0,0,0,0,0\n";
  // A diverged trial: empty cells.
  std::ofstream(dir / "trial_002.csv") << header
                                       << "0,0,0,0,0,1,0,0,0,0,0,0\n"
                                          "0.01,0.1,0,0,0,,,,,0,0,0\n";
  const ReplayData data = ReadReplayData(dir.string(), summary);
  ASSERT_EQ(data.problem, "");
  ASSERT_EQ(data.json["trials"].size(), 1u);
  const Json& trial = data.json["trials"][0];
  EXPECT_EQ(trial["trial"], 1);
  EXPECT_EQ(trial["samples"], 3);
  EXPECT_DOUBLE_EQ(trial["dt"].get<double>(), 0.01);
  EXPECT_EQ(trial["qpos"]["count"], 4);
  EXPECT_DOUBLE_EQ(trial["force"]["scale"][0].get<double>(), 2.0 / 32767);
  ASSERT_EQ(data.notes.size(), 1u);
  EXPECT_THAT(data.notes[0], HasSubstr("trial 2 not replayed"));
  EXPECT_EQ(data.json["event_trials"], Json({2}));
}

TEST_F(ReportTest, ThreeJsBecomesOneConstantWithItsExports) {
  if (!ReplayAvailable()) GTEST_SKIP() << "built without three.js";
  const std::string code = ThreeJsAsConstant();
  EXPECT_THAT(code, Not(HasSubstr("export{")));
  EXPECT_THAT(code, HasSubstr("const THREE={"));
  EXPECT_THAT(code, HasSubstr("WebGLRenderer:"));
  EXPECT_THAT(code, HasSubstr("Quaternion:"));
}

TEST_F(ReportTest, NotARunOrSweepDirectoryIsOneLineInputError) {
  const auto message = [](const std::string& directory) {
    try {
      DetectReportKind(directory);
    } catch (const ReportInputError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  const std::string missing = (root_ / "nowhere").string();
  EXPECT_EQ(message(missing),
            "'" + missing +
                "': expected a run or sweep directory, no such "
                "directory");
  fs::create_directories(root_ / "empty");
  EXPECT_THAT(message((root_ / "empty").string()),
              HasSubstr("not a run or sweep"));

  fs::create_directories(root_ / "broken");
  std::ofstream(root_ / "broken/summary.json") << "{\"scenario\": ";
  EXPECT_THROW(RunReportHtml((root_ / "broken").string()), ReportInputError);
  std::ofstream(root_ / "broken/summary.json") << "{\"scenario\": 3}";
  try {
    RunReportHtml((root_ / "broken").string());
    FAIL();
  } catch (const ReportInputError& error) {
    EXPECT_THAT(std::string(error.what()),
                HasSubstr("key 'scenario': expected a string"));
  }
}

}  // namespace
}  // namespace hbird
