#include "hbird/reference/reference_csv.h"

#include <fmt/format.h>

#include <numbers>
#include <string_view>

namespace hbird {
namespace {

bool EndsWith(std::string_view text, std::string_view suffix) {
  return text.size() > suffix.size() &&
         text.substr(text.size() - suffix.size()) == suffix;
}

ReferenceCsv FromTable(const NumericCsv& table) {
  const auto fail = [&](int line, const std::string& what) {
    return CsvError(fmt::format("{}:{}: {}", table.source, line, what));
  };
  const int header_line = table.header_line;
  if (table.header[0] != "t_s" && table.header[0] != "time_s") {
    throw fail(header_line,
               "column 1: expected the name t_s or time_s in the header");
  }
  if (table.header.size() < 2) {
    throw fail(header_line,
               "expected at least one angle column after the time");
  }
  ReferenceCsv csv;
  csv.sha256 = table.sha256;
  csv.times_s = table.columns[0];
  for (std::size_t i = 1; i < csv.times_s.size(); ++i) {
    if (!(csv.times_s[i] > csv.times_s[i - 1])) {
      throw fail(table.line_numbers[i],
                 fmt::format("expected increasing times, got {} after {}",
                             csv.times_s[i], csv.times_s[i - 1]));
    }
  }
  for (std::size_t j = 1; j < table.header.size(); ++j) {
    const std::string& name = table.header[j];
    double scale = 1.0;
    if (EndsWith(name, "_deg")) {
      scale = std::numbers::pi / 180.0;
    } else if (!EndsWith(name, "_rad")) {
      throw fail(header_line,
                 fmt::format("column {}: expected a name ending in _rad or "
                             "_deg in the header",
                             j + 1));
    }
    const std::string channel = name.substr(0, name.size() - 4);
    if (csv.columns_rad.count(channel) != 0) {
      throw fail(header_line,
                 fmt::format("column {}: expected a channel no earlier column "
                             "has (the same name with _rad and _deg?)",
                             j + 1));
    }
    std::vector<double>& values = csv.columns_rad[channel];
    for (double v : table.columns[j]) values.push_back(v * scale);
  }
  return csv;
}

}  // namespace

ReferenceCsv ParseReferenceCsv(const std::string& text,
                               const std::string& source_name) {
  return FromTable(ParseNumericCsv(text, source_name));
}

ReferenceCsv ReadReferenceCsv(const std::string& path) {
  return FromTable(ReadNumericCsv(path));
}

}  // namespace hbird
