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
                       const std::vector<std::string>& overrides) {
  YAML::Node root = LoadYamlDocument(yaml_text, source_name);
  if (!root.IsMap()) {
    const YAML::Mark mark = root.Mark();
    throw ScenarioError(fmt::format(
        "{}:{}:{}: expected a map of scenario settings, got {}", source_name,
        mark.is_null() ? 1 : mark.line + 1,
        mark.is_null() ? 1 : mark.column + 1,
        root.IsNull() ? std::string("an empty document") : Describe(root)));
  }
  const std::vector<std::string> notes =
      ApplyOverrides(root, overrides, registry);
  std::vector<OverrideOrigin> origins;
  for (const std::string& assignment : overrides) {
    origins.push_back({OverridePath(assignment), assignment});
  }
  Scenario scenario =
      ReadScenario(ErrorContext(source_name, std::move(origins)), root,
                   source_name, registry, &registry);
  scenario.notes.lines.insert(scenario.notes.lines.begin(), notes.begin(),
                              notes.end());
  CheckEvents(scenario, registry);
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
