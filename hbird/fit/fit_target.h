// Where a fit's measured curve comes from: the paper's Tables 3 and 4 (built
// in, output/paper_tables.h) or a CSV of a rig's per-trial metrics.
#ifndef HBIRD_FIT_FIT_TARGET_H_
#define HBIRD_FIT_FIT_TARGET_H_

#include <optional>
#include <string>

#include "hbird/base/numeric_csv.h"
#include "hbird/fit/fit_spec.h"

namespace hbird {

// "table3-gilc, table3-noilc, table4-gilc, table4-noilc".
std::string PaperTargetNames();

// The paper's values for `id` and `channel` (roll, pitch or yaw), or nullopt
// when the id is unknown or that table has no such column (Table 4 reports
// theta and psi only).
std::optional<FitTarget> PaperTarget(const std::string& id,
                                     const std::string& channel);

// A CSV with a column `trial` (1-based, ascending, whole numbers) and a
// column `error_2norm_<channel>_rad` (hbird's trials.csv) or
// `error_2norm_<channel>` (rad).
// Other numeric columns are ignored. Throws CsvError (one line, naming the
// file and row) for a missing column, a trial that is not a whole ascending
// number, or a norm that is not > 0.
FitTarget CsvTarget(const NumericCsv& csv, const std::string& channel);

}  // namespace hbird

#endif  // HBIRD_FIT_FIT_TARGET_H_
