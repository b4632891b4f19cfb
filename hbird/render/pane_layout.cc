#include "hbird/render/pane_layout.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace hbird {
namespace {

const int* Widths(const mjrContext& context, int font) {
  return font == mjFONT_BIG ? context.charWidthBig : context.charWidth;
}

int WidestAscii(const mjrContext& context, int font) {
  const int* widths = Widths(context, font);
  return *std::max_element(widths + 32, widths + 127);
}

// Up to two significant digits, rounded up: the axis' end stays a short
// label ("110", "6.5", "0.65").
double CeilTwoDigits(double value) {
  const double unit = std::pow(10.0, std::floor(std::log10(value)) - 1);
  return std::ceil(value / unit - 1e-9) * unit;
}

}  // namespace

int TextRowPx(const mjrContext& context, int font) {
  return font == mjFONT_BIG ? context.charHeightBig : context.charHeight;
}

int TextWidthPx(const mjrContext& context, int font, std::string_view text) {
  const int* widths = Widths(context, font);
  const int widest = WidestAscii(context, font);
  int width = 0;
  for (unsigned char c : text) {
    if (c >= 0x80) {
      // One glyph per UTF-8 sequence: count its lead byte only.
      if ((c & 0xC0) != 0x80) width += widest;
    } else if (c >= 32 && c < 127) {
      width += widths[c];
    }
  }
  return width;
}

std::string FitToWidth(const mjrContext& context, int font,
                       const std::string& text, int max_px) {
  if (TextWidthPx(context, font, text) <= max_px) return text;
  std::size_t cut = text.size();
  while (cut > 0) {
    --cut;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) {
      --cut;  // not inside a UTF-8 sequence
    }
    const std::string shorter = text.substr(0, cut) + "...";
    if (TextWidthPx(context, font, shorter) <= max_px) return shorter;
  }
  return std::string();
}

std::string PaneTitle(const mjrContext& context, int trial, int max_px) {
  const char* when = trial == 1 ? "before" : "after";
  const std::string title = fmt::format("trial {} ({} learning)", trial, when);
  if (TextWidthPx(context, mjFONT_BIG, title) <= max_px) return title;
  return FitToWidth(context, mjFONT_BIG,
                    fmt::format("trial {} ({})", trial, when), max_px);
}

PaneLayout LayOutPane(const mjrRect& viewport, int legend_rows,
                      const mjrContext& context) {
  PaneLayout layout;
  const int w = viewport.width;
  const int h = viewport.height;
  layout.wide = 5 * w >= 6 * h;
  layout.text = viewport;
  // Wide panes: the plots in the lower right, the legend lower left; tall
  // ones: both along the bottom, the legend above them. The vehicle
  // (framed by the camera above the plots' corner) stays in view.
  const int plots_width = layout.wide ? w * 42 / 100 : w * 96 / 100;
  const int plots_left = viewport.left + w - plots_width - w * 2 / 100;
  const int axes_width = plots_width * 78 / 100;
  // The error plot carries the time axis' labels: it is the taller.
  const int error_height = h * (layout.wide ? 21 : 23) / 100;
  const int attitude_height = h * (layout.wide ? 14 : 15) / 100;
  const int bottom = viewport.bottom + h * 1 / 100;
  layout.error_plot = {plots_left, bottom, axes_width, error_height};
  layout.attitude_plot = {plots_left, bottom + error_height, axes_width,
                          attitude_height};
  layout.plot_legend = {plots_left + axes_width, bottom,
                        plots_width - axes_width,
                        error_height + attitude_height};
  const int row = TextRowPx(context, mjFONT_NORMAL) + 6;
  const int legend_height = legend_rows * row;
  if (layout.wide) {
    layout.legend = {viewport.left + w * 2 / 100, bottom,
                     plots_left - viewport.left - w * 4 / 100, legend_height};
  } else {
    layout.legend = {viewport.left + w * 2 / 100,
                     bottom + error_height + attitude_height + 4, w * 96 / 100,
                     legend_height};
  }
  return layout;
}

ErrorAxis ErrorAxisFor(double max_abs_error_rad) {
  static constexpr std::array<std::pair<double, const char*>, 4> kUnits = {
      {{1.0, "rad"}, {1e3, "mrad"}, {1e6, "urad"}, {1e9, "nrad"}}};
  if (!(max_abs_error_rad > 0) || !std::isfinite(max_abs_error_rad)) {
    return {1e9, "nrad", 1.0};
  }
  // The largest unit in which the error is at least 0.5: axis labels of
  // 0.55 .. 550, never "0.0001".
  std::size_t i = 0;
  while (i + 1 < kUnits.size() && max_abs_error_rad * kUnits[i].first < 0.5) {
    ++i;
  }
  const double value = max_abs_error_rad * kUnits[i].first;
  return {kUnits[i].first, kUnits[i].second, CeilTwoDigits(1.1 * value)};
}

}  // namespace hbird
