// What a learning law tells the user and the scenario reader about itself:
// its name, a one-line summary and the settings it accepts. Every law class
// (built in or in a plugin) has `static LawDescription Info()`.
#ifndef HBIRD_LAWS_LAW_DESCRIPTION_H_
#define HBIRD_LAWS_LAW_DESCRIPTION_H_

#include <string>
#include <vector>

#include "hbird/laws/law_config.h"

namespace hbird {

struct LawDescription {
  std::string name;     // as written in scenarios, e.g. "norm-optimal"
  std::string summary;  // one line, with the paper's equation number
  std::vector<SettingSpec> settings;
  // Other names a scenario may use for it (the paper's, e.g. "G-ILC"); the
  // resolved scenario writes `name`.
  std::vector<std::string> aliases = {};
  // True for a law that honours input limits inside its update (it reads
  // them from the TaskLiftedModel it is reset with, ilc/task_lifted_model.h):
  // a campaign then gives it the plant's torque authority about hover.
  bool uses_input_limits = false;
};

}  // namespace hbird

#endif  // HBIRD_LAWS_LAW_DESCRIPTION_H_
