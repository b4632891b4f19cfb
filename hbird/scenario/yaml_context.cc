#include "hbird/scenario/yaml_context.h"

#include <fmt/format.h>

#include <algorithm>

#include "hbird/laws/law_config.h"
#include "hbird/scenario/scenario_error.h"
#include "hbird/scenario/yaml_scalars.h"

namespace hbird {

bool IsUnder(const std::string& path, const std::string& prefix) {
  if (path.size() < prefix.size() || path.compare(0, prefix.size(), prefix)) {
    return false;
  }
  return path.size() == prefix.size() || path[prefix.size()] == '.' ||
         path[prefix.size()] == '[';
}

std::string JoinPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

const OverrideOrigin* ErrorContext::OriginOf(const std::string& path,
                                             const YAML::Node& node) const {
  for (auto it = overrides_.rbegin(); it != overrides_.rend(); ++it) {
    if (IsUnder(path, it->path)) return &*it;
  }
  // Maps an override created on its way down have no position either.
  if (node.Mark().is_null()) {
    for (auto it = overrides_.rbegin(); it != overrides_.rend(); ++it) {
      if (IsUnder(it->path, path)) return &*it;
    }
  }
  return nullptr;
}

std::string ErrorContext::Locate(const YAML::Node& node,
                                 const std::string& path,
                                 const YAML::Node& fallback,
                                 bool with_path) const {
  if (const OverrideOrigin* origin = OriginOf(path, node)) {
    const std::string where =
        (path == origin->path || path.empty() || !with_path) ? "" : ": " + path;
    const std::string who =
        origin->label.empty() ? "--set " + origin->assignment : origin->label;
    return who + where;
  }
  std::string location = source_;
  YAML::Mark mark = node.Mark();
  if (mark.is_null()) mark = fallback.Mark();
  if (!mark.is_null()) {
    location += fmt::format(":{}:{}", mark.line + 1, mark.column + 1);
  }
  return path.empty() || !with_path ? location : location + ": " + path;
}

void ErrorContext::Fail(const YAML::Node& node, const std::string& path,
                        const std::string& message,
                        const YAML::Node& fallback) const {
  throw ScenarioError(
      fmt::format("{}: {}", Locate(node, path, fallback), message));
}

MapView::MapView(const ErrorContext& context, const NodeRef& ref,
                 std::vector<std::string> keys)
    : ref_(ref), keys_(std::move(keys)) {
  if (!ref.present || ref.node.IsNull()) return;  // all defaults
  if (!ref.node.IsMap()) {
    context.Fail(ref, "expected a map, got " + Describe(ref.node));
  }
  for (auto it = ref.node.begin(); it != ref.node.end(); ++it) {
    const YAML::Node key = it->first;
    if (!key.IsScalar()) {
      context.Fail(key, ref.path, "expected a key name, got " + Describe(key));
    }
    const std::string name = key.Scalar();
    const std::string path = JoinPath(ref.path, name);
    if (std::find(keys_.begin(), keys_.end(), name) == keys_.end()) {
      context.Fail(key, path,
                   fmt::format("unknown key '{}' (did you mean '{}'?)",
                               OneLine(name), NearestKey(name, keys_)));
    }
    if (const auto seen = entries_.find(name); seen != entries_.end()) {
      context.Fail(key, path,
                   fmt::format("duplicate key '{}' (first on line {})", name,
                               seen->second.key.Mark().line + 1));
    }
    entries_[name] = NodeRef{true, it->second, key, path};
  }
}

NodeRef MapView::Get(const std::string& key) const {
  if (const auto it = entries_.find(key); it != entries_.end()) {
    return it->second;
  }
  return NodeRef{false, YAML::Node(), ref_.present ? ref_.node : ref_.key,
                 JoinPath(ref_.path, key)};
}

}  // namespace hbird
