// Reading scenario YAML files into a validated Scenario, with `--set`
// overrides. The keys, their rules and the resolved YAML all come from one
// table per settings struct (scenario_schema.h); this is the entry point.
//
// Every error is one line, "FILE:LINE:COL: KEY.PATH: what was expected, got
// what" (1-based), or "--set ASSIGNMENT: ..." when an override caused it.
#ifndef HBIRD_SCENARIO_SCENARIO_FILE_H_
#define HBIRD_SCENARIO_SCENARIO_FILE_H_

#include <string>
#include <vector>

#include "hbird/laws/law_registry.h"
#include "hbird/scenario/scenario.h"
#include "hbird/scenario/scenario_emitter.h"
#include "hbird/scenario/scenario_error.h"
#include "hbird/scenario/scenario_overrides.h"

namespace hbird {

// Reads `path`, applies `overrides` ("key.path=value", in order; later ones
// win) and validates everything, including the law and its settings against
// `registry`. The plugins the scenario lists (`plugins:`, paths relative to
// the scenario file) are loaded into `registry` first; Scenario::plugins
// then names every plugin the registry holds. plant.model_file is resolved
// relative to the scenario's directory and made absolute; it must exist.
Scenario LoadScenarioFile(const std::string& path, LawRegistry& registry,
                          const std::vector<std::string>& overrides = {});

// The same for YAML text already in memory. `source_name` is the file name
// used in messages; its directory resolves plant.model_file and its stem is
// the default name.
// `labels[i]`, if given and not empty, replaces "--set overrides[i]" at
// the start of messages about what that override assigned (a sweep case's
// values name the sweep file and the case).
Scenario ParseScenario(const std::string& yaml_text,
                       const std::string& source_name, LawRegistry& registry,
                       const std::vector<std::string>& overrides = {},
                       const std::vector<std::string>& labels = {});

}  // namespace hbird

#endif  // HBIRD_SCENARIO_SCENARIO_FILE_H_
