#include "hbird/scenario/section_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "hbird/scenario/scenario_error.h"
#include "hbird/scenario/yaml_scalars.h"

namespace hbird {

void SectionReader::Fail(const YAML::Node& node, const std::string& path,
                         const std::string& message) const {
  std::string where = file_;
  if (node.IsDefined() && !node.Mark().is_null()) {
    where +=
        fmt::format(":{}:{}", node.Mark().line + 1, node.Mark().column + 1);
  }
  throw ScenarioError(fmt::format("{}: {}: {}", where, path, message));
}

double SectionReader::Number(const YAML::Node& node,
                             const std::string& path) const {
  const std::optional<double> value = ParseDouble(node);
  if (value && std::isfinite(*value)) return *value;
  Fail(node, path, "expected a finite number");
}

std::vector<double> SectionReader::Numbers(const YAML::Node& node,
                                           const std::string& path,
                                           std::size_t count) const {
  if (!node.IsSequence() || node.size() != count) {
    Fail(node, path, fmt::format("expected a list of {} numbers", count));
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < count; ++i) {
    out.push_back(Number(node[i], fmt::format("{}[{}]", path, i)));
  }
  return out;
}

int SectionReader::Integer(const YAML::Node& node, const std::string& path,
                           long long low, long long high) const {
  const auto value = ParseInteger<long long>(node);
  if (!value || *value < low || *value > high) {
    Fail(node, path, fmt::format("expected an integer in [{}, {}]", low, high));
  }
  return static_cast<int>(*value);
}

void SectionReader::CheckKeys(const YAML::Node& map, const std::string& path,
                              const std::vector<std::string>& keys) const {
  if (!map.IsMap()) Fail(map, path, "expected a map");
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
    std::string known;
    for (const std::string& k : keys) known += (known.empty() ? "" : ", ") + k;
    Fail(it->first, path + "." + key,
         fmt::format("unknown key '{}' (expected one of {})", key, known));
  }
}

}  // namespace hbird
