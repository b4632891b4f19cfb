#include "hbird/plots/robustness_plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <vector>

#include "hbird/base/series_colours.h"
#include "hbird/plots/gnuplot.h"

namespace hbird {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr const char* kDataName = "robustness.dat";
constexpr const char* kRobustnessScriptName = "robustness.gp";
constexpr const char* kPictureName = "robustness.png";

// A noenhanced text literal (gnuplot.h): no user string reaches gnuplot as
// code.
std::string Quoted(const std::string& text) { return GnuplotText(text, false); }

// A ratio as plotted: NaN (none) stays NaN, others clipped to [1e-300, cap].
double Capped(const Json& value, double cap) {
  if (!value.is_number()) return std::nan("");
  return std::clamp(value.get<double>(), 1e-300, cap);
}

const Json& Measured(const Json& c) {
  static const Json none;
  return c.contains("measured") && c["measured"].is_object() &&
                 c["measured"].contains("final_ratio")
             ? c["measured"]["final_ratio"]
             : none;
}
const Json& Predicted(const Json& c) {
  static const Json none;
  return c.contains("predicted") && c["predicted"].is_object() &&
                 c["predicted"].contains("final_ratio")
             ? c["predicted"]["final_ratio"]
             : none;
}

bool MeasuredMonotone(const Json& c) {
  return c.contains("measured") && c["measured"].is_object() &&
         c["measured"].value("monotone", false);
}
// 1: certified monotone (docs/robustness.md), 0: not, NaN: no certificate.
std::string Certified(const Json& c) {
  if (!c.contains("predicted") || !c["predicted"].is_object()) return "NaN";
  const Json& v = c["predicted"].value("certified_monotone", Json());
  return v.is_boolean() ? (v.get<bool>() ? "1" : "0") : "NaN";
}

// gnuplot reads "NaN" as a missing value: the point is not drawn.
std::string Number(double value) {
  return std::isnan(value) ? std::string("NaN") : fmt::format("{}", value);
}

// The x axis of one swept setting: log when every value is positive and
// they span a decade or more; the values themselves as ticks when a grid
// has few of them (gnuplot puts only decades on a log axis).
std::string AxisCommands(const char* axis, const std::set<double>& values,
                         bool grid) {
  const double low = *values.begin();
  const double high = *values.rbegin();
  std::string commands;
  const bool log = low > 0 && high / low >= 10;
  commands += log ? fmt::format("set logscale {}\n", axis)
                  : fmt::format("unset logscale {}\n", axis);
  if (grid && values.size() <= 12) {
    std::string tics;
    for (double v : values) {
      tics += fmt::format("{}'{}' {}", tics.empty() ? "" : ", ", v, v);
    }
    commands += fmt::format("set {}tics ({})\n", axis, tics);
  } else {
    commands +=
        fmt::format("set {}tics autofreq\nset format {} '%g'\n", axis, axis);
  }
  return commands;
}

}  // namespace

