#include "hbird/sweep/sweep_spec.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>

#include "hbird/base/sha256.h"
#include "hbird/base/splitmix64.h"
#include "hbird/base/text_file.h"
#include "hbird/scenario/scenario_file.h"
#include "hbird/scenario/section_reader.h"
#include "hbird/scenario/yaml_document.h"
#include "hbird/scenario/yaml_scalars.h"

namespace hbird {
namespace {

constexpr int kMaxCases = 1000000;

std::string FlowYaml(const YAML::Node& node) {
  YAML::Emitter out;
  out.SetMapFormat(YAML::Flow);
  out.SetSeqFormat(YAML::Flow);
  out << node;
  return out.c_str();
}

// Shortest text reading back as `value`, after rounding to 12 significant
// digits so that generated grids print as 0.5, not 0.49999999999999994.
double Tidy(double value) { return std::stod(fmt::format("{:.12g}", value)); }

// One value of a swept key: override text, label and number.
struct AxisValue {
  std::string text;
  std::string label;
  std::optional<double> number;
};

AxisValue FromNumber(double value, const std::string& format) {
  const std::string number = fmt::format("{}", value);
  std::string text = format.empty() ? number : format;
  for (std::size_t at = text.find("{}");
       !format.empty() && at != std::string::npos;
       at = text.find("{}", at + number.size())) {
    text.replace(at, 2, number);
  }
  return {text, number, value};
}

// {value: YAML, label: TEXT, number: X}: a value that is not a number (a
// whole feedback map, say) shown and plotted as `label` at `number`.
bool IsLabelledValue(const YAML::Node& node) {
  if (!node.IsMap() || !node["value"] || !node["label"]) return false;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (key != "value" && key != "label" && key != "number") return false;
  }
  return true;
}

AxisValue FromNode(const YAML::Node& node) {
  if (IsLabelledValue(node)) {
    const YAML::Node label = node["label"];
    AxisValue value{FlowYaml(node["value"]),
                    label.IsScalar() ? label.Scalar() : FlowYaml(label),
                    std::nullopt};
    if (node["number"]) value.number = ParseDouble(node["number"]);
    return value;
  }
  AxisValue value{FlowYaml(node), "", std::nullopt};
  if (node.IsScalar()) {
    value.label = node.Scalar();
    value.number = ParseDouble(node);
  } else if (node.IsMap() && node["name"] && node["name"].IsScalar()) {
    value.label = node["name"].Scalar();  // e.g. a whole `law` map
  } else {
    value.label = value.text;
  }
  return value;
}

std::string FormatOf(const SectionReader& reader, const YAML::Node& map,
                     const std::string& path) {
  const YAML::Node format = map["format"];
  if (!format) return "";
  if (!format.IsScalar() || format.Scalar().find("{}") == std::string::npos) {
    reader.Fail(format, path + ".format",
                "expected a string containing {} (where the number goes)");
  }
  return format.Scalar();
}

std::vector<AxisValue> GridAxis(const SectionReader& reader,
                                const YAML::Node& node,
                                const std::string& path) {
  std::vector<AxisValue> values;
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      const YAML::Node element = node[i];
      if (IsLabelledValue(element) && element["number"]) {
        reader.Number(element["number"], fmt::format("{}[{}].number", path, i));
      }
      values.push_back(FromNode(element));
    }
  } else if (node.IsMap()) {
    reader.CheckKeys(node, path, {"linspace", "logspace", "format"});
    const bool log = static_cast<bool>(node["logspace"]);
    const YAML::Node range = log ? node["logspace"] : node["linspace"];
    if (!range || (node["logspace"] && node["linspace"])) {
      reader.Fail(node, path,
                  "expected one of linspace or logspace: [lo, hi, n]");
    }
    const std::string sub = path + (log ? ".logspace" : ".linspace");
    const std::vector<double> lhn = reader.Numbers(range, sub, 3);
    const double count = lhn[2];
    if (count < 1 || count != std::floor(count) || count > kMaxCases) {
      reader.Fail(range[2], sub + "[2]",
                  "expected a whole number of points >= 1");
    }
    if (log && (lhn[0] <= 0 || lhn[1] <= 0)) {
      reader.Fail(range, sub, "expected lo and hi > 0 for a log-spaced axis");
    }
    const std::string format = FormatOf(reader, node, path);
    const int n = static_cast<int>(count);
    for (int i = 0; i < n; ++i) {
      const double t = n == 1 ? 0.0 : static_cast<double>(i) / (n - 1);
      const double v = log ? lhn[0] * std::pow(lhn[1] / lhn[0], t)
                           : lhn[0] + (lhn[1] - lhn[0]) * t;
      values.push_back(FromNumber(Tidy(v), format));
    }
  } else {
    reader.Fail(
        node, path,
        "expected a list of values or {linspace|logspace: [lo, hi, n]}");
  }
  if (values.empty()) reader.Fail(node, path, "expected at least one value");
  return values;
}

