// Every YAML text hbird reads (scenario, sweep and fit files, a run
// directory's scenario.yaml, --set values) is loaded here: one document,
// and aliases bounded. yaml-cpp shares an aliased node instead of copying
// it, so loading is cheap, but anything that walks the tree (the reader,
// the emitter, an error message describing a value) visits each alias's
// whole subtree again: nine anchors of nine aliases each, under 1 KB, are
// 9^9 nodes ("billion laughs"). The expanded size is counted from the
// parser's events, before any node is built, and refused above a bound.
#ifndef HBIRD_SCENARIO_YAML_DOCUMENT_H_
#define HBIRD_SCENARIO_YAML_DOCUMENT_H_

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>

namespace hbird {

// Nodes a document may have with every alias expanded: far above any real
// scenario (the shipped ones have a few hundred), and a tree walked in well
// under a second.
inline constexpr std::uint64_t kMaxYamlExpandedNodes = std::uint64_t{1} << 20;

// The one document of `yaml_text` (a null node if it is empty). Throws
// ScenarioError, one line starting with `source_name`: more than one
// document, a YAML syntax error, or more than kMaxYamlExpandedNodes nodes
// once aliases are expanded.
YAML::Node LoadYamlDocument(const std::string& yaml_text,
                            const std::string& source_name);

}  // namespace hbird

#endif  // HBIRD_SCENARIO_YAML_DOCUMENT_H_
