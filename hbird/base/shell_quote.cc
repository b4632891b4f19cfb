#include "hbird/base/shell_quote.h"

namespace hbird {

std::string ShellQuote(std::string_view word) {
  const bool safe =
      !word.empty() && word.find_first_not_of(
                           "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuv"
                           "wxyz0123456789-_./=:,+@%") == std::string::npos;
  if (safe) return std::string(word);
  std::string out = "'";
  for (char c : word)
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string ShellCommand(const std::vector<std::string>& words) {
  std::string command;
  for (const std::string& word : words) {
    command += (command.empty() ? "" : " ") + ShellQuote(word);
  }
  return command;
}

}  // namespace hbird
