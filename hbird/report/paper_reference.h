// The paper values a run's report sets beside its own: the one seam between
// the report and wherever the paper's tables live (today
// cli/paper_report.cc's PaperTables(); the command line adapts it), so the
// report does not depend on that place.
#ifndef HBIRD_REPORT_PAPER_REFERENCE_H_
#define HBIRD_REPORT_PAPER_REFERENCE_H_

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace hbird {

struct PaperReference {
  std::string table_title;  // e.g. "Table 3: simulation, no disturbance"
  std::string law_label;    // as the paper prints it
  std::vector<int> trials;  // the trials the paper reports
  struct Column {
    std::string channel;         // hbird channel name: roll, pitch, yaw
    std::string label;           // the paper's heading, e.g. "theta error"
    std::vector<double> values;  // error 2-norm (rad), one per trial above
  };
  std::vector<Column> columns;
};

// The values of paper table `table` (a scenario's paper_table: 3 or 4) for
// the law `law` (canonical name), if the paper reports that law there.
using PaperReferenceLookup = std::function<std::optional<PaperReference>(
    int table, const std::string& law)>;

}  // namespace hbird

#endif  // HBIRD_REPORT_PAPER_REFERENCE_H_
