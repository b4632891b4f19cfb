// The columns of a sweep's table after the swept keys (and the law, when it
// is not swept): what each is called in sweep.csv, sweep.mat and the
// report, its unit, and where it lives in a case object of sweep.json (the
// case itself, its "measured" or its "predicted" section). The sweep runner
// writes sweep.csv from this list, the sweep report draws its table from it
// and sweep.mat takes its columns from it, so a new column is one row of
// kSweepColumns (and its value in the case files).
#ifndef HBIRD_REPORT_SWEEP_COLUMNS_H_
#define HBIRD_REPORT_SWEEP_COLUMNS_H_

#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hbird {

enum class SweepValue {
  kFlag,    // true/false (sweep.csv 1/0; a logical column in sweep.mat)
  kNumber,  // a number, null when there is none (an empty cell)
  kTrials,  // a trial count, null (or -1 in older case files): never reached
  kText,
};

struct SweepColumn {
  std::string_view section;  // "", "measured" or "predicted"
  std::string_view key;      // in that section
  std::string_view name;     // sweep.csv and sweep.mat
  std::string_view heading;  // the report's table; empty: not shown there
  std::string_view unit;     // empty: none (a flag, a count, text)
  SweepValue value;
  bool in_mat;  // a column of sweep.mat's cases
  // Only in tables where some case has a value (full_final_ratio: only a
  // sweep with `tracking:` has it), so other tables keep their columns.
  bool only_when_present = false;
};

inline constexpr SweepColumn kSweepColumns[] = {
    {"measured", "diverged", "diverged", "diverged", "", SweepValue::kFlag,
     true},
    {"measured", "monotone", "monotone", "monotone", "", SweepValue::kFlag,
     true},
    {"measured", "final_ratio", "final_ratio", "final ratio",
     "||e_K|| / ||e_1|| (all channels)", SweepValue::kNumber, true},
    {"measured", "full_final_ratio", "full_final_ratio",
     "final ratio, whole trial",
     "||e_K|| / ||e_1|| (every sample, unweighted)", SweepValue::kNumber, true,
     true},
    {"measured", "rate", "rate", "rate", "per trial", SweepValue::kNumber,
     true},
    {"measured", "last_ratio", "last_ratio", "last ratio",
     "||e_K|| / ||e_K-1||", SweepValue::kNumber, true},
    {"measured", "trials_to_10_percent", "trials_to_10_percent",
     "trials to 10%", "", SweepValue::kTrials, true},
    {"measured", "trials_to_1_percent", "trials_to_1_percent", "trials to 1%",
     "", SweepValue::kTrials, true},
    {"predicted", "final_ratio", "predicted_final_ratio",
     "predicted final ratio", "||e_K|| / ||e_1|| (all channels)",
     SweepValue::kNumber, true},
    {"predicted", "rate", "predicted_rate", "predicted rate", "per trial",
     SweepValue::kNumber, true},
    {"predicted", "spectral_radius", "predicted_spectral_radius",
     "predicted rho(E)", "", SweepValue::kNumber, true},
    {"predicted", "norm_2", "predicted_norm_2", "predicted ||E||", "",
     SweepValue::kNumber, true},
    {"predicted", "monotone", "predicted_monotone", "", "", SweepValue::kFlag,
     false},
    {"predicted", "certified_monotone", "certified_monotone",
     "certified monotone", "", SweepValue::kFlag, false},
    {"", "agree", "agree", "agree", "", SweepValue::kFlag, true},
    {"", "error", "error", "error", "", SweepValue::kText, false},
};

// The columns of a table of `cases` (sweep.json's "cases"): kSweepColumns
// without the only_when_present ones no case has a value for.
std::vector<SweepColumn> SweepColumnsOf(const nlohmann::json& cases);

// The column's value in case object `c`: null when absent.
const nlohmann::json& SweepCellValue(const nlohmann::json& c,
                                     const SweepColumn& column);

// The value as a sweep.csv cell: flags 1/0, numbers round-trip (csv_cell.h),
// a count of -1 and null empty, text quoted as RFC 4180 asks.
std::string SweepCsvCell(const nlohmann::json& value, SweepValue kind);

// Whether a swept key already names the law (`law`, `law.name`): then the
// table has no law column of its own (sweep.csv `law_name`, the report's
// `law`).
bool SweepLawIsSwept(const std::vector<std::string>& keys);

}  // namespace hbird

#endif  // HBIRD_REPORT_SWEEP_COLUMNS_H_
