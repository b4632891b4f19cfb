#include "hbird/report/ratio_chart.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "hbird/base/series_colours.h"
#include "hbird/report/html_text.h"

namespace hbird {
namespace {

constexpr double kWidthPx = 480, kHeightPx = 400;
constexpr double kLeftPx = 60, kRightPx = 150, kTopPx = 20, kBottomPx = 50;

bool Drawable(double ratio) { return std::isfinite(ratio) && ratio > 0; }

}  // namespace

std::string PredictedVsMeasuredSvg(const std::vector<RatioPoint>& points,
                                   int* left_out_count) {
  double lo = INFINITY, hi = -INFINITY;
  int left_out = 0;
  for (const RatioPoint& p : points) {
    if (!Drawable(p.predicted) || !Drawable(p.measured)) {
      ++left_out;
      continue;
    }
    for (double v : {p.predicted, p.measured}) {
      lo = std::min(lo, std::floor(std::log10(v)));
      hi = std::max(hi, std::ceil(std::log10(v)));
    }
  }
  if (left_out_count != nullptr) *left_out_count = left_out;
  if (!(lo <= hi)) return "";
  if (hi - lo < 1) hi = lo + 1;
  const double plot_w = kWidthPx - kLeftPx - kRightPx;
  const double plot_h = kHeightPx - kTopPx - kBottomPx;
  const auto x_of = [&](double v) {
    return kLeftPx + (std::log10(v) - lo) / (hi - lo) * plot_w;
  };
  const auto y_of = [&](double v) {
    return kTopPx + plot_h - (std::log10(v) - lo) / (hi - lo) * plot_h;
  };

  std::string svg = fmt::format(
      "<svg id=\"ratio-chart\" xmlns=\"http://www.w3.org/2000/svg\" "
      "width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\" font-size=\"11\">\n"
      "<rect x=\"{2}\" y=\"{3}\" width=\"{4}\" height=\"{5}\" fill=\"white\" "
      "stroke=\"#444\"/>\n",
      kWidthPx, kHeightPx, kLeftPx, kTopPx, plot_w, plot_h);
  for (int decade = static_cast<int>(lo); decade <= static_cast<int>(hi);
       ++decade) {
    const double v = std::pow(10.0, decade);
    svg += fmt::format(
        "<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2}\" "
        "stroke=\"#ddd\"/><text x=\"{0:.1f}\" y=\"{3}\" "
        "text-anchor=\"middle\">1e{4}</text>\n"
        "<line x1=\"{5}\" y1=\"{6:.1f}\" x2=\"{7}\" y2=\"{6:.1f}\" "
        "stroke=\"#ddd\"/><text x=\"{8}\" y=\"{9:.1f}\" "
        "text-anchor=\"end\">1e{4}</text>\n",
        x_of(v), kTopPx, kTopPx + plot_h, kTopPx + plot_h + 15, decade, kLeftPx,
        y_of(v), kLeftPx + plot_w, kLeftPx - 4, y_of(v) + 4);
  }
  // The diagonal: prediction equals measurement.
  svg += fmt::format(
      "<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" "
      "stroke=\"#888\" stroke-dasharray=\"4 3\"/>\n",
      x_of(std::pow(10.0, lo)), y_of(std::pow(10.0, lo)),
      x_of(std::pow(10.0, hi)), y_of(std::pow(10.0, hi)));
  // Sorted names, as robustness.png's groups (a std::map there too).
  std::map<std::string, std::size_t> colour_of;
  for (const RatioPoint& p : points) colour_of[p.series] = 0;
  std::size_t next = 0;
  for (auto& [series, colour] : colour_of) colour = next++;
  for (const RatioPoint& p : points) {
    if (!Drawable(p.predicted) || !Drawable(p.measured)) continue;
    svg += fmt::format(
        "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"{}\" "
        "fill-opacity=\"0.7\"/>\n",
        x_of(p.predicted), y_of(p.measured),
        kSeriesColours[colour_of[p.series] % kSeriesColours.size()]);
  }
  double legend_y = kTopPx + 10;
  for (const auto& [series, colour] : colour_of) {
    // The legend column holds about 20 characters: a longer name is cut
    // with an ellipsis and given whole as the entry's tooltip.
    constexpr std::size_t kLegendChars = 20;
    std::size_t cut = std::min(series.size(), kLegendChars - 1);
    while (cut > 0 && cut < series.size() &&
           (static_cast<unsigned char>(series[cut]) & 0xC0) == 0x80) {
      --cut;  // not inside a UTF-8 sequence
    }
    const std::string shown = series.size() <= kLegendChars
                                  ? series
                                  : series.substr(0, cut) + "\u2026";
    svg += fmt::format(
        "<g><title>{6}</title><circle cx=\"{0}\" cy=\"{1}\" r=\"4\" "
        "fill=\"{2}\"/><text x=\"{3}\" y=\"{4}\">{5}</text></g>\n",
        kLeftPx + plot_w + 12, legend_y,
        kSeriesColours[colour % kSeriesColours.size()], kLeftPx + plot_w + 20,
        legend_y + 4, HtmlEscape(shown), HtmlEscape(series));
    legend_y += 16;
  }
  svg += fmt::format(
      "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">predicted final ratio"
      "</text>\n<text x=\"14\" y=\"{}\" text-anchor=\"middle\" "
      "transform=\"rotate(-90 14 {})\">measured final ratio</text>\n",
      kLeftPx + plot_w / 2, kHeightPx - 8, kTopPx + plot_h / 2,
      kTopPx + plot_h / 2);
  return svg + "</svg>\n";
}

}  // namespace hbird
