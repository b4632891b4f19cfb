// The robustness plot's script: the predicted ratio beside the measured
// one, a grid's own values as ticks, one panel per Monte Carlo setting; and
// gnuplot draws it.
#include "hbird/plots/robustness_plot.h"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>

#include "hbird/plots/png_check.h"
#include "tests/support/contains_text.h"
#include "tests/support/temp_dir.h"

namespace hbird {
namespace {

using ::testing::AnyOf;
using ::testing::HasSubstr;

using testing::ContainsText;

namespace fs = std::filesystem;
using Json = nlohmann::json;

Json Case(int index, std::vector<double> values, double measured,
          double predicted) {
  Json parameters = Json::array();
  for (double v : values) {
    parameters.push_back(
        {{"key", "k"}, {"label", fmt::format("{}", v)}, {"value", v}});
  }
  return {{"case", index},
          {"parameters", parameters},
          {"measured", {{"final_ratio", measured}}},
          {"predicted", {{"final_ratio", predicted}}}};
}

TEST(RobustnessPlotTest, GridCurvePlotsPredictedBesideMeasuredWithItsTicks) {
  Json table = {{"name", "inertia"},
                {"mode", "grid"},
                {"keys", {"perturbation.mass_scale"}},
                {"cases", Json::array()}};
  table["cases"].push_back(Case(0, {0.25}, 0.01, 0.02));
  table["cases"].push_back(Case(1, {1}, 0.001, 0.001));
  table["cases"].push_back(Case(2, {4}, 5.0, 7.0));
  const RobustnessScript plot = RobustnessPlotScript(table);
  ASSERT_EQ(plot.problem, "");
  // Rows: x, measured, log10 measured, converged, predicted, measured
  // monotone, certified (NaN: no certificate).
  EXPECT_THAT(plot.data, HasSubstr("0.25 0.01 -2 1 0.02 0 NaN\n"));
  EXPECT_THAT(plot.data,
              AnyOf(HasSubstr("4 5 0.69897000433601886 0 7 0 NaN\n"),
                    HasSubstr("4 5 0.6989700043360189 0 7 0 NaN\n")));
  EXPECT_THAT(plot.script, HasSubstr("using 1:2 with linespoints"));
  EXPECT_THAT(plot.script, HasSubstr("using 1:5 with linespoints"));
  EXPECT_THAT(plot.script, HasSubstr("title 'predicted'"));
  // 0.25 to 4 spans more than a decade: log x, ticks at the grid's values.
  EXPECT_THAT(plot.script, HasSubstr("set logscale x\n"));
  EXPECT_THAT(plot.script, HasSubstr("set xtics ('0.25' 0.25, '1' 1, '4' 4)"));
}

// The certified region over the measured one: a square on each certified
// case (at its measured ratio), a cross on each measured non-monotone case.
TEST(RobustnessPlotTest, CertifiedCasesAreSquaredAndNonMonotoneOnesCrossed) {
  Json table = {{"name", "inertia"},
                {"mode", "grid"},
                {"keys", {"perturbation.inertia_scale"}},
                {"cases", Json::array()}};
  table["cases"].push_back(Case(0, {0.5}, 0.01, 0.02));
  table["cases"].push_back(Case(1, {1}, 0.001, 0.001));
  table["cases"].push_back(Case(2, {4}, 5.0, 7.0));
  table["cases"][0]["measured"]["monotone"] = true;
  table["cases"][0]["predicted"]["certified_monotone"] = true;
  table["cases"][1]["measured"]["monotone"] = true;
  table["cases"][1]["predicted"]["certified_monotone"] = false;
  const RobustnessScript plot = RobustnessPlotScript(table);
  ASSERT_EQ(plot.problem, "");
  EXPECT_THAT(plot.data, HasSubstr("0.5 0.01 -2 1 0.02 1 1\n")) << plot.data;
  EXPECT_THAT(plot.data, HasSubstr(" 1 0.001 1 0\n")) << plot.data;
  EXPECT_THAT(plot.data, HasSubstr(" 0 7 0 NaN\n")) << plot.data;
  EXPECT_THAT(plot.script,
              HasSubstr("using 1:($7 == 1 ? $2 : 1/0) with points pt 4"))
      << plot.script;
  EXPECT_THAT(plot.script,
              HasSubstr("using 1:($6 == 0 ? $2 : 1/0) with points pt 2"))
      << plot.script;
  EXPECT_THAT(plot.script,
              HasSubstr("certified monotone (||I - G_true L|| < 1)"));
}

TEST(RobustnessPlotTest, MonteCarloHasOnePanelPerSweptSetting) {
  Json table = {{"name", "mc"},
                {"mode", "monte_carlo"},
                {"keys", {"a", "b", "c"}},
                {"cases", Json::array()}};
  for (int i = 0; i < 5; ++i) {
    table["cases"].push_back(
        Case(i, {1.0 + i, 0.1 * (i + 1), 1e-5 * (i + 1)}, 0.1, 0.2));
  }
  const RobustnessScript plot = RobustnessPlotScript(table);
  ASSERT_EQ(plot.problem, "");
  EXPECT_THAT(plot.script, HasSubstr("set multiplot layout 1,3"));
  for (const char* key : {"'a'", "'b'", "'c'"}) {
    EXPECT_THAT(plot.script, HasSubstr(std::string("set xlabel ") + key))
        << key;
  }
  // Each panel plots its own column against the measured and predicted
  // ratios (columns 4 and 7 with three coordinates).
  for (int column = 1; column <= 3; ++column) {
    EXPECT_THAT(plot.script,
                HasSubstr(fmt::format("using {}:4 with points", column)));
    EXPECT_THAT(plot.script,
                HasSubstr(fmt::format("using {}:7 with points", column)));
  }
}

TEST(RobustnessPlotTest, ACaseWithoutPredictionIsNotDrawnAsOne) {
  Json table = {{"name", "x"},
                {"mode", "grid"},
                {"keys", {"k"}},
                {"cases", Json::array()}};
  table["cases"].push_back(Case(0, {1}, 0.5, 0.5));
  Json missing = Case(1, {2}, 0.5, 0.5);
  missing["predicted"] = {{"error", "no first trial"}};
  table["cases"].push_back(missing);
  const RobustnessScript plot = RobustnessPlotScript(table);
  EXPECT_THAT(plot.data, HasSubstr("2 0.5 -0.3010299956639812 1 NaN 0 NaN\n"))
      << plot.data;
}

TEST(RobustnessPlotTest, GnuplotDrawsIt) {
  const ::hbird::testing::TemporaryDirectory temp("hbird_robustness_");
  const std::string pattern = temp.path().string();
  Json table = {
      {"name", "a long sweep name that used to be clipped at the top"},
      {"mode", "monte_carlo"},
      {"keys", {"a", "b"}},
      {"cases", Json::array()}};
  for (int i = 0; i < 6; ++i) {
    table["cases"].push_back(
        Case(i, {1.0 + i, 3.0 - 0.1 * i}, i == 5 ? 50.0 : 0.1 * (i + 1), 0.2));
  }
  table["cases"][2]["measured"]["final_ratio"] = nullptr;  // diverged
  const fs::path png = fs::path(pattern) / "robustness.png";
  const std::optional<std::string> warning =
      WriteRobustnessPlot(table, png.string());
  if (warning && ContainsText(*warning, "skipped")) GTEST_SKIP() << *warning;
  EXPECT_FALSE(warning.has_value()) << *warning;
  EXPECT_EQ(PngDefect(png.string()), "");
}

}  // namespace
}  // namespace hbird
