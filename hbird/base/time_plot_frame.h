// Where the time axis of the time-series plots (tracking, error) lies in
// the picture, as fractions of its width: gnuplot puts it there (plots.cc,
// "set lmargin at screen"), so the report can draw a time cursor over the
// PNG without knowing how gnuplot laid it out.
#ifndef HBIRD_BASE_TIME_PLOT_FRAME_H_
#define HBIRD_BASE_TIME_PLOT_FRAME_H_

namespace hbird {

inline constexpr double kTimeAxisLeftFraction = 0.09;
inline constexpr double kTimeAxisRightFraction = 0.78;

}  // namespace hbird

#endif  // HBIRD_BASE_TIME_PLOT_FRAME_H_
