#include "hbird/scenario/scenario_overrides.h"

#include <fmt/format.h>

#include <string_view>
#include <vector>

#include "hbird/scenario/scenario.h"
#include "hbird/scenario/scenario_error.h"
#include "hbird/scenario/yaml_context.h"
#include "hbird/scenario/yaml_document.h"
#include "hbird/scenario/yaml_scalars.h"

namespace hbird {
namespace {

// One dotted component: a key and the list indices after it
// ("disturbances[0]" -> disturbances, {0}).
struct PathStep {
  std::string key;
  std::vector<std::size_t> indices;
};

std::vector<std::string> SplitKeyPath(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

std::string Trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return "";
  const auto last = text.find_last_not_of(" \t");
  return std::string(text.substr(first, last - first + 1));
}

// Throws ScenarioError naming the assignment for an empty key or a
// malformed index.
PathStep ParseStep(const std::string& part, const std::string& assignment) {
  const auto fail = [&](const std::string& problem) {
    throw ScenarioError(fmt::format(
        "--set {}: expected key.path=value (list items as name[0]), got {}",
        assignment, problem));
  };
  PathStep step;
  const std::size_t bracket = part.find('[');
  step.key = part.substr(0, bracket);
  if (step.key.empty()) fail("an empty key name");
  for (std::size_t at = bracket; at != std::string::npos;) {
    const std::size_t close = part.find(']', at);
    const std::string digits =
        close == std::string::npos ? "" : part.substr(at + 1, close - at - 1);
    if (digits.empty() || digits.size() > 9 ||
        digits.find_first_not_of("0123456789") != std::string::npos) {
      fail(fmt::format("'{}' (an index is a whole number in [])", part));
    }
    step.indices.push_back(std::stoul(digits));
    at = close + 1;
    if (at == part.size()) break;
    if (part[at] != '[') fail(fmt::format("'{}' after ']'", part.substr(at)));
  }
  return step;
}

std::vector<PathStep> ParseSteps(const std::string& assignment) {
  const std::size_t equals = assignment.find('=');
  if (equals == std::string::npos) {
    throw ScenarioError(fmt::format(
        "--set {}: expected key.path=value, got no '='", assignment));
  }
  const std::string key = Trim(std::string_view(assignment).substr(0, equals));
  std::vector<PathStep> steps;
  for (const std::string& part : SplitKeyPath(key)) {
    steps.push_back(ParseStep(part, assignment));
  }
  return steps;
}

}  // namespace

std::string OverridePath(const std::string& assignment) {
  ParseSteps(assignment);  // throws on a malformed path
  return Trim(std::string_view(assignment).substr(0, assignment.find('=')));
}

void ApplyOverride(YAML::Node& root, const std::string& assignment) {
  const std::vector<PathStep> steps = ParseSteps(assignment);
  const std::string value_text =
      Trim(std::string_view(assignment).substr(assignment.find('=') + 1));
  YAML::Node value;
  try {
    value = YAML::Load(value_text);
  } catch (const YAML::Exception& error) {
    throw ScenarioError(fmt::format("--set {}: YAML syntax error in value: {}",
                                    assignment, error.msg));
  }
  value = LoadYamlDocument(value_text, "--set " + assignment);  // aliases
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  // reset() rebinds `node` while walking; `=` would overwrite the tree.
  YAML::Node node;
  node.reset(root);
  std::string path;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const PathStep& step = steps[i];
    const bool last = i + 1 == steps.size();
    if (!node.IsMap()) {
      throw ScenarioError(fmt::format(
          "--set {}: {}expected a map to set '{}' in, got {}", assignment,
          path.empty() ? "" : path + ": ", step.key, Describe(node)));
    }
    if (last && step.indices.empty()) {
      node[step.key] = value;
      break;
    }
    YAML::Node child = node[step.key];
    path = JoinPath(path, step.key);
    if (step.indices.empty()) {
      if (!child.IsDefined() || child.IsNull()) {
        child = YAML::Node(YAML::NodeType::Map);
      }
      node.reset(child);
      continue;
    }
    // List items exist already: an index addresses one, it never appends.
    for (std::size_t j = 0; j < step.indices.size(); ++j) {
      const std::size_t index = step.indices[j];
      if (!child.IsSequence()) {
        throw ScenarioError(fmt::format(
            "--set {}: {}: expected a list to take item [{}] of, got {}",
            assignment, path, index,
            child.IsDefined() ? Describe(child) : std::string("nothing")));
      }
      if (index >= child.size()) {
        throw ScenarioError(fmt::format(
            "--set {}: {}: index {} is past the end (the list has {} "
            "item{}{})",
            assignment, path, index, child.size(), child.size() == 1 ? "" : "s",
            child.size() == 0
                ? ""
                : fmt::format(", [0] to [{}]", child.size() - 1)));
      }
      path += fmt::format("[{}]", index);
      if (last && j + 1 == step.indices.size()) {
        child[index] = value;
        return;
      }
      YAML::Node item = child[index];
      child.reset(item);
    }
    node.reset(child);
  }
}

std::vector<std::string> ApplyOverrides(
    YAML::Node& root, const std::vector<std::string>& assignments,
    const LawRegistry& registry) {
  std::vector<std::string> notes;
  const auto canonical = [&registry](const std::string& name) {
    const LawInfo* info = registry.Find(name);
    return info != nullptr ? info->name : name;
  };
  YAML::Node law = root.IsMap() ? root["law"] : YAML::Node();
  std::string old_name = LawSettings{}.name;
  if (law.IsMap() && law["name"] && law["name"].IsScalar()) {
    old_name = law["name"].Scalar();
  }
  for (const std::string& assignment : assignments) {
    if (OverridePath(assignment) != "law.name") continue;
    YAML::Node value;
    try {
      value = YAML::Load(
          Trim(std::string_view(assignment).substr(assignment.find('=') + 1)));
    } catch (const YAML::Exception&) {
      break;  // ApplyOverride reports it
    }
    if (!value.IsScalar() || canonical(value.Scalar()) == canonical(old_name)) {
      continue;
    }
    if (law.IsMap() && law["settings"] && law["settings"].IsMap() &&
        law["settings"].size() > 0) {
      std::string keys;
      for (auto it = law["settings"].begin(); it != law["settings"].end();
           ++it) {
        keys += (keys.empty() ? "" : ", ") + it->first.Scalar();
      }
      law.remove("settings");
      notes.push_back(fmt::format(
          "--set {}: the scenario's law.settings ({}) belong to {} and are "
          "dropped; {} starts from its defaults",
          assignment, keys, old_name, value.Scalar()));
    }
    break;
  }
  for (const std::string& assignment : assignments) {
    ApplyOverride(root, assignment);
  }
  return notes;
}

}  // namespace hbird
