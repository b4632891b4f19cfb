#include "hbird/fit/fit_spec.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include "hbird/base/numeric_csv.h"
#include "hbird/base/text_file.h"
#include "hbird/fit/fit_target.h"
#include "hbird/scenario/scenario_file.h"
#include "hbird/scenario/section_reader.h"
#include "hbird/scenario/yaml_document.h"
#include "hbird/scenario/yaml_scalars.h"

namespace hbird {
namespace fs = std::filesystem;
namespace {

// Bounds that keep one fit a few minutes, not a night.
constexpr int kMaxParameters = 16;
constexpr int kMaxEvaluations = 100000;
constexpr int kMaxStarts = 100;

FitParameter ReadParameter(const SectionReader& reader, const std::string& key,
                           const YAML::Node& node) {
  const std::string path = "fit.parameters." + key;
  reader.CheckKeys(node, path, {"range", "log", "start", "format"});
  const YAML::Node range = node["range"];
  if (!range || !range.IsSequence() || range.size() != 2) {
    reader.Fail(node, path + ".range", "expected [low, high]");
  }
  FitParameter p;
  p.key = key;
  p.low = reader.Number(range[0], path + ".range[0]");
  p.high = reader.Number(range[1], path + ".range[1]");
  if (!(p.low < p.high)) {
    reader.Fail(range, path + ".range", "expected low < high");
  }
  if (const YAML::Node log = node["log"]) {
    const std::optional<bool> flag = ParseBool(log);
    if (!flag) reader.Fail(log, path + ".log", "expected true or false");
    p.log = *flag;
  }
  if (p.log && !(p.low > 0.0)) {
    reader.Fail(range, path + ".range", "expected low > 0 for a log range");
  }
  p.start = p.ValueAt(0.5);
  if (const YAML::Node start = node["start"]) {
    p.start = reader.Number(start, path + ".start");
    if (p.start < p.low || p.start > p.high) {
      reader.Fail(start, path + ".start", "expected a value inside range");
    }
  }
  if (const YAML::Node format = node["format"]) {
    if (!format.IsScalar() || format.Scalar().find("{}") == std::string::npos) {
      reader.Fail(format, path + ".format",
                  "expected a string containing {} (where the number goes)");
    }
    p.format = format.Scalar();
  }
  return p;
}

FitTarget ReadTarget(const SectionReader& reader, const YAML::Node& node,
                     const std::string& file) {
  reader.CheckKeys(node, "fit.target",
                   {"table", "csv", "channel", "trials", "holdout_trials",
                    "relative_uncertainty"});
  const YAML::Node channel_node = node["channel"];
  std::string channel = "pitch";
  if (channel_node) {
    channel = channel_node.IsScalar() ? channel_node.Scalar() : "";
    if (channel != "roll" && channel != "pitch" && channel != "yaw") {
      reader.Fail(channel_node, "fit.target.channel",
                  "expected roll, pitch or yaw");
    }
  }
  FitTarget target;
  if (node["table"] && node["csv"]) {
    reader.Fail(node, "fit.target", "expected one of table or csv, not both");
  }
  if (const YAML::Node table = node["table"]) {
    const std::string id = table.IsScalar() ? table.Scalar() : "";
    std::optional<FitTarget> built_in = PaperTarget(id, channel);
    if (!built_in) {
      reader.Fail(table, "fit.target.table",
                  fmt::format("expected one of {} (with a channel the table "
                              "reports), got '{}'",
                              PaperTargetNames(), id));
    }
    target = *built_in;
  } else if (const YAML::Node csv = node["csv"]) {
    if (!csv.IsScalar() || csv.Scalar().empty()) {
      reader.Fail(csv, "fit.target.csv", "expected a file name");
    }
    const fs::path relative(csv.Scalar());
    const std::string path =
        relative.is_absolute()
            ? relative.string()
            : (fs::path(file).parent_path() / relative).string();
    try {
      target = CsvTarget(ReadNumericCsv(path), channel);
    } catch (const std::exception& error) {
      reader.Fail(csv, "fit.target.csv", error.what());
    }
  } else {
    reader.Fail(node, "fit.target", "expected table: NAME or csv: FILE");
  }
  if (const YAML::Node trials = node["trials"]) {
    if (!trials.IsSequence() || trials.size() < 2) {
      reader.Fail(trials, "fit.target.trials",
                  "expected a list of at least 2 trials");
    }
    FitTarget subset = target;
    subset.trials.clear();
    subset.error_2norm_rad.clear();
    subset.relative_uncertainty.clear();
    for (std::size_t i = 0; i < trials.size(); ++i) {
      const std::string path = fmt::format("fit.target.trials[{}]", i);
      const int trial = reader.Integer(trials[i], path, 1, 1000000);
      const auto at =
          std::find(target.trials.begin(), target.trials.end(), trial);
      if (at == target.trials.end()) {
        reader.Fail(trials[i], path,
                    fmt::format("trial {} is not in the target", trial));
      }
      if (!subset.trials.empty() && trial <= subset.trials.back()) {
        reader.Fail(trials[i], path, "expected ascending trials");
      }
      subset.trials.push_back(trial);
      subset.error_2norm_rad.push_back(
          target.error_2norm_rad[at - target.trials.begin()]);
      if (!target.relative_uncertainty.empty()) {
        subset.relative_uncertainty.push_back(
            target.relative_uncertainty[at - target.trials.begin()]);
      }
    }
    target = subset;
  }
  if (const YAML::Node u = node["relative_uncertainty"]) {
    const double value = reader.Number(u, "fit.target.relative_uncertainty");
    if (!(value > 0.0 && value < 1.0)) {
      reader.Fail(u, "fit.target.relative_uncertainty",
                  "expected a 1-sigma fraction in (0, 1), e.g. 0.05");
    }
    target.relative_uncertainty.assign(target.trials.size(), value);
    target.uncertainty_source =
        fmt::format("fit.target.relative_uncertainty = {}", value);
  }
  if (const YAML::Node holdout = node["holdout_trials"]) {
    if (!holdout.IsSequence()) {
      reader.Fail(holdout, "fit.target.holdout_trials",
                  "expected a list of trials");
    }
    for (std::size_t i = 0; i < holdout.size(); ++i) {
      const std::string path = fmt::format("fit.target.holdout_trials[{}]", i);
      const int trial = reader.Integer(holdout[i], path, 1, 1000000);
      if (std::find(target.trials.begin() + 1, target.trials.end(), trial) ==
          target.trials.end()) {
        reader.Fail(holdout[i], path,
                    fmt::format("trial {} is not a target trial after the "
                                "first (the reference)",
                                trial));
      }
      target.holdout_trials.push_back(trial);
    }
  }
  return target;
}

}  // namespace

bool FitTarget::IsHeldOut(int trial) const {
  return std::find(holdout_trials.begin(), holdout_trials.end(), trial) !=
         holdout_trials.end();
}

int FitTarget::FittedRatios() const {
  int count = 0;
  for (std::size_t i = 1; i < trials.size(); ++i) {
    if (!IsHeldOut(trials[i])) ++count;
  }
  return count;
}

void HoldOutTrials(FitSpec& spec, const std::vector<int>& trials) {
  const std::vector<int>& all = spec.target.trials;
  for (const int trial : trials) {
    if (std::find(all.begin() + 1, all.end(), trial) == all.end()) {
      throw ScenarioError(fmt::format(
          "{}: --holdout-trials: trial {} is not a target trial after the "
          "first (the reference; the target has trials {})",
          spec.file, trial, fmt::join(all, ", ")));
    }
    if (!spec.target.IsHeldOut(trial)) {
      spec.target.holdout_trials.push_back(trial);
    }
  }
}

void CheckFitIsPosed(const FitSpec& spec) {
  const int parameters = static_cast<int>(spec.parameters.size());
  const int ratios = spec.target.FittedRatios();
  if (ratios == 0) {
    throw ScenarioError(fmt::format(
        "{}: fit.target: every ratio is held out; nothing left to fit",
        spec.file));
  }
  if (parameters >= ratios && !spec.allow_underdetermined) {
    throw ScenarioError(fmt::format(
        "{}: fit.parameters: {} parameters for {} fitted ratios: the data "
        "cannot determine them (expected fewer parameters than ratios; to fit "
        "anyway set fit.allow_underdetermined: true or pass "
        "--allow-underdetermined)",
        spec.file, parameters, ratios));
  }
}

double FitParameter::ValueAt(double t) const {
  t = std::clamp(t, 0.0, 1.0);
  const double value =
      log ? low * std::pow(high / low, t) : low + (high - low) * t;
  return std::clamp(value, low, high);
}

double FitParameter::CoordinateOf(double value) const {
  const double t = log ? std::log(value / low) / std::log(high / low)
                       : (value - low) / (high - low);
  return std::clamp(t, 0.0, 1.0);
}

std::string FitParameter::Override(double value) const {
  const std::string number = fmt::format("{}", value);
  if (format.empty()) return key + "=" + number;
  std::string text = format;
  for (std::size_t at = text.find("{}"); at != std::string::npos;
       at = text.find("{}", at + number.size())) {
    text.replace(at, 2, number);
  }
  return key + "=" + text;
}

bool IsFitFile(const std::string& path) {
  try {
    const YAML::Node root = LoadYamlDocument(
        ReadTextFile(path, kMaxScenarioFileBytes, "fit file"), path);
    return root.IsMap() && root["fit"] && !root["fit"].IsNull();
  } catch (const std::exception&) {
    return false;
  }
}

Scenario FitScenario(const FitSpec& spec, const std::vector<double>& values,
                     LawRegistry& registry) {
  std::vector<std::string> all = spec.overrides;
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    all.push_back(spec.parameters[i].Override(values[i]));
  }
  return ParseScenario(spec.text, spec.file, registry, all);
}

