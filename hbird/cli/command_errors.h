// The command boundary: where an exception becomes one line on stderr and
// the exit code the README documents (base/exit_code.h).
#ifndef HBIRD_CLI_COMMAND_ERRORS_H_
#define HBIRD_CLI_COMMAND_ERRORS_H_

#include <exception>
#include <functional>
#include <iosfwd>
#include <string_view>

#include "hbird/base/error_kinds.h"

namespace hbird {

// The command line asks for something impossible (an option out of range,
// options that contradict each other): bad input, exit 1.
class UsageError : public InputError {
 public:
  using InputError::InputError;
};

inline constexpr const char* kErrorPrefix = "hbird: error: ";

// "hbird: error: <message>" and a newline on `err`.
void PrintError(std::ostream& err, std::string_view message);

// Runs `body` and returns its exit code. If it throws, prints the error
// once (PrintError) and returns by the error's kind (base/error_kinds.h):
// kExitBadInput for an InputError, kExitRuntimeFailure for a RunError, and
// `otherwise` for any other exception (kExitBadInput where everything
// `body` does is checking input, kExitRuntimeFailure where it runs).
int RunReportingErrors(std::ostream& err, int otherwise,
                       const std::function<int()>& body);

}  // namespace hbird

#endif  // HBIRD_CLI_COMMAND_ERRORS_H_
