#include "hbird/cli/schema_command.h"

#include <fmt/format.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <memory>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "hbird/base/exit_code.h"
#include "hbird/cli/command_set.h"
#include "hbird/scenario/scenario_keys.h"

namespace hbird {
namespace {

std::string EscapeCell(std::string text) {
  std::string out;
  for (char c : text) {
    if (c == '|')
      out += "\\|";
    else
      out += c;
  }
  return out;
}

// `text` in lines of at most `width` characters (a longer word stands
// alone), joined by a newline and `indent` spaces.
std::string Wrapped(const std::string& text, std::size_t width,
                    std::size_t indent) {
  std::istringstream words(text);
  std::string word, line, out;
  while (words >> word) {
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      out += line + "\n" + std::string(indent, ' ');
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  return out + line;
}

}  // namespace

int TerminalColumns() {
  winsize size{};
  if (isatty(STDOUT_FILENO) == 0 ||
      ioctl(STDOUT_FILENO, TIOCGWINSZ, &size) != 0) {
    return 0;
  }
  return size.ws_col;
}

void PrintSchema(std::ostream& out, bool markdown, int width) {
  const std::vector<SchemaKey> keys = ScenarioSchemaKeys();
  if (markdown) {
    out << "| key | type | default | unit | description |\n"
           "|---|---|---|---|---|\n";
    for (const SchemaKey& key : keys) {
      std::string description = key.description;
      if (!key.rule.empty()) description += " (" + key.rule + ")";
      out << fmt::format("| `{}` | {} | `{}` | {} | {} |\n", key.path,
                         EscapeCell(key.type), EscapeCell(key.default_value),
                         key.unit, EscapeCell(description));
    }
    return;
  }
  std::size_t path_width = 0;
  std::size_t type_width = 0;
  std::size_t default_width = 0;
  for (const SchemaKey& key : keys) {
    path_width = std::max(path_width, key.path.size());
    type_width = std::max(type_width, key.type.size());
    default_width = std::max(default_width, key.default_value.size());
  }
  default_width = std::min<std::size_t>(default_width, 24);
  // Where the description starts; on a narrow terminal it goes below.
  const std::size_t column = path_width + type_width + default_width + 17;
  constexpr std::size_t kMinDescriptionWidth = 30;
  const bool wrap = width > 0;
  const bool below =
      wrap && column + kMinDescriptionWidth > static_cast<std::size_t>(width);
  for (const SchemaKey& key : keys) {
    std::string description = key.description;
    if (!key.rule.empty()) description += " (" + key.rule + ")";
    if (below) {
      description = "\n    " + Wrapped(description,
                                       static_cast<std::size_t>(width) - 4, 4);
    } else if (wrap) {
      description = Wrapped(description,
                            static_cast<std::size_t>(width) - column, column);
    }
    out << fmt::format("{:<{}}  {:<{}}  {:<{}}  {:<9}  {}\n", key.path,
                       path_width, key.type, type_width, key.default_value,
                       default_width, key.unit.empty() ? "-" : key.unit,
                       description);
  }
}

void AddSchemaCommand(CommandSet& commands) {
  auto markdown = std::make_shared<bool>(false);
  CLI::App* command = commands.Add(
      "schema", "List every scenario key with its type, default and unit",
      [markdown](CommandContext& context) {
        PrintSchema(context.out, *markdown, *markdown ? 0 : TerminalColumns());
        return static_cast<int>(kExitOk);
      });
  command->add_flag("--markdown", *markdown, "As a Markdown table");
}

}  // namespace hbird
