// Where a video pane puts its parts, and how wide MuJoCo's text is: the
// title and numbers at the top, the colour legend, and at the bottom two
// inset plots (attitude, and the error on its own auto-scaled axis) with
// their legend column. Plain geometry and the font's character widths, so
// tests can check a layout against the pixels a frame shows.
#ifndef HBIRD_RENDER_PANE_LAYOUT_H_
#define HBIRD_RENDER_PANE_LAYOUT_H_

#include <mujoco/mujoco.h>

#include <string>
#include <string_view>

namespace hbird {

struct PaneLayout {
  bool wide = false;      // a single pane wider than 6:5: plots lower right
  mjrRect text;           // title and numbers, from the top left
  mjrRect legend;         // the colour legend's rows, from its top left
  mjrRect attitude_plot;  // r(t) and y(t)
  mjrRect error_plot;     // r(t) - y(t), own axis, the time axis under it
  mjrRect plot_legend;    // one label per line of the attitude plot
};

// `legend_rows`: rows of the colour legend (ghost, and the arrow if any).
PaneLayout LayOutPane(const mjrRect& viewport, int legend_rows,
                      const mjrContext& context);

// Height of one row of `font` (mjFONT_NORMAL or mjFONT_BIG), in pixels.
int TextRowPx(const mjrContext& context, int font);

// Width of `text` in `font`, in pixels (characters outside ASCII count as
// the widest ASCII character).
int TextWidthPx(const mjrContext& context, int font, std::string_view text);

// `text` if it is at most `max_px` wide in `font`, else its longest prefix
// that is, with "..." (never inside a UTF-8 sequence).
std::string FitToWidth(const mjrContext& context, int font,
                       const std::string& text, int max_px);

// "trial 1 (before learning)", "trial 16 (after learning)"; "trial 16
// (after)" (cut if need be) when the full title is wider than `max_px` in
// the big font.
std::string PaneTitle(const mjrContext& context, int trial, int max_px);

// The error plot's axis: values times `scale` in `unit`, symmetric up to
// `limit` (in that unit), so an error of 5e-3 rad reads "5 mrad" and fills
// the plot as an error of 0.1 rad does.
struct ErrorAxis {
  double scale = 1.0;
  const char* unit = "rad";
  double limit = 1.0;
};
ErrorAxis ErrorAxisFor(double max_abs_error_rad);

}  // namespace hbird

#endif  // HBIRD_RENDER_PANE_LAYOUT_H_
