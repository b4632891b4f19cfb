// The sweep page's predicted-against-measured chart (SVG): points on the
// diagonal where prediction and measurement agree, escaped series names,
// the colours of robustness.png.
#include "hbird/report/ratio_chart.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>

using ::testing::HasSubstr;
using ::testing::Not;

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
  EXPECT_THAT(svg, HasSubstr("&lt;law&gt;"));
  EXPECT_THAT(svg, HasSubstr("b&amp;c"));
  EXPECT_THAT(svg, Not(HasSubstr("<law>")));
  int left_out = 0;
  PredictedVsMeasuredSvg(
      {{"<law>", 0.1, 0.1}, {"b&c", 0.01, 0.5}, {"<law>", NAN, 0.2}},
      &left_out);
  EXPECT_EQ(left_out, 1);  // said in the caption, where nothing cuts it
  EXPECT_EQ(PredictedVsMeasuredSvg({{"x", NAN, 1.0}}), "");
}

// Series take robustness.png's colours in the order of their sorted names
// (gnuplot's line types 1, 2, ...), whatever order the cases come in.
TEST(RatioChartTest, SeriesColoursFollowRobustnessPlotOrder) {
  const std::string svg =
      PredictedVsMeasuredSvg({{"zeta", 0.1, 0.1}, {"alpha", 0.2, 0.2}});
  const std::regex circle(
      "<circle cx=\"([-0-9.]+)\" cy=\"[-0-9.]+\" r=\"4\" fill=\"([^\"]*)\" "
      "fill-opacity");
  std::vector<std::pair<double, std::string>> points;
  for (auto c = std::sregex_iterator(svg.begin(), svg.end(), circle);
       c != std::sregex_iterator(); ++c) {
    points.emplace_back(std::stod((*c)[1]), (*c)[2]);
  }
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].second, "#009e73");  // zeta: second sorted, line type 2
  EXPECT_EQ(points[1].second, "#9400d3");  // alpha: first, line type 1
  // A long series name is cut in the legend and whole in its tooltip.
  const std::string long_name(40, 'x');
  const std::string chart = PredictedVsMeasuredSvg({{long_name, 0.1, 0.1}});
  EXPECT_THAT(chart, HasSubstr("<title>" + long_name + "</title>"));
  EXPECT_THAT(chart, Not(HasSubstr(">" + long_name + "</text>")));
}

}  // namespace
}  // namespace hbird