RobustnessScript RobustnessPlotScript(const Json& table) {
  RobustnessScript out;
  const Json& cases = table["cases"];
  if (cases.empty()) {
    out.problem = "robustness plot: no cases";
    return out;
  }
  const std::size_t num_keys = table["keys"].size();
  const bool grid = table["mode"] == "grid";
  // Numeric axes take part as coordinates, the others split the curves.
  std::vector<bool> numeric(num_keys, true);
  std::vector<std::set<std::string>> labels(num_keys);
  std::vector<std::set<double>> values(num_keys);
  for (const Json& c : cases) {
    for (std::size_t a = 0; a < num_keys; ++a) {
      const Json& p = c["parameters"][a];
      if (p["value"].is_number()) {
        values[a].insert(p["value"].get<double>());
      } else {
        numeric[a] = false;
      }
      labels[a].insert(p["label"].get<std::string>());
    }
  }
  std::vector<std::size_t> coordinates, splits;
  for (std::size_t a = 0; a < num_keys; ++a) {
    if (numeric[a] && labels[a].size() > 1)
      coordinates.push_back(a);
    else if (labels[a].size() > 1)
      splits.push_back(a);
  }
  if (coordinates.empty()) {
    out.problem = "robustness plot: no numeric swept setting to plot against";
    return out;
  }
  const bool heat_map = coordinates.size() >= 2 && grid;

  double max_finite = 1.0, min_finite = 1.0;
  for (const Json& c : cases) {
    for (const Json* r : {&Measured(c), &Predicted(c)}) {
      if (r->is_number() && std::isfinite(r->get<double>()) &&
          r->get<double>() > 0) {
        min_finite = std::min(min_finite, r->get<double>());
        // A predicted ratio of 1e30 would squash the measured ones.
        if (r == &Measured(c))
          max_finite = std::max(max_finite, r->get<double>());
      }
    }
  }
  const double cap =
      std::max(10.0, max_finite * 3.0);  // where diverged cases sit

  // One gnuplot index per group; columns: the coordinates (in order), the
  // measured ratio, its log10, converged (1/0), the predicted ratio.
  std::map<std::string, std::string> groups;
  for (const Json& c : cases) {
    std::string group;
    for (std::size_t a : splits) {
      group += (group.empty() ? "" : ", ") +
               c["parameters"][a]["label"].get<std::string>();
    }
    const Json& r = Measured(c);
    const double ratio = r.is_number() ? Capped(r, cap) : cap;
    const bool converged = r.is_number() && r.get<double>() < 1.0;
    std::string row;
    for (std::size_t a : coordinates) {
      row += Number(c["parameters"][a]["value"].get<double>()) + " ";
    }
    row += fmt::format("{} {} {} {} {} {}\n", ratio, std::log10(ratio),
                       converged ? 1 : 0, Number(Capped(Predicted(c), cap)),
                       MeasuredMonotone(c) ? 1 : 0, Certified(c));
    groups[group.empty() ? "all" : group] += row;
  }
  for (const auto& [name, rows] : groups) out.data += rows + "\n\n";

  const std::size_t n = coordinates.size();
  const std::size_t measured_column = n + 1;
  const std::size_t log_column = n + 2;
  const std::size_t converged_column = n + 3;
  const std::size_t predicted_column = n + 4;
  const std::size_t monotone_column = n + 5;
  const std::size_t certified_column = n + 6;
  const auto key = [&](std::size_t a) {
    return table["keys"][a].get<std::string>();
  };
  const std::string name = table["name"].is_string()
                               ? table["name"].get<std::string>()
                               : std::string("sweep");
  const std::string data_path = Quoted(kDataName);
  const std::string ratio_label =
      Quoted("final error ratio ||e_K|| / ||e_1|| (diverged: top edge)");

  // Panels: a heat map per group (grid, two axes); one panel per swept
  // setting for Monte Carlo; one panel of curves for a one-axis grid.
  const std::size_t panels =
      heat_map ? groups.size() : (grid ? 1 : coordinates.size());
  const std::size_t columns =
      heat_map ? panels : std::min<std::size_t>(3, panels);
  const std::size_t rows = (panels + columns - 1) / columns;
  const int panel_width = panels == 1 ? 960 : 520;
  const int panel_height = panels == 1 ? 640 : 420;
  std::string& script = out.script;
  script += fmt::format(
      "set terminal pngcairo size {},{} noenhanced font 'Sans,10'\n"
      "set output {}\nset grid\nset key below\nset mytics 10\n",
      panel_width * static_cast<int>(columns),
      panel_height * static_cast<int>(rows) + (panels > 1 ? 40 : 0),
      Quoted(kPictureName));
  // The page title names the sweep; each panel's says what it shows.
  const std::string title =
      name +
      ": final error ratio, measured (filled) and predicted (open); "
      "squares: certified monotone";
  if (panels > 1) {
    script += fmt::format("set multiplot layout {},{} title {}\n", rows,
                          columns, Quoted(title));
  }

  if (heat_map) {
    script +=
        "set view map\nset palette defined (-3 'blue', 0 'white', 3 'red')\n"
        "set cbrange [-3:3]\nset cblabel 'log10 measured final ratio'\n";
    int index = 0;
    for (const auto& [group, rows_text] : groups) {
      script += AxisCommands("x", values[coordinates[0]], grid) +
                AxisCommands("y", values[coordinates[1]], grid);
      script += fmt::format(
          "set title {}\nset xlabel {}\nset ylabel {}\n"
          "plot {} index {} using 1:2:{} with points pt 5 ps 3 palette "
          "notitle, \\\n"
          "  '' index {} using 1:(${} < 1 ? $2 : 1/0) with points pt 2 ps 1.5 "
          "lc rgb 'black' title 'measured: not converging', \\\n"
          "  '' index {} using 1:(${} >= 1 ? $2 : 1/0) with points pt 6 ps 2.5 "
          "lw 2 lc rgb 'black' title 'predicted: not converging', \\\n"
          "  '' index {} using 1:(${} == 1 ? $2 : 1/0) with points pt 4 ps 3.4 "
          "lw 2 lc rgb '#1a9850' title 'certified monotone "
          "(||I - G_true L|| < 1)'\n",
          Quoted(panels == 1 ? title : group), Quoted(key(coordinates[0])),
          Quoted(key(coordinates[1])), data_path, index, log_column, index,
          converged_column, index, predicted_column, index, certified_column);
      ++index;
    }
  } else {
    for (std::size_t panel = 0; panel < panels; ++panel) {
      const std::size_t axis = grid ? 0 : panel;  // index into coordinates
      script += AxisCommands("x", values[coordinates[axis]], grid);
      script += fmt::format(
          "set title {}\nset xlabel {}\nset ylabel {}\nset logscale y\n"
          "set format y '%g'\nset yrange [{}:{}]\n",
          Quoted(panels == 1 ? title : key(coordinates[axis])),
          Quoted(key(coordinates[axis])), ratio_label,
          std::max(min_finite / 3, 1e-12), cap * 2);
      std::string plot = "plot ";
      int index = 0;
      for (const auto& [group, rows_text] : groups) {
        const char* colour = kSeriesColours[index % kSeriesColours.size()];
        // One group (nothing else swept): no group name in the key.
        const std::string prefix = groups.size() == 1 ? "" : group + ": ";
        plot += fmt::format(
            "{} index {} using {}:{} with {} pt 7 ps 1 lw 2 lc rgb '{}' "
            "title {}, \\\n"
            "  '' index {} using {}:{} with {} pt 6 ps 1.6 lw 1.5 dt 2 "
            "lc rgb '{}' title {}, \\\n  ",
            data_path, index, axis + 1, measured_column,
            grid ? "linespoints" : "points", colour,
            Quoted(prefix + "measured"), index, axis + 1, predicted_column,
            grid ? "linespoints" : "points", colour,
            Quoted(prefix + "predicted"));
        // The certified region over the measured outcome: a square round
        // each certified case, a cross on each measured non-monotone one.
        plot += fmt::format(
            "'' index {} using {}:(${} == 1 ? ${} : 1/0) with points pt 4 "
            "ps 2.4 lw 2 lc rgb '{}' title {}, \\\n"
            "  '' index {} using {}:(${} == 0 ? ${} : 1/0) with points pt 2 "
            "ps 1.4 lw 1.5 lc rgb 'black' {}, \\\n  ",
            index, axis + 1, certified_column, measured_column, colour,
            Quoted(prefix + "certified monotone (||I - G_true L|| < 1)"), index,
            axis + 1, monotone_column, measured_column,
            index == 0 ? "title 'measured: not monotone'" : "notitle");
        ++index;
      }
      script += plot +
                "1 with lines dashtype 3 lw 2 lc rgb 'black' title "
                "'ratio 1: convergence boundary'\n";
    }
  }
  if (panels > 1) script += "unset multiplot\n";
  script += "set output\n";
  return out;
}

std::optional<std::string> WriteRobustnessPlot(const Json& table,
                                               const std::string& png_path) {
  const RobustnessScript plot = RobustnessPlotScript(table);
  if (!plot.problem.empty()) return plot.problem;
  const fs::path png(png_path);
  const std::string& data = plot.data;
  const std::string& script = plot.script;
  try {
    const PlotWorkspace workspace(png.parent_path().empty()
                                      ? std::string(".")
                                      : png.parent_path().string());
    workspace.Write(kDataName, data);
    workspace.Write(kRobustnessScriptName, script);
    workspace.RunGnuplot(kRobustnessScriptName);
    workspace.InstallPng(kPictureName, png.string());
  } catch (const PlotToolMissing& e) {
    return fmt::format("robustness plot skipped: {}", e.what());
  } catch (const std::exception& e) {
    return fmt::format("robustness plot not written: {}", e.what());
  }
  return std::nullopt;
}

}  // namespace hbird