FitSpec LoadFitSpec(const std::string& path,
                    const std::vector<std::string>& overrides,
                    LawRegistry& registry) {
  FitSpec spec;
  spec.file = path;
  spec.overrides = overrides;
  spec.text = ReadTextFile(path, kMaxScenarioFileBytes, "fit file");
  const Scenario base = ParseScenario(spec.text, path, registry, overrides);
  spec.scenario_trials = base.trials;
  YAML::Node root = LoadYamlDocument(spec.text, path);
  for (const std::string& o : overrides) ApplyOverride(root, o);  // fit.* too
  const SectionReader reader(path);
  const YAML::Node fit = root["fit"];
  if (!fit || fit.IsNull()) {
    reader.Fail(root, "fit", "expected a fit: section (see hbird fit --help)");
  }
  reader.CheckKeys(
      fit, "fit",
      {"parameters", "target", "optimiser", "identifiability_threshold",
       "bootstrap", "allow_underdetermined"});
  const YAML::Node parameters = fit["parameters"];
  if (!parameters || !parameters.IsMap() || parameters.size() == 0) {
    reader.Fail(parameters ? parameters : fit, "fit.parameters",
                "expected a map of scenario keys to {range: [low, high]}");
  }
  if (parameters.size() > kMaxParameters) {
    reader.Fail(parameters, "fit.parameters",
                fmt::format("expected at most {} parameters", kMaxParameters));
  }
  for (auto it = parameters.begin(); it != parameters.end(); ++it) {
    spec.parameters.push_back(
        ReadParameter(reader, it->first.Scalar(), it->second));
  }
  if (!fit["target"]) reader.Fail(fit, "fit.target", "expected a target");
  spec.target = ReadTarget(reader, fit["target"], path);
  if (spec.target.trials.back() > base.trials) {
    reader.Fail(fit["target"], "fit.target",
                fmt::format("the target reaches trial {} but the scenario "
                            "runs {} trials",
                            spec.target.trials.back(), base.trials));
  }
  if (const YAML::Node optimiser = fit["optimiser"]) {
    reader.CheckKeys(
        optimiser, "fit.optimiser",
        {"algorithm", "max_evaluations", "seed", "starts", "tolerance"});
    if (const YAML::Node algorithm = optimiser["algorithm"]) {
      spec.algorithm = algorithm.IsScalar() ? algorithm.Scalar() : "";
      if (spec.algorithm != "bobyqa" && spec.algorithm != "cobyla" &&
          spec.algorithm != "neldermead" && spec.algorithm != "sbplx") {
        reader.Fail(algorithm, "fit.optimiser.algorithm",
                    "expected bobyqa, cobyla, neldermead or sbplx");
      }
    }
    if (const YAML::Node n = optimiser["max_evaluations"]) {
      spec.max_evaluations = reader.Integer(n, "fit.optimiser.max_evaluations",
                                            1, kMaxEvaluations);
    }
    if (const YAML::Node seed = optimiser["seed"]) {
      spec.seed = static_cast<std::uint64_t>(
          reader.Integer(seed, "fit.optimiser.seed", 0, 2147483647));
    }
    if (const YAML::Node starts = optimiser["starts"]) {
      spec.starts =
          reader.Integer(starts, "fit.optimiser.starts", 1, kMaxStarts);
    }
    if (const YAML::Node tolerance = optimiser["tolerance"]) {
      spec.tolerance = reader.Number(tolerance, "fit.optimiser.tolerance");
      if (!(spec.tolerance > 0.0)) {
        reader.Fail(tolerance, "fit.optimiser.tolerance", "expected > 0");
      }
    }
  }
  if (const YAML::Node threshold = fit["identifiability_threshold"]) {
    spec.identifiability_threshold =
        reader.Number(threshold, "fit.identifiability_threshold");
    if (!(spec.identifiability_threshold > 0.0)) {
      reader.Fail(threshold, "fit.identifiability_threshold",
                  "expected a number > 0");
    }
  }
  if (const YAML::Node bootstrap = fit["bootstrap"]) {
    reader.CheckKeys(bootstrap, "fit.bootstrap",
                     {"replicas", "max_evaluations"});
    if (const YAML::Node n = bootstrap["replicas"]) {
      spec.bootstrap_replicas =
          reader.Integer(n, "fit.bootstrap.replicas", 0, kMaxStarts * 10);
    }
    if (const YAML::Node n = bootstrap["max_evaluations"]) {
      spec.bootstrap_max_evaluations = reader.Integer(
          n, "fit.bootstrap.max_evaluations", 1, kMaxEvaluations);
    }
    if (spec.bootstrap_replicas > 0 &&
        spec.target.relative_uncertainty.empty()) {
      reader.Fail(bootstrap, "fit.bootstrap",
                  "the target states no uncertainty to draw replicas from "
                  "(expected fit.target.relative_uncertainty)");
    }
  }
  if (const YAML::Node allow = fit["allow_underdetermined"]) {
    const std::optional<bool> flag = ParseBool(allow);
    if (!flag) {
      reader.Fail(allow, "fit.allow_underdetermined", "expected true or false");
    }
    spec.allow_underdetermined = *flag;
  }
  // Every range end must make a valid scenario (a wrong key or format fails
  // here, naming the parameter, before the first campaign).
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    for (const double t : {0.0, 1.0}) {
      std::vector<double> values;
      for (const FitParameter& p : spec.parameters) values.push_back(p.start);
      values[i] = spec.parameters[i].ValueAt(t);
      try {
        FitScenario(spec, values, registry);
      } catch (const ScenarioError& error) {
        reader.Fail(
            parameters[spec.parameters[i].key],
            "fit.parameters." + spec.parameters[i].key,
            fmt::format("{} gives a bad scenario: {}",
                        spec.parameters[i].Override(values[i]), error.what()));
      }
    }
  }
  return spec;
}

}  // namespace hbird