// A Monte-Carlo draw rule, checked once, applied per case.
using Draw = std::function<AxisValue(SplitMix64&)>;

Draw ParseDraw(const SectionReader& reader, const YAML::Node& node,
               const std::string& path) {
  if (!node.IsMap()) {
    reader.Fail(node, path,
                "expected {uniform|log_uniform|normal|uniform_int: [a, b]} or "
                "{choice: [...]}");
  }
  reader.CheckKeys(
      node, path,
      {"uniform", "log_uniform", "normal", "uniform_int", "choice", "format"});
  const std::string format = FormatOf(reader, node, path);
  int kinds = 0;
  Draw draw;
  if (node["uniform"]) {
    ++kinds;
    const auto ab = reader.Numbers(node["uniform"], path + ".uniform", 2);
    draw = [ab, format](SplitMix64& g) {
      return FromNumber(Tidy(ab[0] + (ab[1] - ab[0]) * g.Uniform()), format);
    };
  }
  if (node["log_uniform"]) {
    ++kinds;
    const auto ab =
        reader.Numbers(node["log_uniform"], path + ".log_uniform", 2);
    if (ab[0] <= 0 || ab[1] <= 0) {
      reader.Fail(node["log_uniform"], path + ".log_uniform",
                  "expected bounds > 0");
    }
    draw = [ab, format](SplitMix64& g) {
      return FromNumber(Tidy(ab[0] * std::pow(ab[1] / ab[0], g.Uniform())),
                        format);
    };
  }
  if (node["normal"]) {
    ++kinds;
    const auto ms = reader.Numbers(node["normal"], path + ".normal", 2);
    if (ms[1] < 0)
      reader.Fail(node["normal"], path + ".normal", "expected sd >= 0");
    draw = [ms, format](SplitMix64& g) {
      // Box-Muller; 1 - U is in (0, 1], so the log is finite.
      const double u1 = 1.0 - g.Uniform(), u2 = g.Uniform();
      const double z = std::sqrt(-2.0 * std::log(u1)) * std::cos(2 * M_PI * u2);
      return FromNumber(Tidy(ms[0] + ms[1] * z), format);
    };
  }
  if (node["uniform_int"]) {
    ++kinds;
    const auto ab =
        reader.Numbers(node["uniform_int"], path + ".uniform_int", 2);
    if (ab[0] != std::floor(ab[0]) || ab[1] != std::floor(ab[1]) ||
        ab[1] < ab[0]) {
      reader.Fail(node["uniform_int"], path + ".uniform_int",
                  "expected whole numbers lo <= hi");
    }
    draw = [ab, format](SplitMix64& g) {
      const auto span = static_cast<std::uint64_t>(ab[1] - ab[0]) + 1;
      return FromNumber(ab[0] + static_cast<double>(g.Next() % span), format);
    };
  }
  if (node["choice"]) {
    ++kinds;
    const YAML::Node list = node["choice"];
    if (!list.IsSequence() || list.size() == 0) {
      reader.Fail(list, path + ".choice", "expected a non-empty list");
    }
    std::vector<AxisValue> options;
    for (const YAML::Node& element : list) options.push_back(FromNode(element));
    draw = [options](SplitMix64& g) {
      return options[g.Next() % options.size()];
    };
  }
  if (kinds != 1) {
    reader.Fail(node, path,
                "expected exactly one of uniform, log_uniform, normal, "
                "uniform_int, choice");
  }
  return draw;
}

