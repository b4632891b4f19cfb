// `hbird report DIR [--mat]` and the hook `hbird run` / `hbird sweep` call
// when they have written their directory: report.html (and, if asked,
// run.mat or sweep.mat) from the directory's files.
#ifndef HBIRD_CLI_REPORT_COMMAND_H_
#define HBIRD_CLI_REPORT_COMMAND_H_

#include <iosfwd>
#include <string>

#include "hbird/report/paper_reference.h"
#include "hbird/report/sweep_report.h"

namespace hbird {

class CommandSet;  // command_set.h

struct ReportOptions {
  std::string directory;     // a run or a sweep directory
  bool mat = false;          // also run.mat / sweep.mat
  SweepSource sweep_source;  // for a sweep's re-run commands, if known
  // The caller holds the directory's lock (hbird run); otherwise it is
  // taken for as long as the files are written.
  bool directory_already_locked = false;
};

// The paper tables (output/paper_tables.h) as the report's lookup: the row
// group of the table the scenario declares (paper_table) for its law.
PaperReferenceLookup PaperTablesLookup();

// `hbird report`: takes the directory's lock, writes the files and prints
// their paths on `out`. A missing or non-run directory is one "hbird:
// error:" line and kExitBadInput; a busy directory or a write failure
// kExitRuntimeFailure. A file that could not be rewritten is not left in
// its older version (docs/results.md).
int ReportCommand(const ReportOptions& options, std::ostream& out,
                  std::ostream& err);

// For `hbird run`, `hbird sweep`, `hbird merge` and `hbird render` once
// their files are written: the same files under the same lock, silent when
// it works; any failure (report.html or a .mat that was asked for) is one
// "hbird: error:" line and kExitRuntimeFailure, so a run whose report could
// not be written never exits 0.
int WriteReportsAfterRun(const ReportOptions& options, std::ostream& err);

// "report: /abs/DIR/report.html" on `out` when the page is there, so a run
// or sweep ends by saying which file to open.
void PrintReportPath(const std::string& directory, std::ostream& out);

// `hbird report` (command_set.h).
void AddReportCommand(CommandSet& commands);

}  // namespace hbird

#endif  // HBIRD_CLI_REPORT_COMMAND_H_
