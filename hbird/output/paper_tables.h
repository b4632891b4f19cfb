// The values the paper prints in its Table 3 (simulation, no disturbance)
// and Table 4 (with the wind gust): Foudeh, Luk & Whidborne (2020). One
// copy, read by `hbird paper` (the comparison tables) and by the plots (the
// markers on convergence.png).
#ifndef HBIRD_OUTPUT_PAPER_TABLES_H_
#define HBIRD_OUTPUT_PAPER_TABLES_H_

#include <array>
#include <string>
#include <vector>

namespace hbird {

// One row group of a paper table: a law's error norms at the trials given.
struct PaperTableEntry {
  std::string law_label;                // as the paper prints it
  std::string scenario;  // hbird tuned for speed in the paper's setting
  // hbird with the paper's own law, units and weights (the loop bandwidth,
  // which the paper does not give, calibrated): scenarios/<faithful>.yaml.
  std::string faithful_scenario;
  std::vector<int> trials;              // the trials the paper reports
  std::array<std::string, 2> channels;  // hbird channel names, e.g. pitch
  std::array<std::string, 2> channel_labels;  // the paper's column headings
  std::array<std::vector<double>, 2> paper_values;  // error 2-norms (rad)
};

struct PaperTable {
  std::string title;
  std::string file_stem;  // table3 -> table3.csv
  std::vector<PaperTableEntry> entries;
};

// Table 3 and Table 4, as printed.
const std::vector<PaperTable>& PaperTables();

// The entry whose scenario or faithful scenario `scenario_name` reproduces
// (the name itself, or the name with a suffix after '_', e.g.
// paper_table4_noilc_fitted), or nullptr.
const PaperTableEntry* FindPaperEntry(const std::string& scenario_name);

}  // namespace hbird

#endif  // HBIRD_OUTPUT_PAPER_TABLES_H_
