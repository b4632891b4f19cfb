// `hbird paper`: runs the paper scenarios and sets three things side by
// side for the paper's Table 3 (simulation, no disturbance) and Table 4 (with
// the wind gust): the paper's error norms, hbird with the paper's own
// settings (paper_table*_*.yaml) and hbird tuned for speed (paper_gilc,
// paper_noilc and their _gust forms), each normalised by trial 1.
#ifndef HBIRD_CLI_PAPER_REPORT_H_
#define HBIRD_CLI_PAPER_REPORT_H_

#include <iosfwd>
#include <string>

#include "hbird/laws/law_registry.h"
#include "hbird/output/paper_tables.h"

namespace hbird {

class CommandSet;  // command_set.h

struct PaperOptions {
  std::string scenario_directory = "scenarios";
  std::string output_directory = "runs/paper";
  bool quiet = false;
};

// Runs each scenario (both per entry) into output_directory/<scenario>, writes
// output_directory/<table>.csv and prints the tables as Markdown on `out`.
// Returns an ExitCode (commands.h).
int PaperCommand(const PaperOptions& options, LawRegistry& registry,
                 std::ostream& out, std::ostream& err);

// `hbird paper` (command_set.h).
void AddPaperCommand(CommandSet& commands);

}  // namespace hbird

#endif  // HBIRD_CLI_PAPER_REPORT_H_
