// `hbird schema` on a terminal: wrapped to its width without losing or
// reordering a word; unwrapped (one key a line) when not a terminal.
#include "hbird/cli/schema_command.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

namespace hbird {
namespace {

std::vector<std::string> SchemaWords(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string word; in >> word;) words.push_back(word);
  return words;
}

std::vector<std::string> SchemaLines(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string SchemaText(int width) {
  std::ostringstream out;
  PrintSchema(out, /*markdown=*/false, width);
  return out.str();
}

TEST(SchemaCommandTest, WrapsDescriptionsToTheTerminalKeepingEveryWord) {
  const std::string flat = SchemaText(0);
  for (int width : {80, 120, 240}) {
    const std::string wrapped = SchemaText(width);
    EXPECT_EQ(SchemaWords(wrapped), SchemaWords(flat)) << width;
    for (const std::string& line : SchemaLines(wrapped)) {
      // Description lines fit (a word too long to break stands alone); on
      // a narrow terminal the key's own columns may not, and the
      // description goes below them.
      if (line.front() == ' ' && static_cast<int>(line.size()) > width) {
        EXPECT_EQ(SchemaWords(line).size(), 1u) << width << ": " << line;
      }
    }
  }
  for (const std::string& line : SchemaLines(SchemaText(240))) {
    EXPECT_LE(line.size(), 240u) << line;
  }
}

TEST(SchemaCommandTest, WithoutATerminalEveryKeyIsOneLine) {
  const std::string flat = SchemaText(0);
  const std::vector<std::string> lines = SchemaLines(flat);
  EXPECT_GT(lines.size(), 100u);
  EXPECT_TRUE(std::any_of(lines.begin(), lines.end(), [](const auto& line) {
    return line.size() > 200;  // long descriptions stay on their key's line
  }));
  EXPECT_GT(SchemaLines(SchemaText(80)).size(), lines.size());
}

}  // namespace
}  // namespace hbird
