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

struct ReportOptions {
  std::string directory;     // a run or a sweep directory
  bool mat = false;          // also run.mat / sweep.mat
  SweepSource sweep_source;  // for a sweep's re-run commands, if known
};

// The paper tables (output/paper_tables.h) as the report's lookup: the row
// group of the table the scenario declares (paper_table) for its law.
PaperReferenceLookup PaperTablesLookup();

// `hbird report`: writes the files and prints their paths on `out`. A
// missing or non-run directory is one "hbird: error:" line and
// kExitBadInput; a write failure kExitRuntimeFailure.
int ReportCommand(const ReportOptions& options, std::ostream& out,
                  std::ostream& err);

// For `hbird run` and `hbird sweep` once their files are written: silent
// when it works; a failure is one "hbird: warning:" line for report.html
// (the results themselves are written) and an error with
// kExitRuntimeFailure for a .mat file that was asked for.
int WriteReportsAfterRun(const ReportOptions& options, std::ostream& err);

// "report: /abs/DIR/report.html" on `out` when the page is there, so a run
// or sweep ends by saying which file to open.
void PrintReportPath(const std::string& directory, std::ostream& out);

}  // namespace hbird

#endif  // HBIRD_CLI_REPORT_COMMAND_H_
