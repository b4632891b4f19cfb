// Reads a scenario's `plugins:` list (field rule PluginListRule): each
// path, relative to the scenario file, loaded into the registry before the
// law is read, only with the registry's consent (laws/plugin_consent.h);
// every entry is checked before any is opened.
#ifndef HBIRD_SCENARIO_PLUGIN_LIST_READER_H_
#define HBIRD_SCENARIO_PLUGIN_LIST_READER_H_

#include <string>
#include <vector>

#include "hbird/scenario/field_rules.h"
#include "hbird/scenario/scenario_reader.h"

namespace hbird {

// One of the reader's Read overloads; ReadArchive finds it by
// argument-dependent lookup (PluginListRule is in namespace hbird).
void Read(Checker& c, const NodeRef& ref, PluginListRule,
          std::vector<std::string>* value);

}  // namespace hbird

#endif  // HBIRD_SCENARIO_PLUGIN_LIST_READER_H_