std::string ReadText(const std::string& path) {
  try {
    return ReadTextFile(path, kMaxScenarioFileBytes, "sweep file");
  } catch (const TextFileError& error) {
    throw ScenarioError(error.what());
  }
}

}  // namespace

bool IsSweepFile(const std::string& path) {
  try {
    const YAML::Node root = LoadYamlDocument(
        ReadTextFile(path, kMaxScenarioFileBytes, "sweep file"), path);
    return root.IsMap() && root["sweep"] && !root["sweep"].IsNull();
  } catch (const std::exception&) {
    return false;
  }
}

Scenario CaseScenario(const SweepSpec& spec, const SweepCase& sweep_case,
                      const std::vector<std::string>& overrides,
                      LawRegistry& registry) {
  std::vector<std::string> all = overrides;
  all.insert(all.end(), sweep_case.overrides.begin(),
             sweep_case.overrides.end());
  // The case's own values are no --set of the user's: their messages name
  // the sweep file, the case and the value.
  std::vector<std::string> labels(overrides.size());
  for (const std::string& assignment : sweep_case.overrides) {
    labels.push_back(fmt::format("{}: sweep case {}: {}", spec.file,
                                 sweep_case.index, assignment));
  }
  try {
    return ParseScenario(spec.text, spec.file, registry, all, labels);
  } catch (const ScenarioError& error) {
    const std::string what = error.what();
    if (what.starts_with(spec.file + ": sweep case ")) throw;
    if (what.starts_with(spec.file + ":")) {  // located in the file
      throw ScenarioError(
          fmt::format("{} (sweep case {})", what, sweep_case.index));
    }
    throw ScenarioError(fmt::format("{}: sweep case {}: {}", spec.file,
                                    sweep_case.index, what));
  }
}

