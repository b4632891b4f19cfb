// "unknown command 'rnu'; did you mean 'run'?": the nearest subcommand or
// option to a misspelled one, for the parse-error line of `hbird`. Knows
// nothing of the parser: hbird_main.cc lists the words CLI11 knows.
#ifndef HBIRD_CLI_COMMAND_SUGGESTIONS_H_
#define HBIRD_CLI_COMMAND_SUGGESTIONS_H_

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace hbird {

struct CommandWords {
  std::vector<std::string> global_options;  // --help, --version, ...
  // Subcommand -> its options, as typed ("--render", "-q").
  std::map<std::string, std::vector<std::string>> commands;
};

// The first word of `arguments` (argv without the program) that is neither
// a known subcommand in command position nor a known option of that
// subcommand, as one line with the nearest known word when it is close
// (an edit distance of at most a third of its length, and at least 2);
// nullopt when every word is known (the parser's own message stands).
// Words after "--", option values and negative numbers are not options.
std::optional<std::string> MisspelledWord(
    const CommandWords& words, const std::vector<std::string>& arguments);

}  // namespace hbird

#endif  // HBIRD_CLI_COMMAND_SUGGESTIONS_H_
