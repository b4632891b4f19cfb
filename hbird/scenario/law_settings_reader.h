// Reads `law.settings` (field rule LawSettingsRule): each key's value as a
// number or a list of numbers, a word (a choice setting) as NaN holding its
// place. The keys themselves belong to the law: CheckLawSettings asks the
// registry after reading.
#ifndef HBIRD_SCENARIO_LAW_SETTINGS_READER_H_
#define HBIRD_SCENARIO_LAW_SETTINGS_READER_H_

#include <map>
#include <string>
#include <vector>

#include "hbird/scenario/field_rules.h"
#include "hbird/scenario/scenario_reader.h"

namespace hbird {

// One of the reader's Read overloads; ReadArchive finds it by
// argument-dependent lookup (LawSettingsRule is in namespace hbird).
void Read(Checker& c, const NodeRef& ref, LawSettingsRule,
          std::map<std::string, std::vector<double>>* value);

}  // namespace hbird

#endif  // HBIRD_SCENARIO_LAW_SETTINGS_READER_H_
