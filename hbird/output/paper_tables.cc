#include "hbird/output/paper_tables.h"

namespace hbird {

const std::vector<PaperTable>& PaperTables() {
  static const std::vector<PaperTable> tables = [] {
    PaperTable table3{3, "Table 3: simulation, no disturbance", "table3", {}};
    table3.entries.push_back(
        {"G-ILC (without disturbance)",
         "gradient-optimal",
         "paper_gilc",
         "paper_table3_gilc",
         {1, 3, 6, 16},
         {"pitch", "roll"},
         {"theta error", "phi error"},
         {{{1.92, 1.38, 0.532, 0.309}, {1.92, 1.38, 0.532, 0.303}}}});
    table3.entries.push_back(
        {"NO-ILC (without disturbance)",
         "norm-optimal",
         "paper_noilc",
         "paper_table3_noilc",
         {1, 3, 6, 16},
         {"pitch", "roll"},
         {"theta error", "phi error"},
         {{{1.92, 1.24, 0.476, 0.121}, {1.92, 1.24, 0.476, 0.119}}}});
    // Table 4 is the paper's experiment; its second column is headed e_psi.
    PaperTable table4{4,
                      "Table 4: with the wind gust (the paper's experiment)",
                      "table4",
                      {}};
    table4.entries.push_back(
        {"G-ILC + Disturbance Injection",
         "gradient-optimal",
         "paper_gilc_gust",
         "paper_table4_gilc",
         {1, 3, 7, 10},
         // The paper prints the second column "e_psi"; it is read as roll
         // (docs/explanation/faithful.md: the torque is injected in phi and
         // theta, yaw has no reference and no torque).
         {"pitch", "roll"},
         {"e_theta", "e_psi"},
         {{{1.277, 0.920, 0.612, 0.574}, {2.834, 1.281, 0.705, 0.534}}}});
    table4.entries.push_back(
        {"NO-ILC + Disturbance Injection",
         "norm-optimal",
         "paper_noilc_gust",
         "paper_table4_noilc",
         {1, 3, 7, 10},
         {"pitch", "roll"},
         {"e_theta", "e_psi"},
         {{{1.283, 0.926, 0.562, 0.434}, {3.214, 1.212, 0.633, 0.446}}}});
    return std::vector<PaperTable>{table3, table4};
  }();
  return tables;
}

const PaperTable* FindPaperTable(int table) {
  for (const PaperTable& candidate : PaperTables()) {
    if (candidate.number == table) return &candidate;
  }
  return nullptr;
}

const PaperTableEntry* FindPaperEntry(int table, const std::string& law_name) {
  const PaperTable* found = FindPaperTable(table);
  if (found == nullptr) return nullptr;
  for (const PaperTableEntry& entry : found->entries) {
    if (entry.law_name == law_name) return &entry;
  }
  return nullptr;
}

}  // namespace hbird
