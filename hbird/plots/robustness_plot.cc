#include "hbird/plots/robustness_plot.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <vector>

#include "hbird/plots/gnuplot.h"

namespace hbird {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr const char* kDataName = "robustness.dat";
constexpr const char* kScriptName = "robustness.gp";
constexpr const char* kPictureName = "robustness.png";

// A noenhanced text literal (gnuplot.h): no user string reaches gnuplot as
// code.
std::string Quoted(const std::string& text) { return GnuplotText(text, false); }

struct Point {
  double x = 0, y = 0;
  double ratio = 0;  // capped for diverged cases
  bool converged = false;
};

}  // namespace

std::optional<std::string> WriteRobustnessPlot(const Json& table,
                                               const std::string& png_path) {
  const Json& cases = table["cases"];
  if (cases.empty()) return "robustness plot: no cases";
  const std::size_t num_keys = table["keys"].size();
  // Numeric axes take part as coordinates, the others split the curves.
  std::vector<bool> numeric(num_keys, true);
  std::vector<std::set<std::string>> labels(num_keys);
  for (const Json& c : cases) {
    for (std::size_t a = 0; a < num_keys; ++a) {
      const Json& p = c["parameters"][a];
      if (!p["value"].is_number()) numeric[a] = false;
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
  if (coordinates.empty())
    return "robustness plot: no numeric swept setting to plot against";
  const bool heat_map = coordinates.size() >= 2 && table["mode"] == "grid";

  double max_finite = 1.0, min_finite = 1.0;
  for (const Json& c : cases) {
    const Json& r =
        c.contains("measured") ? c["measured"]["final_ratio"] : Json();
    if (r.is_number()) {
      max_finite = std::max(max_finite, r.get<double>());
      min_finite = std::min(min_finite, r.get<double>());
    }
  }
  const double cap =
      std::max(10.0, max_finite * 3.0);  // where diverged cases sit
  std::map<std::string, std::vector<Point>> groups;
  for (const Json& c : cases) {
    std::string group;
    for (std::size_t a : splits) {
      group += (group.empty() ? "" : ", ") +
               c["parameters"][a]["label"].get<std::string>();
    }
    Point p;
    p.x = c["parameters"][coordinates[0]]["value"];
    if (coordinates.size() > 1) p.y = c["parameters"][coordinates[1]]["value"];
    const Json& r =
        c.contains("measured") ? c["measured"]["final_ratio"] : Json();
    p.ratio = r.is_number() ? std::max(r.get<double>(), 1e-300) : cap;
    p.converged = r.is_number() && r.get<double>() < 1.0;
    groups[group.empty() ? "all" : group].push_back(p);
  }

  const fs::path png(png_path);
  std::string data;
  for (const auto& [name, points] : groups) {
    for (const Point& p : points) {
      data += fmt::format("{} {} {} {} {}\n", p.x, p.y, p.ratio,
                          std::log10(p.ratio), p.converged ? 1 : 0);
    }
    data += "\n\n";  // one gnuplot index per group
  }
  // Fixed names inside the workspace: the script names no user path.
  const std::string data_path = kDataName;
  const auto key = [&](std::size_t a) {
    return table["keys"][a].get<std::string>();
  };
  std::string script = fmt::format(
      "set terminal pngcairo size {},{} noenhanced\nset output {}\n"
      "set title {}\nset grid\n",
      heat_map ? 520 * std::max<std::size_t>(1, groups.size()) : 900, 600,
      Quoted(kPictureName),
      Quoted(
          fmt::format("{}: final error ratio ||e_K||/||e_1|| (diverged at top; "
                      "ratio 1 = convergence boundary)",
                      table["name"].get<std::string>())));
  bool log_x = true, log_y = heat_map;  // a positive axis spans decades
  for (const auto& [name, points] : groups) {
    for (const Point& p : points) {
      log_x = log_x && p.x > 0;
      log_y = log_y && p.y > 0;
    }
  }
  if (!heat_map) {
    script += fmt::format(
        "set xlabel {}\nset ylabel 'final error ratio'\nset logscale y\n",
        Quoted(key(coordinates[0])));
    if (log_x) script += "set logscale x\n";
    script += fmt::format("set yrange [{}:{}]\nset key outside right\nplot ",
                          std::max(min_finite / 3, 1e-12), cap * 2);
    int index = 0;
    for (const auto& [name, points] : groups) {
      script += fmt::format("{} index {} using 1:3 with {} title {}, ",
                            Quoted(data_path), index++,
                            table["mode"] == "grid" ? "linespoints" : "points",
                            Quoted(name));
    }
    script +=
        "1 with lines dashtype 2 lc rgb 'black' title 'boundary (ratio 1)'\n";
  } else {
    script +=
        fmt::format("set multiplot layout 1,{}\nset view map\n", groups.size());
    script +=
        "set palette defined (-3 'blue', 0 'white', 3 'red')\n"
        "set cbrange [-3:3]\n";
    script += "set cblabel 'log10 final ratio'\n";
    int index = 0;
    for (const auto& [name, points] : groups) {
      script += fmt::format(
          "set title {}\nset xlabel {}\nset ylabel {}\n{}"
          "plot {} index {} using 1:2:4 with points pt 5 ps 3 palette notitle, "
          "'' index {} using 1:($5 < 1 ? $2 : 1/0) with points pt 2 ps 1.5 "
          "lc rgb 'black' title 'not converging'\n",
          Quoted(name), Quoted(key(coordinates[0])),
          Quoted(key(coordinates[1])),
          std::string(log_x ? "set logscale x\n" : "") +
              (log_y ? "set logscale y\n" : ""),
          Quoted(data_path), index, index);
      ++index;
    }
    script += "unset multiplot\n";
  }
  try {
    const PlotWorkspace workspace(png.parent_path().empty()
                                      ? std::string(".")
                                      : png.parent_path().string());
    workspace.Write(kDataName, data);
    workspace.Write(kScriptName, script);
    workspace.RunGnuplot(kScriptName);
    workspace.InstallPng(kPictureName, png.string());
  } catch (const PlotToolMissing& e) {
    return fmt::format("robustness plot skipped: {}", e.what());
  } catch (const std::exception& e) {
    return fmt::format("robustness plot not written: {}", e.what());
  }
  return std::nullopt;
}

}  // namespace hbird
