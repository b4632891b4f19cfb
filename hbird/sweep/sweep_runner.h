// Runs a sweep (sweep_spec.h): its cases' campaigns in parallel, each worker
// with its own plants (mjModel copies) and mjData, a progress bar with ETA on
// stderr. For each case: the measured error ratios and, from the true
// (perturbed) plant linearised, the predicted contraction of its law
// (predicted_convergence.h), side by side.
//
// Output directory:
//   cases/case_NNNNN.json  one per finished case, written atomically as it
//                          finishes (an interrupted sweep keeps them; --resume
//                          skips them)
//   sweep.csv, sweep.json  the table of every case present, in case order
//   robustness.png         final error ratio over the swept values (gnuplot)
//   timing.json            wall time and workers (kept out of the table)
// The table depends only on the case files, so 1 or N workers, and shards
// merged with MergeSweepDirectories, give identical tables.
#ifndef HBIRD_SWEEP_SWEEP_RUNNER_H_
#define HBIRD_SWEEP_SWEEP_RUNNER_H_

#include <iosfwd>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hbird/base/directory_lock.h"
#include "hbird/laws/law_registry.h"
#include "hbird/scenario/scenario.h"
#include "hbird/sweep/shard.h"
#include "hbird/sweep/sweep_spec.h"

namespace hbird {

struct SweepOptions {
  std::string file;
  std::vector<std::string> overrides;  // --set, applied before each case's
  std::string output_directory;        // empty: <output.directory>_sweep
  int workers = 0;                     // 0: every hardware thread
  Shard shard;
  bool resume = false;
  bool quiet = false;  // no progress bar
  // The command line that resumes this sweep (`... --resume`), printed when
  // it is interrupted or fails part-way; empty: none is printed.
  std::string resume_command;
};

// One case: its campaign and its prediction, as the case file's JSON.
// Never throws for a failing campaign: the message goes in "error".
nlohmann::json RunSweepCase(const SweepSpec& spec, const SweepCase& sweep_case,
                            const Scenario& scenario,
                            const LawRegistry& registry);

// The sweep.csv text of case objects sorted by "case".
std::string SweepTableCsv(const nlohmann::json& table);

// Writes sweep.csv, sweep.json and robustness.png for `cases` (any order) to
// `directory`. Returns warnings (e.g. no gnuplot).
std::vector<std::string> WriteSweepTable(std::vector<nlohmann::json> cases,
                                         const std::string& directory);

struct SweepOutcome {
  int cases_total = 0;    // in the sweep
  int cases_run = 0;      // run now
  int cases_skipped = 0;  // already finished (--resume)
  int cases_failed = 0;   // with an "error"
  std::string directory;
  std::vector<std::string> warnings;
  int interrupted_by = 0;  // SIGINT / SIGTERM that stopped it, or 0
  // The directory's lock, still held: the caller writes the report (and
  // .mat) under it and lets it go after (reset, or the outcome's end), so
  // no other writer gets between the sweep and its report.
  std::shared_ptr<const DirectoryLock> lock;
};

// On SIGINT or SIGTERM (interrupt_watch.h) no new case starts; the cases in
// progress finish and are written, then the table of every finished case,
// and the outcome says which signal stopped it. A second signal ends the
// process at once (finished cases are kept; --resume skips them).
// Throws ScenarioError (bad input) or OutputError (unwritable directory).
// `registry` gains the plugins the sweep file lists (read before any case
// runs; the workers only read it).
SweepOutcome RunSweep(const SweepOptions& options, LawRegistry& registry,
                      std::ostream& err);

// Reads every case file of `directories` (shards of one sweep), checks
// their fields (case_files.h), that they belong to one sweep and cover it,
// and only then locks `output`, moves an earlier table there aside (unless
// `output` is one of `directories`) and writes the table (sweep_merge.cc).
// Throws ScenarioError naming the problem (mixed sweeps, missing cases).
SweepOutcome MergeSweepDirectories(const std::vector<std::string>& directories,
                                   const std::string& output);

}  // namespace hbird

#endif  // HBIRD_SWEEP_SWEEP_RUNNER_H_
