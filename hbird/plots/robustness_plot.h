// The robustness map of a sweep table (sweep_runner.h) as a PNG, drawn by
// gnuplot in a subprocess: final error ratio ||e_K|| / ||e_1||, measured
// (filled) and predicted (open, dashed) against the swept values - curves
// (one pair per law or other non-numeric setting) for one numeric grid
// axis, a heat map per group for two (predicted non-convergence ringed),
// and for Monte Carlo one scatter panel per swept setting. Ratio 1 (the
// convergence boundary) is drawn; diverged cases sit on the top edge.
#ifndef HBIRD_PLOTS_ROBUSTNESS_PLOT_H_
#define HBIRD_PLOTS_ROBUSTNESS_PLOT_H_

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace hbird {

// The gnuplot data file and script for `table`, or `problem` saying why
// there is nothing to plot. What WriteRobustnessPlot runs; for tests.
struct RobustnessScript {
  std::string data;    // robustness.dat
  std::string script;  // robustness.gp
  std::string problem;
};
RobustnessScript RobustnessPlotScript(const nlohmann::json& table);

// Writes `png_path` atomically. Returns a warning instead when there is
// nothing to plot or gnuplot is missing or fails (the sweep's tables are
// written either way).
std::optional<std::string> WriteRobustnessPlot(const nlohmann::json& table,
                                               const std::string& png_path);

}  // namespace hbird

#endif  // HBIRD_PLOTS_ROBUSTNESS_PLOT_H_
