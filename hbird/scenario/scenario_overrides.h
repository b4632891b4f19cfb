// `--set key.path=value` overrides, applied to a parsed YAML document
// before it is read, so they pass through the same validation as the file.
#ifndef HBIRD_SCENARIO_SCENARIO_OVERRIDES_H_
#define HBIRD_SCENARIO_SCENARIO_OVERRIDES_H_

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "hbird/laws/law_registry.h"

namespace hbird {

// The key path of an assignment ("a.b = 1" -> "a.b", "d[0].x=1" ->
// "d[0].x"). Throws ScenarioError ("--set A: expected key.path=value, ...")
// if it has no '=', an empty key name or a malformed index.
std::string OverridePath(const std::string& assignment);

// Applies one "dotted.key.path=value" assignment to a parsed document. The
// value is parsed as YAML (so "[1, 2, 3]" is a list); missing intermediate
// maps are created. A component may address list items by index, at any
// depth: "disturbances[0].force_n=[1, 0, 0]", "reference.roll[1].type=sine";
// the item must exist (an index past the end is an error naming the list's
// length). Key names are not checked here: validation catches
// unknown keys and names the override. Throws ScenarioError ("--set A: ...")
// if the assignment is malformed or a path component is not a map.
void ApplyOverride(YAML::Node& root, const std::string& assignment);

// Applies `assignments` in order and returns notes for the user. When one
// of them gives the law a new name (law.name, compared after resolving
// aliases through `registry`), the document's law.settings - the old
// law's - are removed first, with a note naming them, so that the new law
// starts from its defaults and law.settings.* assignments (in any order)
// still apply. Throws like ApplyOverride.
std::vector<std::string> ApplyOverrides(
    YAML::Node& root, const std::vector<std::string>& assignments,
    const LawRegistry& registry);

}  // namespace hbird

#endif  // HBIRD_SCENARIO_SCENARIO_OVERRIDES_H_
