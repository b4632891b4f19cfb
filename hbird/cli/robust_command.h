// `hbird robust FILE [--set K=V] [--json FILE] [--csv FILE]`: the part of
// the scenario's uncertainty set where its law is certified to converge
// monotonically (trial/robust_region.h, docs/robustness.md), as a table on
// stdout and, if asked, as JSON and CSV files.
#ifndef HBIRD_CLI_ROBUST_COMMAND_H_
#define HBIRD_CLI_ROBUST_COMMAND_H_

#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hbird/laws/law_registry.h"
#include "hbird/trial/robust_region.h"

namespace hbird {

class CommandSet;  // command_set.h

struct RobustOptions {
  std::string scenario_file;
  std::vector<std::string> overrides;  // --set, in order
  std::string json_file;               // empty: none written
  std::string csv_file;
};

// The region as JSON: criterion, law, grid, each point's norm and verdict.
nlohmann::json RobustRegionJson(const RobustRegion& region);
// One row per grid point: the axes' values, norm_2, certified, and the
// frequency condition's worst value and margin (gradient laws).
std::string RobustRegionCsv(const RobustRegion& region);
// A few lines: what is certified where (validate prints them too).
std::vector<std::string> RobustSummaryLines(const RobustRegion& region);

// Bad input (a scenario without `uncertainty:`, a sweep file's sweep is not
// read, too large a lifted size) is one line and kExitBadInput.
int RobustCommand(const RobustOptions& options, LawRegistry& registry,
                  std::ostream& out, std::ostream& err);

// `hbird robust` (command_set.h).
void AddRobustCommand(CommandSet& commands);

}  // namespace hbird

#endif  // HBIRD_CLI_ROBUST_COMMAND_H_
