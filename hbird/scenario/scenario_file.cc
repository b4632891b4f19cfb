#include "hbird/scenario/scenario_file.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "hbird/base/text_file.h"
#include "hbird/laws/law_registry.h"
#include "hbird/scenario/scenario_events.h"
#include "hbird/scenario/scenario_reader.h"
#include "hbird/scenario/yaml_context.h"
#include "hbird/scenario/yaml_document.h"
#include "hbird/scenario/yaml_scalars.h"

namespace hbird {

Scenario ParseScenario(const std::string& yaml_text,
                       const std::string& source_name, LawRegistry& registry,
                       const std::vector<std::string>& overrides,
                       const std::vector<std::string>& labels) {
  YAML::Node root = LoadYamlDocument(yaml_text, source_name);
  if (!root.IsMap()) {
    const YAML::Mark mark = root.Mark();
    throw ScenarioError(fmt::format(
        "{}:{}:{}: expected a map of scenario settings, got {}", source_name,
        mark.is_null() ? 1 : mark.line + 1,
        mark.is_null() ? 1 : mark.column + 1,
        root.IsNull() ? std::string("an empty document") : Describe(root)));
  }
  const auto label = [&](std::size_t i) {
    return i < labels.size() ? labels[i] : std::string();
  };
  std::vector<std::string> notes;
  try {
    notes = ApplyOverrides(root, overrides, registry);
  } catch (const ScenarioError& error) {
    // "--set A: why" -> "LABEL: why" for an assignment with a label.
    const std::string what = error.what();
    for (std::size_t i = 0; i < overrides.size(); ++i) {
      const std::string prefix = "--set " + overrides[i] + ": ";
      if (!label(i).empty() && what.starts_with(prefix)) {
        throw ScenarioError(label(i) + ": " + what.substr(prefix.size()));
      }
    }
    throw;
  }
  std::vector<OverrideOrigin> origins;
  for (std::size_t i = 0; i < overrides.size(); ++i) {
    origins.push_back({OverridePath(overrides[i]), overrides[i], label(i)});
  }
  Scenario scenario =
      ReadScenario(ErrorContext(source_name, std::move(origins)), root,
                   source_name, registry, &registry);
  scenario.notes.lines.insert(scenario.notes.lines.begin(), notes.begin(),
                              notes.end());
  CheckEvents(scenario, registry);
  // A run writes the resolved scenario beside its results and must be able
  // to read it back: every default listed, strings escaped, it can be
  // several times the file.
  const std::size_t resolved = EmitResolved(scenario).size();
  if (resolved > kMaxScenarioFileBytes) {
    throw ScenarioError(fmt::format(
        "{}: expected a scenario whose resolved form (the scenario.yaml a "
        "run writes) is at most {} bytes, the most hbird reads, got {} bytes "
        "(fewer reference terms, events or shorter texts)",
        source_name, kMaxScenarioFileBytes, resolved));
  }
  return scenario;
}

Scenario LoadScenarioFile(const std::string& path, LawRegistry& registry,
                          const std::vector<std::string>& overrides) {
  std::string text;
  try {
    text = ReadTextFile(path, kMaxScenarioFileBytes, "scenario file");
  } catch (const TextFileError& error) {
    throw ScenarioError(error.what());
  }
  return ParseScenario(text, path, registry, overrides);
}

}  // namespace hbird
