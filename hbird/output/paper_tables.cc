#include "hbird/output/paper_tables.h"

namespace hbird {

const std::vector<PaperTable>& PaperTables() {
  static const std::vector<PaperTable> tables = [] {
    PaperTable table3{"Table 3: simulation, no disturbance", "table3", {}};
    table3.entries.push_back(
        {"G-ILC (without disturbance)",
         "paper_gilc",
         "paper_table3_gilc",
         {1, 3, 6, 16},
         {"pitch", "roll"},
         {"theta error", "phi error"},
         {{{1.92, 1.38, 0.532, 0.309}, {1.92, 1.38, 0.532, 0.303}}}});
    table3.entries.push_back(
        {"NO-ILC (without disturbance)",
         "paper_noilc",
         "paper_table3_noilc",
         {1, 3, 6, 16},
         {"pitch", "roll"},
         {"theta error", "phi error"},
         {{{1.92, 1.24, 0.476, 0.121}, {1.92, 1.24, 0.476, 0.119}}}});
    // Table 4 is the paper's experiment; its second column is headed e_psi.
    PaperTable table4{
        "Table 4: with the wind gust (the paper's experiment)", "table4", {}};
    table4.entries.push_back(
        {"G-ILC + Disturbance Injection",
         "paper_gilc_gust",
         "paper_table4_gilc",
         {1, 3, 7, 10},
         {"pitch", "yaw"},
         {"e_theta", "e_psi"},
         {{{1.277, 0.920, 0.612, 0.574}, {2.834, 1.281, 0.705, 0.534}}}});
    table4.entries.push_back(
        {"NO-ILC + Disturbance Injection",
         "paper_noilc_gust",
         "paper_table4_noilc",
         {1, 3, 7, 10},
         {"pitch", "yaw"},
         {"e_theta", "e_psi"},
         {{{1.283, 0.926, 0.562, 0.434}, {3.214, 1.212, 0.633, 0.446}}}});
    return std::vector<PaperTable>{table3, table4};
  }();
  return tables;
}

const PaperTableEntry* FindPaperEntry(const std::string& scenario_name) {
  const PaperTableEntry* best = nullptr;
  std::size_t best_length = 0;
  for (const PaperTable& table : PaperTables()) {
    for (const PaperTableEntry& entry : table.entries) {
      for (const std::string* name : {&entry.scenario, &entry.faithful_scenario}) {
        const bool matches = scenario_name == *name ||
                             scenario_name.starts_with(*name + "_");
        // The longest match: paper_noilc_gust is not paper_noilc.
        if (matches && (best == nullptr || name->size() > best_length)) {
          best = &entry;
          best_length = name->size();
        }
      }
    }
  }
  return best;
}

}  // namespace hbird
