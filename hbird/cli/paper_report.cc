#include "hbird/cli/paper_report.h"

#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "hbird/base/atomic_file.h"
#include "hbird/base/csv_cell.h"
#include "hbird/base/text_file.h"
#include "hbird/cli/command_set.h"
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

// Runs scenarios/<scenario>.yaml into output_directory/<scenario> and reads
// its summary; an error code if it is missing or fails.
int RunPaperScenario(const PaperOptions& options, const std::string& scenario,
                     LawRegistry& registry, std::ostream& err, Json* summary) {
  RunOptions run;
  run.scenario_file =
      (fs::path(options.scenario_directory) / (scenario + ".yaml")).string();
  if (!fs::exists(run.scenario_file)) {
    err << "hbird: error: " << run.scenario_file
        << ": paper scenario not found (run from the repository root or "
           "pass --scenarios DIR)\n";
    return kExitBadInput;
  }
  run.output_directory =
      (fs::path(options.output_directory) / scenario).string();
  run.quiet = options.quiet;
  std::ostringstream run_out;
  const int status = RunCommand(run, registry, run_out, err);
  if (status != kExitOk) return status;
  *summary = Json::parse(
      ReadTextFile((fs::path(run.output_directory) / "summary.json").string(),
                   kMaxRunFileBytes, "summary"));
  return kExitOk;
}

}  // namespace

int PaperCommand(const PaperOptions& options, LawRegistry& registry,
                 std::ostream& out, std::ostream& err) {
  const std::vector<PaperTable>& tables = PaperTables();
  std::string markdown;
  for (const PaperTable& table : tables) {
    std::string csv =
        "law,scenario,faithful_scenario,trial,channel,paper_error_2norm_rad,"
        "faithful_error_2norm_rad,fast_error_2norm_rad,paper_over_trial1,"
        "faithful_over_trial1,fast_over_trial1\n";
    markdown += fmt::format("\n### {}\n\n", table.title);
    for (const PaperTableEntry& entry : table.entries) {
      Json fast_summary, faithful_summary;
      if (const int status = RunPaperScenario(options, entry.scenario, registry,
                                              err, &fast_summary);
          status != kExitOk) {
        return status;
      }
      if (const int status = RunPaperScenario(options, entry.faithful_scenario,
                                              registry, err, &faithful_summary);
          status != kExitOk) {
        return status;
      }
      markdown += fmt::format(
          "**{}**: e_k / e_1 of the paper, of hbird with the paper's settings "
          "(`scenarios/{}.yaml`) and of hbird tuned for speed "
          "(`scenarios/{}.yaml`)\n\n",
          entry.law_label, entry.faithful_scenario, entry.scenario);
      markdown += "| trial |";
      for (int c = 0; c < 2; ++c) {
        markdown += fmt::format(" {0} paper | {0} faithful | {0} fast |",
                                entry.channel_labels[c]);
      }
      markdown += "\n|---|";
      for (int c = 0; c < 6; ++c) markdown += "---|";
      markdown += "\n";
      const std::array<std::vector<double>, 2> fast = {
          TrialNorms(fast_summary, entry.channels[0]),
          TrialNorms(fast_summary, entry.channels[1])};
      const std::array<std::vector<double>, 2> faithful = {
          TrialNorms(faithful_summary, entry.channels[0]),
          TrialNorms(faithful_summary, entry.channels[1])};
      auto at = [](const std::vector<double>& norms, int trial) {
        return trial <= static_cast<int>(norms.size()) ? norms[trial - 1]
                                                       : std::nan("");
      };
      for (std::size_t i = 0; i < entry.trials.size(); ++i) {
        const int trial = entry.trials[i];
        markdown += fmt::format("| {} |", trial);
        for (int c = 0; c < 2; ++c) {
          const double paper = entry.paper_values[c][i];
          const double paper_ratio = paper / entry.paper_values[c][0];
          const double faithful_norm = at(faithful[c], trial);
          const double faithful_ratio = faithful_norm / at(faithful[c], 1);
          const double fast_norm = at(fast[c], trial);
          const double fast_ratio = fast_norm / at(fast[c], 1);
          markdown += fmt::format(" {} | {} | {} |", Cell(paper_ratio),
                                  Cell(faithful_ratio), Cell(fast_ratio));
          // A trial a run did not reach is an empty cell.
          csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n",
                             CsvText(entry.law_label), entry.scenario,
                             entry.faithful_scenario, trial, entry.channels[c],
                             CsvNumber(paper), CsvNumber(faithful_norm),
                             CsvNumber(fast_norm), CsvNumber(paper_ratio),
                             CsvNumber(faithful_ratio), CsvNumber(fast_ratio));
        }
        markdown += "\n";
      }
      markdown +=
          fmt::format("\nTrial 1 ({}): paper {}, faithful {}, fast {}.\n\n",
                      entry.channel_labels[0], Cell(entry.paper_values[0][0]),
                      Cell(at(faithful[0], 1)), Cell(at(fast[0], 1)));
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
      "directly. Table 4 is the paper's experiment on the real stand; its "
      "faithful scenarios are the output of `hbird fit` against it. hbird's "
      "yaw reference is zero, so its psi error stays small where the paper's "
      "does not.\n";
  out << markdown;
  return kExitOk;
}

void AddPaperCommand(CommandSet& commands) {
  auto options = std::make_shared<PaperOptions>();
  // Installed, the shipped scenarios are in <prefix>/share/hbird/scenarios,
  // beside bin/hbird; from a source tree, in ./scenarios.
  {
    std::error_code error;
    const std::filesystem::path installed =
        std::filesystem::read_symlink("/proc/self/exe", error)
            .parent_path()
            .parent_path() /
        "share/hbird/scenarios";
    if (!std::filesystem::is_directory(options->scenario_directory, error) &&
        std::filesystem::is_directory(installed, error)) {
      options->scenario_directory = installed.string();
    }
  }
  CLI::App* command = commands.Add(
      "paper",
      "Run the paper scenarios and print Tables 3 and 4 beside the paper's",
      [options](CommandContext& context) {
        return PaperCommand(*options, context.laws, context.out, context.err);
      });
  command
      ->add_option("--scenarios", options->scenario_directory,
                   "Directory of the paper scenarios")
      ->capture_default_str();
  command
      ->add_option(
          "-o,--out", options->output_directory,
          "Output directory (a run per scenario, table3.csv, table4.csv)")
      ->capture_default_str();
  command->add_flag("--quiet,-q", options->quiet, "No per-trial progress");
}

}  // namespace hbird
