// Any invalid scenario or sweep file: what() is one line, ready to print
// ("FILE:LINE:COL: key.path: what was expected, got what", or "--set A: ...").
#ifndef HBIRD_SCENARIO_SCENARIO_ERROR_H_
#define HBIRD_SCENARIO_SCENARIO_ERROR_H_

#include <stdexcept>

#include "hbird/base/error_kinds.h"

namespace hbird {

class ScenarioError : public InputError {
 public:
  using InputError::InputError;
};

}  // namespace hbird

#endif  // HBIRD_SCENARIO_SCENARIO_ERROR_H_
