// A CSV table of numbers with a header row, as rigs, spreadsheets and
// hbird itself write them: the one reader behind every numeric CSV hbird
// accepts from a user (reference trajectories, rig logs, input files).
//
// Blank lines and lines starting with '#' are skipped; cells are trimmed;
// every cell after the header must be a finite number. Problems are one
// line, "SOURCE:LINE: what was expected, got what".
#ifndef HBIRD_BASE_NUMERIC_CSV_H_
#define HBIRD_BASE_NUMERIC_CSV_H_

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "hbird/base/error_kinds.h"

namespace hbird {

class CsvError : public InputError {
 public:
  using InputError::InputError;
};

struct NumericCsv {
  std::string source;                        // file name, for messages
  std::vector<std::string> header;           // column names, in order
  int header_line = 0;                       // 1-based line of the header
  std::vector<std::vector<double>> columns;  // columns[j][row]
  std::vector<int> line_numbers;             // 1-based line of each row
  std::string sha256;                        // of the text's bytes

  std::size_t rows() const { return line_numbers.size(); }
  // Index of the column named `name`, if any.
  std::optional<std::size_t> Find(const std::string& name) const;
  // The column named `name`; throws CsvError "SOURCE: expected a column
  // named NAME (columns: ...)".
  const std::vector<double>& Column(const std::string& name) const;
};

// Larger inputs are refused before they are read.
inline constexpr std::size_t kMaxNumericCsvBytes = 64u << 20;

NumericCsv ParseNumericCsv(const std::string& text, const std::string& source);

// Reads a regular file of at most kMaxNumericCsvBytes and parses it.
NumericCsv ReadNumericCsv(const std::string& path);

}  // namespace hbird

#endif  // HBIRD_BASE_NUMERIC_CSV_H_
