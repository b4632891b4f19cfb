// The one-line error reading a scenario file gives ("" if it reads), for
// tests of the reader's messages.
#ifndef HBIRD_TESTS_SUPPORT_SCENARIO_ERROR_OF_H_
#define HBIRD_TESTS_SUPPORT_SCENARIO_ERROR_OF_H_

#include <string>
#include <vector>

#include "hbird/scenario/scenario_error.h"
#include "hbird/scenario/scenario_file.h"
#include "tests/support/test_support.h"

namespace hbird::testing {

inline std::string ScenarioErrorOf(
    const std::string& path, const std::vector<std::string>& overrides = {}) {
  try {
    LoadScenarioFile(path, BuiltinLaws(), overrides);
  } catch (const ScenarioError& error) {
    return error.what();
  }
  return "";
}

}  // namespace hbird::testing

#endif  // HBIRD_TESTS_SUPPORT_SCENARIO_ERROR_OF_H_
