#include "hbird/cli/robust_command.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <ostream>

#include "hbird/base/atomic_file.h"
#include "hbird/base/csv_cell.h"
#include "hbird/base/exit_code.h"
#include "hbird/base/json_number.h"
#include "hbird/cli/command_errors.h"
#include "hbird/cli/command_set.h"
#include "hbird/cli/commands.h"
#include "hbird/scenario/scenario_file.h"

namespace hbird {
namespace {

using Json = nlohmann::json;

constexpr const char* kCriterion =
    "||I - G_true L||_2 < 1 on the lifted operators of the linearised true "
    "plant (exact monotone convergence of ||e_k||_2 for every e_1)";
constexpr const char* kFrequencyCriterion =
    "sigma_max(I - beta G_true(e^jw) G(e^jw)^H) < 1 at every grid w (Owens, "
    "Hatonen & Daley 2009; SISO: |1 - beta |G|^2 U| < 1)";

std::string AxisName(const UncertainAxis& axis) {
  return axis.key.substr(sizeof("uncertainty.") - 1);
}

}  // namespace

Json RobustRegionJson(const RobustRegion& r) {
  Json axes = Json::array();
  for (const UncertainAxis& a : r.axes) {
    axes.push_back({{"key", a.key},
                    {"low", a.low},
                    {"high", a.high},
                    {"spacing", a.log_spaced ? "log" : "linear"},
                    {"values", a.values}});
  }
  Json points = Json::array();
  for (const RobustPoint& p : r.points) {
    Json point = {{"coordinates", p.coordinates},
                  {"norm_2", JsonNumber<Json>(p.norm_2)},
                  {"certified", p.certified},
                  {"flown_final_ratio", JsonNumber<Json>(p.flown_final_ratio)},
                  {"flown_monotone", p.flown_monotone}};
    if (r.gradient) {
      const FrequencyCondition& f = p.frequency;
      point["frequency"] = {{"evaluated", f.evaluated},
                            {"not_evaluated", f.not_evaluated},
                            {"worst", JsonNumber<Json>(f.worst)},
                            {"worst_omega_rad_per_sample",
                             JsonNumber<Json>(f.worst_omega_rad_per_sample)},
                            {"margin", JsonNumber<Json>(f.margin)},
                            {"holds", f.holds}};
    }
    points.push_back(point);
  }
  Json intervals = Json::array();
  for (const auto& [low, high] : CertifiedIntervals(r)) {
    intervals.push_back({low, high});
  }
  Json flown = Json::array();
  for (const auto& [low, high] : FlownMonotoneIntervals(r)) {
    flown.push_back({low, high});
  }
  Json out = {{"law", r.law},
              {"form", r.form},
              {"certifiable", r.certifiable},
              {"not_certified", r.not_certified},
              {"criterion", kCriterion},
              {"certified_norm_below", 1.0 - kCertifiedNormMargin},
              {"num_samples", r.num_samples},
              {"lifted_size", r.lifted_size},
              {"input_delay_samples", r.delay_samples},
              {"nominal_norm_2", JsonNumber<Json>(r.nominal_norm_2)},
              {"axes", axes},
              {"points", points},
              {"certified_points", r.certified_points},
              {"certified_intervals", intervals},
              {"trials", r.trials},
              {"flown_monotone_intervals", flown}};
  if (r.gradient) {
    out["gradient_beta"] = r.beta;
    out["frequency_criterion"] = kFrequencyCriterion;
    out["frequency_grid"] =
        fmt::format("w_i = pi i / {}, i = 0..{} rad/sample",
                    r.frequency_points - 1, r.frequency_points - 1);
  }
  return out;
}

std::string RobustRegionCsv(const RobustRegion& r) {
  std::string csv;
  for (const UncertainAxis& a : r.axes) csv += CsvText(AxisName(a)) + ",";
  csv += "norm_2,certified,flown_final_ratio,flown_monotone";
  if (r.gradient) csv += ",frequency_worst,frequency_margin,frequency_holds";
  csv += "\n";
  for (const RobustPoint& p : r.points) {
    for (double v : p.coordinates) csv += CsvNumber(v) + ",";
    csv += CsvNumber(p.norm_2) + (p.certified ? ",1," : ",0,") +
           CsvNumber(p.flown_final_ratio) + (p.flown_monotone ? ",1" : ",0");
    if (r.gradient) {
      csv += "," + CsvNumber(p.frequency.worst) + "," +
             CsvNumber(p.frequency.margin) + (p.frequency.holds ? ",1" : ",0");
    }
    csv += "\n";
  }
  return csv;
}

std::vector<std::string> RobustSummaryLines(const RobustRegion& r) {
  std::vector<std::string> lines;
  std::string box;
  for (const UncertainAxis& a : r.axes) {
    box += fmt::format("{}{} in [{:.4g}, {:.4g}] ({} {} values)",
                       box.empty() ? "" : ", ", AxisName(a), a.low, a.high,
                       a.values.size(), a.log_spaced ? "log-spaced" : "even");
  }
  lines.push_back(
      fmt::format("uncertainty set: {}; {} true plants", box, r.points.size()));
  if (!r.certifiable) {
    lines.push_back(fmt::format("law {} ({}): not certified: {}", r.law, r.form,
                                r.not_certified));
    return lines;
  }
  lines.push_back(fmt::format(
      "law {} (fixed linear{}): criterion ||I - G_true L||_2 < 1 on the "
      "linearised true plant (3N = {}); nominal model {:.6g}",
      r.law, r.gradient ? fmt::format(", gradient beta {:.4g}", r.beta) : "",
      r.lifted_size, r.nominal_norm_2));
  lines.push_back(fmt::format("certified monotone at {} of {} grid points",
                              r.certified_points, r.points.size()));
  if (r.axes.size() == 1) {
    std::string runs;
    for (const auto& [low, high] : CertifiedIntervals(r)) {
      runs += fmt::format("{}[{:.4g}, {:.4g}]", runs.empty() ? "" : ", ", low,
                          high);
    }
    lines.push_back(
        fmt::format("certified {}: {} (between grid values "
                    "not proven)",
                    AxisName(r.axes[0]), runs.empty() ? "none" : runs));
    std::string flown;
    for (const auto& [low, high] : FlownMonotoneIntervals(r)) {
      flown += fmt::format("{}[{:.4g}, {:.4g}]", flown.empty() ? "" : ", ", low,
                           high);
    }
    lines.push_back(fmt::format(
        "flown on the linearised plants ({} trials from e_1 = r): monotone "
        "{}",
        r.trials, flown.empty() ? "nowhere" : flown));
  }
  if (r.gradient) {
    int holds = 0, evaluated = 0;
    double margin = std::numeric_limits<double>::infinity();
    for (const RobustPoint& p : r.points) {
      if (!p.frequency.evaluated) continue;
      ++evaluated;
      holds += p.frequency.holds ? 1 : 0;
      margin = std::min(margin, p.frequency.margin);
    }
    lines.push_back(
        evaluated == 0
            ? "frequency condition (Owens, Hatonen & Daley) not evaluated: " +
                  r.points.front().frequency.not_evaluated
            : fmt::format("frequency condition (Owens, Hatonen & Daley, {} "
                          "w in [0, pi]) holds at {} of {} points, smallest "
                          "margin {:.4g}",
                          r.frequency_points, holds, evaluated, margin));
  }
  return lines;
}

int RobustCommand(const RobustOptions& options, LawRegistry& registry,
                  std::ostream& out, std::ostream& err) {
  RobustRegion region;
  const int computed = RunReportingErrors(err, kExitBadInput, [&] {
    const Scenario scenario =
        LoadScenarioFile(options.scenario_file, registry, options.overrides);
    PrintNotes(scenario, err);
    region = ComputeRobustRegion(scenario, registry);
    return kExitOk;
  });
  if (computed != kExitOk) return computed;
  for (const std::string& line : RobustSummaryLines(region)) {
    out << line << "\n";
  }
  if (region.certifiable) {
    out << "\n";
    std::string header;
    for (const UncertainAxis& a : region.axes) {
      header += fmt::format("{:>26} ", AxisName(a));
    }
    header += fmt::format("{:>14} {:>9} {:>12} {:>8}", "||I-G_true L||",
                          "certified", "flown e_K/e_1", "monotone");
    if (region.gradient) header += fmt::format(" {:>12}", "freq. margin");
    out << header << "\n";
    for (const RobustPoint& p : region.points) {
      std::string row;
      for (double v : p.coordinates) row += fmt::format("{:>26.6g} ", v);
      row += fmt::format("{:>14.9f} {:>9} {:>12.4g} {:>8}", p.norm_2,
                         p.certified ? "yes" : "no", p.flown_final_ratio,
                         p.flown_monotone ? "yes" : "no");
      if (region.gradient) {
        row += p.frequency.evaluated
                   ? fmt::format(" {:>12.4g}", p.frequency.margin)
                   : fmt::format(" {:>12}", "-");
      }
      out << row << "\n";
    }
  }
  return RunReportingErrors(err, kExitRuntimeFailure, [&] {
    if (!options.json_file.empty()) {
      WriteFileAtomically(options.json_file,
                          RobustRegionJson(region).dump(2) + "\n");
      out << "json: " << options.json_file << "\n";
    }
    if (!options.csv_file.empty()) {
      WriteFileAtomically(options.csv_file, RobustRegionCsv(region));
      out << "csv: " << options.csv_file << "\n";
    }
    return kExitOk;
  });
}

void AddRobustCommand(CommandSet& commands) {
  auto options = std::make_shared<RobustOptions>();
  CLI::App* command = commands.Add(
      "robust",
      "Where in the scenario's uncertainty set the law is certified to "
      "converge monotonically",
      [options](CommandContext& context) {
        return RobustCommand(*options, context.laws, context.out, context.err);
      });
  command->add_option("FILE", options->scenario_file, "Scenario YAML file")
      ->required();
  CommandSet::AddSetOption(command, &options->overrides);
  command->add_option("--json", options->json_file,
                      "Also write the region as JSON to this file");
  command->add_option("--csv", options->csv_file,
                      "Also write one row per grid point as CSV to this file");
  commands.AddLawOptions(command);
}

}  // namespace hbird
