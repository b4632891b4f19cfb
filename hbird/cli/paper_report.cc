#include "hbird/cli/paper_report.h"

#include <fmt/format.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "hbird/base/atomic_file.h"
#include "hbird/base/csv_cell.h"
#include "hbird/base/text_file.h"
#include "hbird/cli/commands.h"

namespace hbird {
namespace fs = std::filesystem;

namespace {

using Json = nlohmann::json;

// error_2norm[channel] of each trial in a run's summary.json.
std::vector<double> TrialNorms(const Json& summary,
                               const std::string& channel) {
  std::vector<double> norms;
  for (const Json& trial : summary.at("trials")) {
    const Json& value = trial.at("error_2norm").at(channel);
    norms.push_back(value.is_number() ? value.get<double>() : std::nan(""));
  }
  return norms;
}

std::string Cell(double value) { return fmt::format("{:.4g}", value); }

}  // namespace

int PaperCommand(const PaperOptions& options, LawRegistry& registry,
                 std::ostream& out, std::ostream& err) {
  const std::vector<PaperTable>& tables = PaperTables();
  std::string markdown;
  for (const PaperTable& table : tables) {
    std::string csv =
        "law,scenario,trial,channel,paper_error_2norm_rad,"
        "measured_error_2norm_rad,paper_over_trial1,measured_over_trial1\n";
    markdown += fmt::format("\n### {}\n\n", table.title);
    for (const PaperTableEntry& entry : table.entries) {
      RunOptions run;
      run.scenario_file =
          (fs::path(options.scenario_directory) / (entry.scenario + ".yaml"))
              .string();
      if (!fs::exists(run.scenario_file)) {
        err << "hbird: error: " << run.scenario_file
            << ": paper scenario not found (run from the repository root or "
               "pass --scenarios DIR)\n";
        return kExitBadInput;
      }
      run.output_directory =
          (fs::path(options.output_directory) / entry.scenario).string();
      run.quiet = options.quiet;
      std::ostringstream run_out;
      const int status = RunCommand(run, registry, run_out, err);
      if (status != kExitOk) return status;
      const Json summary = Json::parse(ReadTextFile(
          (fs::path(run.output_directory) / "summary.json").string(),
          kMaxRunFileBytes, "summary"));

      markdown += fmt::format("**{}** (`scenarios/{}.yaml`)\n\n",
                              entry.law_label, entry.scenario);
      markdown += "| trial |";
      for (int c = 0; c < 2; ++c) {
        markdown += fmt::format(
            " {} paper | hbird ({}) | paper / trial 1 | hbird / trial 1 |",
            entry.channel_labels[c], entry.channels[c]);
      }
      markdown += "\n|---|";
      for (int c = 0; c < 8; ++c) markdown += "---|";
      markdown += "\n";
      std::array<std::vector<double>, 2> measured = {
          TrialNorms(summary, entry.channels[0]),
          TrialNorms(summary, entry.channels[1])};
      for (std::size_t i = 0; i < entry.trials.size(); ++i) {
        const int trial = entry.trials[i];
        markdown += fmt::format("| {} |", trial);
        for (int c = 0; c < 2; ++c) {
          const double paper = entry.paper_values[c][i];
          const double paper_ratio = paper / entry.paper_values[c][0];
          const bool have = trial <= static_cast<int>(measured[c].size());
          const double hbird = have ? measured[c][trial - 1] : std::nan("");
          const double hbird_ratio =
              have ? hbird / measured[c][0] : std::nan("");
          markdown +=
              fmt::format(" {} | {} | {} | {} |", Cell(paper), Cell(hbird),
                          Cell(paper_ratio), Cell(hbird_ratio));
          // A trial the run did not reach is an empty cell.
          csv += fmt::format("{},{},{},{},{},{},{},{}\n",
                             CsvText(entry.law_label), entry.scenario, trial,
                             entry.channels[c], CsvNumber(paper),
                             CsvNumber(hbird), CsvNumber(paper_ratio),
                             CsvNumber(hbird_ratio));
        }
        markdown += "\n";
      }
      markdown += "\n";
    }
    WriteFileAtomically(
        (fs::path(options.output_directory) / (table.file_stem + ".csv"))
            .string(),
        csv);
  }
  markdown +=
      "Absolute norms depend on the reference amplitude and sample rate, "
      "which the paper does not give (hbird's amplitude makes trial 1 of "
      "Table 3 equal the paper's 1.92); the ratios to trial 1 compare "
      "directly. Table 4 is the paper's experiment on the real stand; "
      "hbird's yaw reference is zero, so its psi error stays small where the "
      "paper's does not.\n";
  out << markdown;
  return kExitOk;
}

}  // namespace hbird