SweepSpec LoadSweepSpec(const std::string& path,
                        const std::vector<std::string>& overrides,
                        LawRegistry& registry) {
  SweepSpec spec;
  spec.file = path;
  spec.text = ReadText(path);
  const Scenario base =
      ParseScenario(spec.text, path, registry, overrides);  // validates
  spec.name = base.name;
  spec.notes = base.notes.lines;
  std::string identity = spec.text;
  for (const std::string& o : overrides) identity += "\n--set " + o;
  spec.id = Sha256Hex(identity);

  const SectionReader reader(path);
  YAML::Node root = LoadYamlDocument(spec.text, path);
  for (const std::string& o : overrides) ApplyOverride(root, o);  // sweep.* too
  const YAML::Node sweep = root["sweep"];
  if (!sweep || !sweep.IsMap()) {
    reader.Fail(root, "sweep",
                "expected a sweep section (a map with grid or monte_carlo)");
  }
  reader.CheckKeys(sweep, "sweep", {"grid", "monte_carlo", "prediction"});
  const YAML::Node prediction = sweep["prediction"];
  if (prediction && !prediction.IsNull()) {
    reader.CheckKeys(prediction, "sweep.prediction", {"max_dense_size"});
    if (prediction["max_dense_size"]) {
      spec.max_dense_size =
          reader.Integer(prediction["max_dense_size"],
                         "sweep.prediction.max_dense_size", 1, 100000);
    }
  }
  // A null section (e.g. --set sweep.grid=) counts as absent.
  const auto given = [&sweep](const char* key) {
    return sweep[key] && !sweep[key].IsNull();
  };
  if (given("grid") == given("monte_carlo")) {
    reader.Fail(sweep, "sweep", "expected exactly one of grid or monte_carlo");
  }

  if (given("grid")) {
    const YAML::Node grid = sweep["grid"];
    spec.mode = SweepSpec::Mode::kGrid;
    if (!grid.IsMap() || grid.size() == 0) {
      reader.Fail(grid, "sweep.grid", "expected a map of key.path: values");
    }
    std::vector<std::vector<AxisValue>> axes;
    std::size_t total = 1;
    for (auto it = grid.begin(); it != grid.end(); ++it) {
      const std::string key = it->first.Scalar();
      spec.keys.push_back(key);
      axes.push_back(GridAxis(reader, it->second, "sweep.grid." + key));
      total *= axes.back().size();
      if (total > kMaxCases) {
        reader.Fail(it->first, "sweep.grid",
                    fmt::format("more than {} cases", kMaxCases));
      }
    }
    for (std::size_t index = 0; index < total; ++index) {
      SweepCase c;
      c.index = static_cast<int>(index);
      std::size_t rest = index;
      std::vector<const AxisValue*> picked(axes.size());
      for (std::size_t a = axes.size(); a-- > 0;) {  // last axis fastest
        picked[a] = &axes[a][rest % axes[a].size()];
        rest /= axes[a].size();
      }
      for (std::size_t a = 0; a < axes.size(); ++a) {
        c.overrides.push_back(spec.keys[a] + "=" + picked[a]->text);
        c.parameters.push_back(
            {spec.keys[a], picked[a]->label, picked[a]->number});
      }
      spec.cases.push_back(std::move(c));
    }
  } else {
    spec.mode = SweepSpec::Mode::kMonteCarlo;
    const YAML::Node mc = sweep["monte_carlo"];
    reader.CheckKeys(mc, "sweep.monte_carlo", {"cases", "seed", "parameters"});
    if (!mc["cases"]) reader.Fail(mc, "sweep.monte_carlo.cases", "missing");
    const int count =
        reader.Integer(mc["cases"], "sweep.monte_carlo.cases", 1, kMaxCases);
    std::uint64_t seed = 0;
    if (mc["seed"]) {
      const auto value = ParseInteger<std::uint64_t>(mc["seed"]);
      if (!value) {
        reader.Fail(mc["seed"], "sweep.monte_carlo.seed",
                    "expected an integer >= 0");
      }
      seed = *value;
    }
    const YAML::Node parameters = mc["parameters"];
    if (!parameters || !parameters.IsMap() || parameters.size() == 0) {
      reader.Fail(mc, "sweep.monte_carlo.parameters",
                  "expected a map of key.path: draw");
    }
    std::vector<Draw> draws;
    for (auto it = parameters.begin(); it != parameters.end(); ++it) {
      spec.keys.push_back(it->first.Scalar());
      draws.push_back(
          ParseDraw(reader, it->second,
                    "sweep.monte_carlo.parameters." + spec.keys.back()));
    }
    for (int index = 0; index < count; ++index) {
      SweepCase c;
      c.index = index;
      // Each case its own stream: (seed, index) alone decide its draws.
      SplitMix64 stream(seed ^ (0xd1b54a32d192ed03ULL * (index + 1ULL)));
      for (std::size_t a = 0; a < draws.size(); ++a) {
        const AxisValue v = draws[a](stream);
        c.overrides.push_back(spec.keys[a] + "=" + v.text);
        c.parameters.push_back({spec.keys[a], v.label, v.number});
      }
      c.overrides.push_back(fmt::format("seed={}", stream.Next()));
      spec.cases.push_back(std::move(c));
    }
  }
  // Every case must be a valid scenario before anything runs.
  for (const SweepCase& c : spec.cases) {
    CaseScenario(spec, c, overrides, registry);
  }
  return spec;
}

}  // namespace hbird
