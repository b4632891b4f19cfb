// Loads a learning-law plugin (a shared library exporting
// hbird_register_laws, plugin_abi.h) and adds its laws to a registry.
#ifndef HBIRD_LAWS_PLUGIN_LOADER_H_
#define HBIRD_LAWS_PLUGIN_LOADER_H_

#include <string>

#include "hbird/laws/law_registry.h"

namespace hbird {

// Loads `path` (made absolute) into `registry`, all its laws or none.
// Loading the same file again does nothing. Reads tables of plugin ABI
// version 1 and 2 (plugin_abi.h, docs/plugins.md). Throws ConfigError, one
// line starting with the path: file missing, not a shared library, no
// registration function, a newer ABI version (both given), a law table that
// is incomplete or malformed, or a law name or alias already registered.
void LoadLawPlugin(const std::string& path, LawRegistry& registry);

}  // namespace hbird

#endif  // HBIRD_LAWS_PLUGIN_LOADER_H_
