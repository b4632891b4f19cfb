#include "hbird/cli/report_command.h"

#include <filesystem>
#include <optional>
#include <ostream>

#include "hbird/base/atomic_file.h"
#include "hbird/base/exit_code.h"
#include "hbird/cli/command_errors.h"
#include "hbird/cli/paper_report.h"
#include "hbird/matfile/run_mat.h"
#include "hbird/matfile/sweep_mat.h"
#include "hbird/output/paper_tables.h"
#include "hbird/report/report_directory.h"
#include "hbird/report/run_report.h"

namespace hbird {
namespace {

std::string WriteReport(const ReportOptions& options) {
  return DetectReportKind(options.directory) == ReportKind::kRun
             ? WriteRunReport(options.directory, PaperTablesLookup())
             : WriteSweepReport(options.directory, options.sweep_source);
}

std::string WriteMat(const ReportOptions& options) {
  return DetectReportKind(options.directory) == ReportKind::kRun
             ? WriteRunMat(options.directory)
             : WriteSweepMat(options.directory);
}

}  // namespace

PaperReferenceLookup PaperTablesLookup() {
  return [](int table,
            const std::string& law) -> std::optional<PaperReference> {
    const PaperTableEntry* entry = FindPaperEntry(table, law);
    if (entry == nullptr) return std::nullopt;
    PaperReference reference{
        FindPaperTable(table)->title, entry->law_label, entry->trials, {}};
    for (std::size_t i = 0; i < entry->channels.size(); ++i) {
      reference.columns.push_back({entry->channels[i], entry->channel_labels[i],
                                   entry->paper_values[i]});
    }
    return reference;
  };
}

int ReportCommand(const ReportOptions& options, std::ostream& out,
                  std::ostream& err) {
  return RunReportingErrors(err, kExitRuntimeFailure, [&] {
    // Each path once written: nothing is printed for a file that failed.
    const std::string report = WriteReport(options);
    out << "report: " << report << "\n";
    if (options.mat) {
      const std::string mat = WriteMat(options);
      out << "mat: " << mat << "\n";
    }
    return static_cast<int>(kExitOk);
  });
}

int WriteReportsAfterRun(const ReportOptions& options, std::ostream& err) {
  try {
    WriteReport(options);
  } catch (const std::exception& error) {
    err << "hbird: warning: report.html not written: " << error.what() << "\n";
  }
  if (!options.mat) return kExitOk;
  try {
    WriteMat(options);
    return kExitOk;
  } catch (const std::exception& error) {
    PrintError(err, error.what());
    return kExitRuntimeFailure;
  }
}

void PrintReportPath(const std::string& directory, std::ostream& out) {
  const std::filesystem::path page =
      std::filesystem::absolute(std::filesystem::path(directory) /
                                "report.html")
          .lexically_normal();
  std::error_code error;
  if (std::filesystem::is_regular_file(page, error)) {
    out << "report: " << page.string() << "\n";
  }
}

}  // namespace hbird
