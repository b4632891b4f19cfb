// A word as a POSIX shell reads it back unchanged: as it is when it holds
// only safe characters, else single-quoted. For the command lines hbird
// prints for a person to paste (report re-run commands, sweep resume).
#ifndef HBIRD_BASE_SHELL_QUOTE_H_
#define HBIRD_BASE_SHELL_QUOTE_H_

#include <string>
#include <string_view>
#include <vector>

namespace hbird {

std::string ShellQuote(std::string_view word);

// The words quoted and joined by spaces.
std::string ShellCommand(const std::vector<std::string>& words);

}  // namespace hbird

#endif  // HBIRD_BASE_SHELL_QUOTE_H_
