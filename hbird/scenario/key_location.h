// Messages about a value of a scenario found wrong after reading (once the
// model is compiled, the reference sampled, G lifted): one line that starts
// where the key was written, "FILE:LINE:COL: key: ..." or
// "--set ASSIGNMENT: key: ...", as the reader's own messages do.
#ifndef HBIRD_SCENARIO_KEY_LOCATION_H_
#define HBIRD_SCENARIO_KEY_LOCATION_H_

#include <string>

#include "hbird/scenario/scenario.h"

namespace hbird {

// "WHERE: path: message". WHERE is the key's place (Scenario::notes.where;
// an element "a[1]" falls back to its list "a"); a key left at its default
// is blamed on the file alone, the message saying so.
std::string KeyMessage(const Scenario& scenario, const std::string& path,
                       const std::string& message);

// Throws ScenarioError(KeyMessage(...)).
[[noreturn]] void FailAtKey(const Scenario& scenario, const std::string& path,
                            const std::string& message);

}  // namespace hbird

#endif  // HBIRD_SCENARIO_KEY_LOCATION_H_
