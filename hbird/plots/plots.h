// PNG plots of a run directory, drawn by gnuplot (a subprocess):
//   convergence.png  error 2-norm per channel vs trial, log scale (each
//                    channel its own point type and dash), a diverged
//                    trial marked by a vertical line, and the paper's
//                    values as markers where the scenario declares the
//                    table it reproduces (paper_table)
//   tracking.png     reference and output of the first, a middle and the
//                    last trial, per channel
//   input.png        input 2-norm per trial and the ILC input of those trials
#ifndef HBIRD_PLOTS_PLOTS_H_
#define HBIRD_PLOTS_PLOTS_H_

#include <array>
#include <iosfwd>
#include <string>
#include <vector>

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
