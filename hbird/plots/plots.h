// Plots of a run directory, drawn by gnuplot (a subprocess), each as PNG
// and as SVG beside it (the same picture, for a paper):
//   convergence      error 2-norm per channel vs trial, log scale (each
//                    channel its own point type and dash), the legend
//                    outside the axes, a diverged trial marked by a
//                    vertical line, and the paper's values as markers where
//                    the scenario declares the table it reproduces
//                    (paper_table), labelled with hbird's channel names. A
//                    trial's point at round-off (TrialsAtRoundOff) is left
//                    out, with a note under the title saying so.
//   convergence_relative  the same as e_k / e_1 per channel
//   tracking         reference and output of output.tracking_trials
//                    (TrackingTrials), per channel
//   error            r - y of those trials, per channel
//   input            input 2-norm per trial and the ILC input of those trials
#ifndef HBIRD_PLOTS_PLOTS_H_
#define HBIRD_PLOTS_PLOTS_H_

#include <array>
#include <iosfwd>
#include <string>
#include <vector>

#include "hbird/base/round_off.h"
#include "hbird/output/run_directory.h"
#include "hbird/plots/gnuplot.h"

namespace hbird {

// How a channel's curve is drawn on convergence.png (gnuplot's pointtype,
// pointsize, dashtype), by channel index (roll, pitch, yaw).
struct ChannelStyle {
  const char* colour;
  int point_type;
  double point_size;
  int dash_type;
};
extern const std::array<ChannelStyle, 3> kChannelStyles;

// Per channel, the trials whose error 2-norm is below kRoundOffErrorRad
// (base/round_off.h), on a channel whose reference is identically zero in
// `first_record` (when given): not drawn on a log axis, no ratio over them.
using RoundOffTrials = std::array<std::vector<int>, 3>;
RoundOffTrials TrialsAtRoundOff(const RunDirectory& run,
                                const TrialRecord* first_record);

// The trials with time series that output.tracking_trials names ("last"
// and "events" resolved), ascending; the first and last recorded trials if
// it names none that has any. Empty without time series.
std::vector<int> TrackingTrials(const RunDirectory& run);

// The file names WriteRunPlots writes (PNG and SVG of each plot).
std::vector<std::string> RunPlotFiles(bool time_series);

// The gnuplot script of a run's plots, its data inline; convergence.png
// only unless `time_series`. What WriteRunPlots runs; exposed for tests.
std::string RunPlotScript(const RunDirectory& run, bool time_series);

// Writes the plots into `run_directory` and returns their paths. gnuplot
// draws them in a private workspace (gnuplot.h); each is checked complete
// before it is renamed into place, so a failure leaves the old pictures.
// A run without time series (output.time_series: false) gets
// convergence.png only, and a note saying so in `notes`. Throws
// PlotToolMissing, RunDirectoryError, or PlotError with gnuplot's message.
// `laws`: the registry the directory's scenario.yaml is read with
// (ReadRunDirectory).
std::vector<std::string> WriteRunPlots(
    const std::string& run_directory, std::vector<std::string>* notes = nullptr,
    const LawRegistry* laws = nullptr);

// The same for `hbird run`: a failure is one "hbird: warning: ..." line on
// `err`, never an error of the run.
void WriteRunPlotsOrWarn(const std::string& run_directory, std::ostream& err,
                         const LawRegistry* laws = nullptr);

}  // namespace hbird

#endif  // HBIRD_PLOTS_PLOTS_H_
