// Where a value in a scenario document came from, and the one-line errors
// that name it: "FILE:LINE:COL: key.path: message", or "--set A: message"
// when a --set override put the value there. MapView checks one YAML map
// against the keys it may have (unknown keys with did-you-mean, duplicates).
#ifndef HBIRD_SCENARIO_YAML_CONTEXT_H_
#define HBIRD_SCENARIO_YAML_CONTEXT_H_

#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <vector>

namespace hbird {

// A value looked up in a map: present or not, with what locates it.
struct NodeRef {
  bool present = false;
  YAML::Node node;  // the value
  YAML::Node key;   // the key, or the enclosing map when the value is absent
  std::string path;
};

// The key path an override assigned, and the assignment as typed. Errors
// in what it assigned start "--set ASSIGNMENT: ", or `label` if given (an
// event's assignment names the event and where it is written).
struct OverrideOrigin {
  std::string path;
  std::string assignment;
  std::string label;
};

// True if `path` is `prefix` or lies inside it ("a.b" and "a[0]" are in "a").
bool IsUnder(const std::string& path, const std::string& prefix);

std::string JoinPath(const std::string& parent, const std::string& key);

class ErrorContext {
 public:
  ErrorContext(std::string source, std::vector<OverrideOrigin> overrides)
      : source_(std::move(source)), overrides_(std::move(overrides)) {}

  // The override that put the value at `path` there (nullptr: the file).
  const OverrideOrigin* OriginOf(const std::string& path,
                                 const YAML::Node& node) const;

  // "FILE:LINE:COL: path" (`fallback`'s position when `node` has none), or
  // "--set ASSIGNMENT[: path]" when an override put the value there: what
  // every message about the value starts with. Without `with_path`, only
  // "FILE:LINE:COL" or "--set ASSIGNMENT".
  std::string Locate(const YAML::Node& node, const std::string& path,
                     const YAML::Node& fallback = YAML::Node(),
                     bool with_path = true) const;

  // Throws ScenarioError located at `node` (or `fallback` when `node` has
  // no position) unless an override is the origin of `path`.
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& path,
                         const std::string& message,
                         const YAML::Node& fallback = YAML::Node()) const;
  [[noreturn]] void Fail(const NodeRef& ref, const std::string& message) const {
    Fail(ref.node, ref.path, message, ref.key);
  }

  bool FromOverride(const NodeRef& ref) const {
    return OriginOf(ref.path, ref.node) != nullptr;
  }

  const std::string& source() const { return source_; }

 private:
  std::string source_;
  std::vector<OverrideOrigin> overrides_;
};

class MapView {
 public:
  // Rejects (throws) a non-map, unknown keys and duplicates. An absent or
  // null `ref` is an empty map: every key takes its default.
  MapView(const ErrorContext& context, const NodeRef& ref,
          std::vector<std::string> keys);

  // `key` in the map, or absent (then located at the map itself).
  NodeRef Get(const std::string& key) const;

  const NodeRef& ref() const { return ref_; }

 private:
  NodeRef ref_;
  std::vector<std::string> keys_;
  std::map<std::string, NodeRef> entries_;
};

}  // namespace hbird

#endif  // HBIRD_SCENARIO_YAML_CONTEXT_H_
