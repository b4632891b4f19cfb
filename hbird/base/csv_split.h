// The one CSV tokeniser of hbird's readers (numeric_csv.h for a user's
// files, output/run_directory.cc for a run's trial_NNN.csv): a line split
// at every comma, each cell trimmed of blanks and a trailing '\r'. No
// quoting: the numeric files hbird reads have none.
#ifndef HBIRD_BASE_CSV_SPLIT_H_
#define HBIRD_BASE_CSV_SPLIT_H_

#include <string_view>
#include <vector>

namespace hbird {

// `cell` without leading blanks (space, tab) and trailing blanks and '\r'.
std::string_view TrimCsvCell(std::string_view cell);

// The cells of one line (at least one; "" gives one empty cell). The views
// point into `line`.
std::vector<std::string_view> SplitCsvLine(std::string_view line);

}  // namespace hbird

#endif  // HBIRD_BASE_CSV_SPLIT_H_
