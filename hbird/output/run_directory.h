// Reading a finished (or interrupted) run directory back: the resolved
// scenario, the per-trial metrics of summary.json and the trial_NNN.csv time
// series, for plots and for rendering by replay (no re-simulation).
#ifndef HBIRD_OUTPUT_RUN_DIRECTORY_H_
#define HBIRD_OUTPUT_RUN_DIRECTORY_H_

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "hbird/base/error_kinds.h"
#include "hbird/laws/law_registry.h"
#include "hbird/scenario/scenario.h"
#include "hbird/trial/campaign.h"
#include "hbird/trial/trial_record.h"

namespace hbird {

// A run directory or one of its files is missing or malformed; what() is
// one line naming the file.
class RunDirectoryError : public InputError {
 public:
  using InputError::InputError;
};

struct RunDirectory {
  std::string path;
  Scenario scenario;                       // scenario.yaml, with `overrides`
  std::vector<TrialMetrics> trials;        // summary.json, in trial order
  std::map<int, std::string> trial_files;  // trial -> trial_NNN.csv path
};

// Reads scenario.yaml (applying `overrides`, e.g. "render.fps=60"),
// summary.json and the names of the trial files present. The scenario is
// read with a copy of `laws` (the command's registry: its --plugin laws and
// its consent for the plugins scenario.yaml names); nullptr: the built-in
// laws only, and a scenario.yaml that names a plugin is refused.
RunDirectory ReadRunDirectory(const std::string& path,
                              const std::vector<std::string>& overrides = {},
                              const LawRegistry* laws = nullptr);

// One trial_NNN.csv as the record it was written from (measured angles,
// wrench and qpos included; saturation and divergence are in summary.json,
// not here). The columns are trial_csv_columns.h's.
TrialRecord ReadTrialCsv(const std::string& path, int trial);

// The trial_NNN.csv of `trial`, read; throws if the run has none.
TrialRecord ReadTrial(const RunDirectory& run, int trial);

}  // namespace hbird

#endif  // HBIRD_OUTPUT_RUN_DIRECTORY_H_
