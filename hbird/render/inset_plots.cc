#include "hbird/render/inset_plots.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "hbird/render/plot_lines.h"

namespace hbird {
namespace {

// Common look of both plots; the data and labels are set per plot.
void ResetFigure(mjvFigure* f, const char* title, const TrialRecord& r) {
  mjv_defaultFigure(f);
  std::snprintf(f->title, sizeof f->title, "%s", title);
  std::snprintf(f->xformat, sizeof f->xformat, "%%.0f");
  // mjr_figure's own legend shows only the rows that fit inside its axes
  // (one or two in a small plot): the legend is a column beside the axes.
  f->flg_legend = 0;
  f->flg_extend = 0;
  f->figurergba[3] = 0.6f;
  f->linewidth = 2.0f;
  f->gridsize[0] = 6;
  f->gridsize[1] = 3;  // -limit, 0, +limit: labels never overlap
  // Room for the widest tick label, so none is cut ("-0.12", "-130").
  std::snprintf(f->minwidth, sizeof f->minwidth, "-0.00");
  f->range[0][0] = static_cast<float>(r.time_s(0));
  f->range[0][1] = static_cast<float>(r.time_s(r.time_s.size() - 1));
}

// Line `i` of `f`: column `channel` of `values` (scaled) up to sample `end`,
// at most about two points per pixel column of a plot `width_px` wide (more
// cost vertices and show nothing more).
void SetLine(mjvFigure* f, int i, const TrialRecord& r,
             const Eigen::MatrixXd& values, int channel, double scale,
             std::size_t end, const std::array<float, 3>& rgb, int width_px) {
  const std::size_t samples = static_cast<std::size_t>(r.time_s.size());
  const std::size_t points_max = static_cast<std::size_t>(
      std::clamp(2 * width_px, 2, static_cast<int>(mjMAXLINEPNT)));
  const std::size_t stride = (samples + points_max - 1) / points_max;
  int points = 0;
  for (std::size_t n = 0; n < end && points < mjMAXLINEPNT; n += stride) {
    f->linedata[i][2 * points] = static_cast<float>(r.time_s(n));
    f->linedata[i][2 * points + 1] =
        static_cast<float>(scale * values(n, channel));
    ++points;
  }
  f->linepnt[i] = points;
  std::memcpy(f->linergb[i], rgb.data(), sizeof f->linergb[i]);
}

// A vertical line over the whole y range at `time_s`.
void SetCursor(mjvFigure* f, int i, double time_s) {
  const float t = static_cast<float>(time_s);
  f->linedata[i][0] = t;
  f->linedata[i][1] = f->range[1][0];
  f->linedata[i][2] = t;
  f->linedata[i][3] = f->range[1][1];
  f->linepnt[i] = 2;
  std::memcpy(f->linergb[i], kCursorRgb.data(), sizeof f->linergb[i]);
}

}  // namespace

double MaxAbsErrorRad(const TrialRecord& record,
                      const std::vector<int>& channels) {
  double largest = 0.0;
  for (int c : channels) {
    largest = std::max(largest,
                       (record.reference_rad.col(c) - record.output_rad.col(c))
                           .cwiseAbs()
                           .maxCoeff());
  }
  return largest;
}

InsetPlots::InsetPlots() : figure_(std::make_unique<mjvFigure>()) {}
InsetPlots::~InsetPlots() = default;

void InsetPlots::Draw(const TrialRecord& r, std::size_t last_sample,
                      double time_s, const PaneLayout& layout,
                      const std::vector<int>& channels,
                      const std::array<double, 2>& range_rad, bool cursor,
                      const mjrContext* context) {
  mjvFigure& f = *figure_;
  const std::vector<PlotLine> lines = PlotLinesFor(channels);
  const std::size_t samples = static_cast<std::size_t>(r.time_s.size());
  const int count = std::min<int>(static_cast<int>(lines.size()),
                                  mjMAXLINE - 1);  // one left for the cursor

  // Attitude: the time axis is the error plot's, right under it.
  ResetFigure(&f, "attitude (rad), t in s", r);
  std::snprintf(f.yformat, sizeof f.yformat, "%%.2f");
  f.flg_ticklabel[0] = 0;
  std::array<double, 2> range = range_rad;
  if (range[0] < 0 && range[1] > 0) {
    // Symmetric about zero: the middle tick is 0 itself, never "-0".
    range[1] = std::max(-range[0], range[1]);
    range[0] = -range[1];
  }
  const double margin = 0.1 * std::max(range[1] - range[0], 1e-3);
  f.range[1][0] = static_cast<float>(range[0] - margin);
  f.range[1][1] = static_cast<float>(range[1] + margin);
  // mjvFigure has one line width and no dash pattern: references are told
  // apart from responses by a pale shade of the channel's colour.
  for (int i = 0; i < count; ++i) {
    const PlotLine& line = lines[i];
    // References are known in advance: drawn whole. Outputs grow with time.
    SetLine(&f, i, r, line.reference ? r.reference_rad : r.output_rad,
            line.channel, 1.0, line.reference ? samples : last_sample + 1,
            line.rgb, layout.attitude_plot.width);
  }
  if (cursor) SetCursor(&f, count, time_s);
  mjr_figure(layout.attitude_plot, &f, context);

  // Error, on an axis of its own scaled to this trial's largest error.
  const ErrorAxis axis = ErrorAxisFor(MaxAbsErrorRad(r, channels));
  const std::string title = fmt::format("error r - y ({})", axis.unit);
  ResetFigure(&f, title.c_str(), r);
  std::snprintf(f.yformat, sizeof f.yformat, "%%.3g");
  f.range[1][0] = static_cast<float>(-axis.limit);
  f.range[1][1] = static_cast<float>(axis.limit);
  const Eigen::MatrixXd error = r.reference_rad - r.output_rad;
  int error_lines = 0;
  for (const PlotLine& line : lines) {
    if (line.reference) continue;
    SetLine(&f, error_lines++, r, error, line.channel, axis.scale,
            last_sample + 1, line.rgb, layout.error_plot.width);
  }
  if (cursor) SetCursor(&f, error_lines, time_s);
  mjr_figure(layout.error_plot, &f, context);

  if (count == 0) return;
  const mjrRect& column = layout.plot_legend;
  const int row_height =
      std::min(column.height / count, context->charHeight + 8);
  for (int i = 0; i < count; ++i) {
    const mjrRect row{column.left,
                      column.bottom + column.height - (i + 1) * row_height,
                      column.width, row_height};
    mjr_label(row, mjFONT_NORMAL, lines[i].legend.c_str(), 0.1f, 0.1f, 0.1f,
              0.6f, lines[i].rgb[0], lines[i].rgb[1], lines[i].rgb[2], context);
  }
}

}  // namespace hbird
