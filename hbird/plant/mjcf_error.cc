#include "hbird/plant/mjcf_error.h"

#include <fmt/format.h>

#include <cctype>
#include <regex>

namespace hbird {
namespace {

constexpr std::size_t kMaxDetail = 200;

std::string Collapse(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const bool space = std::isspace(static_cast<unsigned char>(c)) ||
                       std::iscntrl(static_cast<unsigned char>(c));
    if (space) {
      if (!out.empty() && out.back() != ' ') out += ' ';
    } else {
      out += c;
    }
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

}  // namespace

std::string OneLineMjcfError(const std::string& file,
                             const std::string& error) {
  // The line: tinyxml2's "Line number=N" or the schema's "line N".
  std::string line;
  std::smatch match;
  static const std::regex kLine(R"((?:Line number=|[Ll]ine )(\d+))");
  if (std::regex_search(error, match, kLine)) line = match[1];

  // What: the first line that says something beyond the boilerplate.
  static const std::regex kTinyXml(
      R"(^(?:XML parse error \d+:\s*)?Error=(XML_\w+) ErrorID=\d+ \(0x[0-9a-f]+\) Line number=\d+:?\s*)");
  std::string what = error;
  if (std::regex_search(error, match, kTinyXml)) {
    what = match[1].str() + " " + match.suffix().str();
  }
  const std::size_t newline = what.find_first_of("\r\n");
  std::string first = Collapse(what.substr(0, newline));
  if (first.empty() || first.back() == ':') {
    first = Collapse(what);  // "Schema violation:\n\nElement ..." reads whole
  }
  if (first.empty()) first = "unknown error";
  if (first.size() > kMaxDetail) first = first.substr(0, kMaxDetail) + "...";
  return line.empty()
             ? fmt::format("{}: cannot load MJCF: {}", file, first)
             : fmt::format("{}:{}: cannot load MJCF: {}", file, line, first);
}

}  // namespace hbird
