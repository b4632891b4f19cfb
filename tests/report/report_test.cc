// report.html from hand-written run and sweep directories: user text is
// escaped, the tables carry summary.json's / sweep.json's numbers exactly,
// the worst sweep cases come first, and bad directories are one-line
// errors.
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
#include "hbird/report/report_directory.h"
#include "hbird/report/run_report.h"
#include "hbird/report/sweep_report.h"

namespace hbird {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr const char* kHostileName = "<script>alert(\"name\")</script> & 'co'";
constexpr const char* kHostileDescription =
    "<img src=x onerror=alert(1)> \"quoted\" & <b>bold</b>";

class ReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern =
        (fs::temp_directory_path() / "hbird_report_XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    root_ = pattern;
  }
  void TearDown() override { fs::remove_all(root_); }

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
  EXPECT_NE(html.find(HtmlEscape(kHostileName)), std::string::npos);
  EXPECT_NE(html.find(HtmlEscape(kHostileDescription)), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;alert(&quot;name&quot;)&lt;/script&gt; "
                      "&amp; &#39;co&#39;"),
            std::string::npos);
  EXPECT_EQ(html.find("<img src=x"), std::string::npos);
  EXPECT_EQ(html.find("<b>bold"), std::string::npos);
  EXPECT_EQ(html.find("<unsafe>"), std::string::npos);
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
  EXPECT_NE(html.find("rotor commands clipped in 4 sample(s) over 1 trial(s)"),
            std::string::npos);
  EXPECT_NE(html.find("No videos rendered"), std::string::npos);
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
  EXPECT_EQ(RunReportHtml(dir.string(), lookup).find("paper:"),
            std::string::npos);
  EXPECT_EQ(asked_table, -1);

  std::ofstream(dir / "scenario.yaml", std::ios::app) << "paper_table: 4\n";
  const std::string html = RunReportHtml(dir.string(), lookup);
  EXPECT_EQ(asked_table, 4);
  EXPECT_NE(html.find("paper: theta error (pitch, rad)"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"paper\" data-v=\"1.5\">1.5</td>"),
            std::string::npos);
  EXPECT_NE(html.find("<td class=\"paper\" data-v=\"0.25\">0.25</td>"),
            std::string::npos);
  EXPECT_NE(html.find("<code>paper_table: 4</code>"), std::string::npos);
  EXPECT_EQ(RunReportHtml(dir.string(), {}).find("paper:"), std::string::npos);

  // A table without a row for the run's law: a note, no columns.
  const std::string other = RunReportHtml(
      dir.string(), [](int, const std::string&) { return std::nullopt; });
  EXPECT_EQ(other.find("paper:"), std::string::npos);
  EXPECT_NE(other.find("has no row for the law"), std::string::npos);
}

TEST_F(ReportTest, VideosAreReferencedRelativelyAndEscaped) {
  const fs::path dir = WriteRun("plain", "d");
  std::ofstream(dir / "a \"b\" <c>.mp4") << "not a real video";
  const std::string html = RunReportHtml(dir.string());
  EXPECT_NE(html.find("src=\"./a%20%22b%22%20%3Cc%3E.mp4\""), std::string::npos)
      << html;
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
  EXPECT_NE(html.find("hbird run &#39;scenarios/my sweep.yaml&#39; --set "
                      "trials=3 --set &#39;perturbation.inertia_scale=[2.000000"
                      ", 1, 1]&#39; --out "),
            std::string::npos);
  EXPECT_NE(html.find("inertia &lt;sweep&gt;"), std::string::npos);
  EXPECT_EQ(html.find("<sweep>"), std::string::npos);
  EXPECT_NE(html.find("<table class=\"sortable\" id=\"cases-table\">"),
            std::string::npos);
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
  EXPECT_NE(message((root_ / "empty").string()).find("not a run or sweep"),
            std::string::npos);

  fs::create_directories(root_ / "broken");
  std::ofstream(root_ / "broken/summary.json") << "{\"scenario\": ";
  EXPECT_THROW(RunReportHtml((root_ / "broken").string()), ReportInputError);
  std::ofstream(root_ / "broken/summary.json") << "{\"scenario\": 3}";
  try {
    RunReportHtml((root_ / "broken").string());
    FAIL();
  } catch (const ReportInputError& error) {
    EXPECT_NE(
        std::string(error.what()).find("key 'scenario': expected a string"),
        std::string::npos);
  }
}

}  // namespace
}  // namespace hbird

namespace hbird {
namespace {

TEST(RatioChartTest, AgreeingPointsLieOnTheDiagonalAndSeriesAreEscaped) {
  const std::string svg = PredictedVsMeasuredSvg(
      {{"<law>", 0.1, 0.1}, {"b&c", 0.01, 0.5}, {"<law>", NAN, 0.2}});
  // The diagonal's end points, then each drawn circle's centre.
  const std::regex line(
      "<line x1=\"([-0-9.]+)\" y1=\"([-0-9.]+)\" x2=\"([-0-9.]+)\" "
      "y2=\"([-0-9.]+)\" stroke=\"#888\"");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m, line)) << svg;
  const double x1 = std::stod(m[1]), y1 = std::stod(m[2]), x2 = std::stod(m[3]),
               y2 = std::stod(m[4]);
  const std::regex circle(
      "<circle cx=\"([-0-9.]+)\" cy=\"([-0-9.]+)\" r=\"4\" "
      "fill=\"[^\"]*\" fill-opacity");
  std::vector<std::pair<double, double>> centres;
  for (auto c = std::sregex_iterator(svg.begin(), svg.end(), circle);
       c != std::sregex_iterator(); ++c) {
    centres.emplace_back(std::stod((*c)[1]), std::stod((*c)[2]));
  }
  ASSERT_EQ(centres.size(), 2u);  // the NaN prediction is left out
  // Cross product: zero on the line through the diagonal's ends (to the
  // 0.1 px rounding of the coordinates).
  const auto off_line = [&](std::pair<double, double> p) {
    return std::abs((x2 - x1) * (p.second - y1) - (y2 - y1) * (p.first - x1)) /
           std::hypot(x2 - x1, y2 - y1);
  };
  EXPECT_LT(off_line(centres[0]), 0.2);
  EXPECT_GT(off_line(centres[1]), 50.0);  // measured 50x the prediction
  EXPECT_LT(centres[1].second, centres[0].second);  // higher ratio, higher up
  EXPECT_NE(svg.find("&lt;law&gt;"), std::string::npos);
  EXPECT_NE(svg.find("b&amp;c"), std::string::npos);
  EXPECT_EQ(svg.find("<law>"), std::string::npos);
  EXPECT_NE(svg.find("1 case(s) not drawn"), std::string::npos);
  EXPECT_EQ(PredictedVsMeasuredSvg({{"x", NAN, 1.0}}), "");
}

}  // namespace
}  // namespace hbird
