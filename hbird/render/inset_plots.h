// The two small plots of a video pane, drawn with mjr_figure: the attitude
// (reference pale, response full colour, one y range for every pane so
// before and after compare by eye) and the error r - y on its own axis,
// scaled to the trial's largest error (pane_layout.h ErrorAxisFor), so the
// error stays visible once the response hides under the reference. Both
// carry a time cursor at the frame's time.
#ifndef HBIRD_RENDER_INSET_PLOTS_H_
#define HBIRD_RENDER_INSET_PLOTS_H_

#include <mujoco/mujoco.h>

#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include "hbird/render/pane_layout.h"
#include "hbird/trial/trial_record.h"

namespace hbird {

// The cursor's colour (yellow: no plotted line is).
inline constexpr std::array<float, 3> kCursorRgb = {1.0f, 0.85f, 0.1f};

class InsetPlots {
 public:
  InsetPlots();
  ~InsetPlots();
  InsetPlots(const InsetPlots&) = delete;
  InsetPlots& operator=(const InsetPlots&) = delete;

  // Draws both plots and the legend column of `layout`. The responses and
  // errors grow up to `last_sample`; the cursor (if `cursor`) is at
  // `time_s`. `range_rad` is the attitude plot's shared y range.
  void Draw(const TrialRecord& record, std::size_t last_sample, double time_s,
            const PaneLayout& layout, const std::vector<int>& channels,
            const std::array<double, 2>& range_rad, bool cursor,
            const mjrContext* context);

 private:
  std::unique_ptr<mjvFigure> figure_;  // large (800 kB): on the heap
};

// Largest |r - y| of `channels` over the whole trial, rad.
double MaxAbsErrorRad(const TrialRecord& record,
                      const std::vector<int>& channels);

}  // namespace hbird

#endif  // HBIRD_RENDER_INSET_PLOTS_H_
