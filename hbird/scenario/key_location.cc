#include "hbird/scenario/key_location.h"

#include <fmt/format.h>

#include "hbird/scenario/scenario_error.h"

namespace hbird {

std::string KeyMessage(const Scenario& scenario, const std::string& path,
                       const std::string& message) {
  const auto& where = scenario.notes.where;
  auto found = where.find(path);
  if (found == where.end()) {
    const std::size_t bracket = path.rfind('[');
    if (bracket != std::string::npos)
      found = where.find(path.substr(0, bracket));
  }
  if (found != where.end()) {
    return fmt::format("{}: {}: {}", found->second, path, message);
  }
  return fmt::format("{}: {}: {} (the key is not set: its default)",
                     scenario.source_file, path, message);
}

void FailAtKey(const Scenario& scenario, const std::string& path,
               const std::string& message) {
  throw ScenarioError(KeyMessage(scenario, path, message));
}

}  // namespace hbird
