// The output-directory policy: a rerun never destroys results it did not
// write. Before a run (or sweep, or merge) writes its first file into a
// directory that holds an earlier one's results, it moves those results
// aside into a sibling DIR.prev-<UTC timestamp> (DIR.prev-<timestamp>-2, ...
// if that exists). What moves is found by name: the fixed names hbird writes
// (a table here, one per kind of directory: every file a run, render,
// report or .mat export writes, and every writer's temporaries and private
// workspaces). A name table, not a manifest the run writes: a crashed run
// never wrote its manifest, and a downloaded directory's manifest could name
// anything. Anything else in the directory (a user's notes.txt), and the
// lock file, stay where they are; nothing is ever deleted. docs/results.md.
#ifndef HBIRD_OUTPUT_PREVIOUS_RESULTS_H_
#define HBIRD_OUTPUT_PREVIOUS_RESULTS_H_

#include <optional>
#include <regex>
#include <string>

namespace hbird {

// Names (not paths) of what `hbird run` writes into a run directory (and
// `hbird render`, `hbird report [--mat]` beside it: videos, stills,
// report.html, run.mat), temporaries of an interrupted writer included.
const std::regex& RunResultNames();

// What `hbird sweep` and `hbird merge` write: cases/, the tables, the plot,
// report.html, sweep.mat.
const std::regex& SweepResultNames();

// What `hbird fit` writes: fitted.yaml, fit.json, residuals.csv.
const std::regex& FitResultNames();

// Moves every entry of `directory` whose name matches `names` into a new
// DIR.prev-<timestamp> and returns that path, or nothing if there was none.
// Throws OutputError naming the entry that could not be moved (then nothing
// was lost: what was moved is in the .prev directory, the rest in place).
std::optional<std::string> MovePreviousResultsAside(
    const std::string& directory, const std::regex& names);

}  // namespace hbird

#endif  // HBIRD_OUTPUT_PREVIOUS_RESULTS_H_
