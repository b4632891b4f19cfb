#include "hbird/base/numeric_csv.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <sstream>
#include <string_view>

#include "hbird/base/csv_split.h"
#include "hbird/base/sha256.h"
#include "hbird/base/text_file.h"

namespace hbird {
namespace {

// What a cell that is not a finite number holds, in words: never its
// text, which may be a line of any file a scenario names (docs/trust.md).
std::string Kind(std::string_view cell) {
  if (cell.empty()) return "an empty cell";
  double value = 0.0;
  const auto [ptr, ec] =
      std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (ptr == cell.data() + cell.size()) {
    return ec == std::errc::result_out_of_range ? "a number out of range"
                                                : "a number that is not finite";
  }
  return "text that is not a number";
}

}  // namespace

std::optional<std::size_t> NumericCsv::Find(const std::string& name) const {
  for (std::size_t j = 0; j < header.size(); ++j) {
    if (header[j] == name) return j;
  }
  return std::nullopt;
}

const std::vector<double>& NumericCsv::Column(const std::string& name) const {
  const std::optional<std::size_t> j = Find(name);
  if (!j) {
    // The header's own names are not repeated: they are the file's text.
    throw CsvError(fmt::format(
        "{}:{}: expected a column named {} in the header ({} columns, none "
        "of them {})",
        source, header_line, name, header.size(), name));
  }
  return columns[*j];
}

NumericCsv ParseNumericCsv(const std::string& text, const std::string& source) {
  NumericCsv csv;
  csv.source = source;
  csv.sha256 = Sha256Hex(text);
  std::istringstream stream(text);
  std::string line;
  int line_number = 0;
  const auto fail = [&](const std::string& what) {
    return CsvError(fmt::format("{}:{}: {}", source, line_number, what));
  };
  bool have_header = false;
  while (std::getline(stream, line)) {
    ++line_number;
    const std::string_view view(line);
    if (view.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    if (TrimCsvCell(view).front() == '#') continue;
    const std::vector<std::string_view> cells = SplitCsvLine(view);
    if (!have_header) {
      for (std::string_view cell : cells) {
        if (cell.empty()) throw fail("expected a name for every column");
        const std::string name(cell);
        if (const std::optional<std::size_t> first = csv.Find(name)) {
          throw fail(fmt::format("columns {} and {} have the same name",
                                 *first + 1, csv.header.size() + 1));
        }
        csv.header.push_back(name);
      }
      csv.columns.resize(csv.header.size());
      csv.header_line = line_number;
      have_header = true;
      continue;
    }
    if (cells.size() != csv.header.size()) {
      throw fail(fmt::format("expected {} cells, got {}", csv.header.size(),
                             cells.size()));
    }
    for (std::size_t j = 0; j < cells.size(); ++j) {
      double value = 0.0;
      const char* begin = cells[j].data();
      const char* end = begin + cells[j].size();
      const auto [ptr, ec] = std::from_chars(begin, end, value);
      if (cells[j].empty() || ec != std::errc() || ptr != end ||
          !std::isfinite(value)) {
        throw fail(fmt::format("column {}: expected a finite number, got {}",
                               j + 1, Kind(cells[j])));
      }
      csv.columns[j].push_back(value);
    }
    csv.line_numbers.push_back(line_number);
  }
  if (!have_header) {
    throw CsvError(fmt::format("{}: expected a header row", source));
  }
  if (csv.rows() == 0) {
    throw CsvError(
        fmt::format("{}: expected at least one row after the header", source));
  }
  return csv;
}

NumericCsv ReadNumericCsv(const std::string& path) {
  std::string text;
  try {
    text = ReadTextFile(path, kMaxNumericCsvBytes, "CSV file");
  } catch (const TextFileError& error) {
    throw CsvError(error.what());
  }
  return ParseNumericCsv(text, path);
}

}  // namespace hbird
