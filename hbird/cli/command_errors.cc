#include "hbird/cli/command_errors.h"

#include <ostream>

#include "hbird/base/error_kinds.h"
#include "hbird/base/exit_code.h"

namespace hbird {

void PrintError(std::ostream& err, std::string_view message) {
  err << kErrorPrefix << message << "\n";
}

int RunReportingErrors(std::ostream& err, int otherwise,
                       const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& error) {
    PrintError(err, error.what());
    return kExitBadInput;
  } catch (const RunError& error) {
    PrintError(err, error.what());
    return kExitRuntimeFailure;
  } catch (const std::exception& error) {
    PrintError(err, error.what());
    return otherwise;
  }
}

}  // namespace hbird
