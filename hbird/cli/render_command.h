// `hbird render RUN_DIR`: videos (or a still) of a finished run, replayed
// from its recorded states. Also what `hbird run --render` calls once the
// campaign has written its directory.
#ifndef HBIRD_CLI_RENDER_COMMAND_H_
#define HBIRD_CLI_RENDER_COMMAND_H_

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "hbird/laws/law_registry.h"
#include "hbird/scenario/scenario.h"

namespace hbird {

class CommandSet;  // command_set.h

struct RenderOptions {
  std::string run_directory;
  std::string trials;  // --trials "1,16" or "1,last"; empty: render.trials
  std::optional<RenderLayout> layout;  // --layout; empty: render.layout
  std::string output_file;             // --out: one video (or still) only
  std::vector<std::string> overrides;  // --set render.width_px=1280, ...
  // Set: one PNG frame at this time (s) instead; must lie in the trial.
  std::optional<double> still_time_s;
  int jobs = 0;        // videos rendered at once; 0: one per 2 cores
  bool quiet = false;  // no progress bar (there is none off a terminal)
  // The caller already holds the run directory's DirectoryLock (`hbird run
  // --render`), so that no other writer gets in between the run and its
  // videos; false: render takes the lock itself.
  bool directory_already_locked = false;
  // Rewrite the run's report.html once its videos are written (still under
  // the lock); false when the caller writes the report itself (`run`).
  bool update_report = true;
  // The command's law registry (--plugin, --allow-plugins) for reading the
  // directory's scenario.yaml; nullptr: built-in laws only (ReadRunDirectory).
  const LawRegistry* laws = nullptr;
};

// Parses "1,16,last" against a run of `trials` trials (kLastTrial resolved).
// Throws UsageError (command_errors.h: bad input), one line.
std::vector<int> ParseTrialList(const std::string& text, int trials);

// Writes the videos into the run directory (or --out) and names each on
// `out`; errors on `err` as "hbird: error: ...". Returns an ExitCode
// (commands.h): kExitBadInput for bad options or a missing trial,
// kExitRuntimeFailure if rendering or writing fails. A progress bar with
// ETA goes to stderr only when stderr is a terminal.
int RenderCommand(const RenderOptions& options, std::ostream& out,
                  std::ostream& err);

// `hbird render` (command_set.h).
void AddRenderCommand(CommandSet& commands);

}  // namespace hbird

#endif  // HBIRD_CLI_RENDER_COMMAND_H_
