#include "hbird/cli/report_command.h"

#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>

#include "hbird/base/atomic_file.h"
#include "hbird/base/directory_lock.h"
#include "hbird/base/exit_code.h"
#include "hbird/cli/command_errors.h"
#include "hbird/cli/command_set.h"
#include "hbird/cli/paper_report.h"
#include "hbird/matfile/run_mat.h"
#include "hbird/matfile/sweep_mat.h"
#include "hbird/output/paper_tables.h"
#include "hbird/report/report_directory.h"
#include "hbird/report/run_report.h"

namespace hbird {
namespace {

namespace fs = std::filesystem;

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

std::string MatName(const ReportOptions& options) {
  return DetectReportKind(options.directory) == ReportKind::kRun ? "run.mat"
                                                                 : "sweep.mat";
}

// A report or .mat that could not be rewritten must not stay behind looking
// current: an older one (a plain file under its name, in the directory
// whose lock is held) is renamed NAME.stale, kept but never taken for the
// new one, and the error says so. `hbird report` rebuilds it.
std::string KeepStale(const ReportOptions& options, const std::string& name) {
  const fs::path stale = fs::path(options.directory) / name;
  std::error_code error;
  if (!fs::is_regular_file(fs::symlink_status(stale, error))) return "";
  fs::rename(stale, stale.string() + ".stale", error);
  return error ? fmt::format(" ({} is an older one)", name)
               : fmt::format(" (the older {} is now {}.stale)", name, name);
}

template <typename Write>
std::string WriteOrKeepStale(const ReportOptions& options,
                             const std::string& name, Write write) {
  try {
    return write(options);
  } catch (const ReportInputError& error) {
    throw ReportInputError(error.what() + KeepStale(options, name));
  } catch (const std::exception& error) {
    throw OutputError(error.what() + KeepStale(options, name));
  }
}

// One writer per directory (base/directory_lock.h): taken here unless the
// caller (run, whose campaign holds it) says it already has it.
void LockUnlessHeld(const ReportOptions& options,
                    std::optional<DirectoryLock>* lock) {
  if (!options.directory_already_locked) lock->emplace(options.directory);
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
    // Not a run or sweep directory is bad input, found before the lock
    // (which would create a missing directory).
    const std::string mat_name = MatName(options);
    std::optional<DirectoryLock> lock;
    LockUnlessHeld(options, &lock);
    // Each path once written: nothing is printed for a file that failed.
    const std::string report =
        WriteOrKeepStale(options, "report.html", WriteReport);
    out << "report: " << report << "\n";
    if (options.mat) {
      const std::string mat = WriteOrKeepStale(options, mat_name, WriteMat);
      out << "mat: " << mat << "\n";
    }
    return static_cast<int>(kExitOk);
  });
}

int WriteReportsAfterRun(const ReportOptions& options, std::ostream& err) {
  return RunReportingErrors(err, kExitRuntimeFailure, [&] {
    const std::string mat_name = MatName(options);
    std::optional<DirectoryLock> lock;
    LockUnlessHeld(options, &lock);
    WriteOrKeepStale(options, "report.html", WriteReport);
    if (options.mat) WriteOrKeepStale(options, mat_name, WriteMat);
    return static_cast<int>(kExitOk);
  });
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

void AddReportCommand(CommandSet& commands) {
  auto options = std::make_shared<ReportOptions>();
  CLI::App* command =
      commands.Add("report", "Rewrite report.html of a run or sweep directory",
                   [options](CommandContext& context) {
                     return ReportCommand(*options, context.out, context.err);
                   });
  command->add_option("DIR", options->directory, "Run or sweep directory")
      ->required();
  command->add_flag("--mat", options->mat,
                    "Also write run.mat or sweep.mat (MATLAB/Octave)");
  command->add_option("--sweep-file", options->sweep_source.file,
                      "The sweep's YAML file, for the re-run commands (a "
                      "sweep directory does not record it)");
}

}  // namespace hbird
