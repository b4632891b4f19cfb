// An inline SVG chart of a sweep's predicted against measured final error
// ratios (log-log, one colour per series, the diagonal where they agree),
// drawn by the report itself: robustness.png shows the measured ratios; this
// puts the prediction beside them for any sweep, grid or Monte Carlo.
#ifndef HBIRD_REPORT_RATIO_CHART_H_
#define HBIRD_REPORT_RATIO_CHART_H_

#include <string>
#include <vector>

namespace hbird {

struct RatioPoint {
  // What robustness.png groups by (the non-numeric swept settings' labels),
  // or the law; text, escaped by the chart. Colours follow the sorted
  // series names through kSeriesColours, as robustness.png's curves do.
  std::string series;
  double predicted = 0.0;  // ||e_K|| / ||e_1||, > 0 to be drawn
  double measured = 0.0;
};

// The <svg> element; points with a non-finite or non-positive ratio are
// left out and counted in `left_out` (for the caption under the chart,
// where no width cuts it). Empty when no point can be drawn.
std::string PredictedVsMeasuredSvg(const std::vector<RatioPoint>& points,
                                   int* left_out = nullptr);

}  // namespace hbird

#endif  // HBIRD_REPORT_RATIO_CHART_H_
