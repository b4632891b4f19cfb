#include "hbird/scenario/scenario_events.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <map>
#include <string>

#include "hbird/scenario/scenario_emitter.h"
#include "hbird/scenario/scenario_error.h"
#include "hbird/scenario/scenario_overrides.h"
#include "hbird/scenario/scenario_reader.h"

namespace hbird {

std::vector<int> ActiveEvents(const Scenario& scenario, int trial) {
  std::vector<int> active;
  for (std::size_t i = 0; i < scenario.events.size(); ++i) {
    if (scenario.events[i].Covers(trial)) active.push_back(static_cast<int>(i));
  }
  return active;
}

std::vector<int> FollowedEvents(const Scenario& scenario,
                                const std::vector<int>& active) {
  std::vector<int> followed;
  for (int i : active) {
    if (scenario.events[i].model == EventModel::kFollows) followed.push_back(i);
  }
  return followed;
}

bool ResetsLawAt(const Scenario& scenario, int trial) {
  for (const EventSettings& event : scenario.events) {
    if (event.reset_law && event.from_trial == trial) return true;
  }
  return false;
}

Scenario ApplyEvents(const Scenario& base, const std::vector<int>& events,
                     const LawRegistry& registry) {
  Scenario without_events = base;
  without_events.events.clear();
  if (events.empty()) return without_events;
  YAML::Node root = YAML::Load(EmitResolved(without_events));
  std::vector<OverrideOrigin> origins;
  for (int i : events) {
    const EventSettings& event = base.events[i];
    for (const EventAssignment& set : event.set) {
      const std::string label = fmt::format(
          "{}: events[{}] '{}': set {}", set.location, i, event.name, set.key);
      const std::string assignment = set.key + "=" + set.value_yaml;
      try {
        ApplyOverride(root, assignment);
      } catch (const ScenarioError& error) {
        // "--set A: why" -> "LABEL: why"
        const std::string what = error.what();
        const std::string prefix = "--set " + assignment + ": ";
        throw ScenarioError(
            label + ": " +
            (what.starts_with(prefix) ? what.substr(prefix.size()) : what));
      }
      origins.push_back({set.key, assignment, label});
    }
  }
  const std::vector<OverrideOrigin> assigned = origins;
  Scenario applied =
      ReadScenario(ErrorContext(base.source_file, std::move(origins)), root,
                   base.source_file, registry, /*plugin_loader=*/nullptr);
  applied.source_file = base.source_file;
  // Read from the emitted text: its lines are not the file's. A key keeps
  // its place in the file unless an event sets it.
  std::map<std::string, std::string> where = base.notes.where;
  for (const auto& [path, location] : applied.notes.where) {
    for (const OverrideOrigin& origin : assigned) {
      if (IsUnder(path, origin.path)) where[path] = location;
    }
  }
  applied.notes.where = std::move(where);
  return applied;
}

void CheckEvents(const Scenario& scenario, const LawRegistry& registry) {
  std::vector<int> previous;
  for (int trial = 1; trial <= scenario.trials; ++trial) {
    std::vector<int> active = ActiveEvents(scenario, trial);
    if (trial > 1 && active == previous) continue;
    ApplyEvents(scenario, active, registry);
    ApplyEvents(scenario, FollowedEvents(scenario, active), registry);
    previous = std::move(active);
  }
}

}  // namespace hbird
