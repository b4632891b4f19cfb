#include "hbird/scenario/plugin_list_reader.h"

#include <fmt/format.h>

#include <exception>
#include <filesystem>
#include <utility>

#include "hbird/laws/plugin_consent.h"
#include "hbird/laws/plugin_loader.h"
#include "hbird/scenario/yaml_scalars.h"

namespace hbird {

namespace fs = std::filesystem;

// Each path (relative to the scenario file) loaded into the registry before
// the law is read; the value becomes every plugin the registry then holds
// (--plugin ones too), so the resolved scenario runs again on its own.
// Opening a library runs its code: unless the registry's consent allows
// plugins named by files, each entry must already be loaded (--plugin),
// and every entry is checked before any is opened.
void Read(Checker& c, const NodeRef& ref, PluginListRule,
          std::vector<std::string>* value) {
  if (ref.present && !ref.node.IsNull()) {
    if (!ref.node.IsSequence()) {
      c.Fail(ref,
             "expected a list of plugin file paths, got " + Describe(ref.node));
    }
    std::vector<std::pair<NodeRef, std::string>> entries;
    for (std::size_t i = 0; i < ref.node.size(); ++i) {
      const NodeRef entry{true, ref.node[i], ref.node,
                          fmt::format("{}[{}]", ref.path, i)};
      if (!entry.node.IsScalar() || entry.node.Scalar().empty()) {
        c.Fail(entry,
               "expected a plugin file path, got " + Describe(entry.node));
      }
      const fs::path text(entry.node.Scalar());
      const fs::path path =
          text.is_absolute() ? text : fs::absolute(c.scenario_dir() / text);
      entries.emplace_back(entry, path.lexically_normal().string());
    }
    for (const auto& [entry, normal] : entries) {
      if (c.registry().FindPlugin(normal) != nullptr) continue;
      if (c.plugin_loader() == nullptr) {
        c.Fail(entry, normal + ": plugin not loaded");
      }
      const PluginConsent& consent = c.plugin_loader()->consent();
      if (!consent.allow_named_by_files) {
        c.Fail(entry, fmt::format("{}: this file names a law plugin, a "
                                  "library whose code would run; not opened "
                                  "without your consent ({})",
                                  normal, consent.how_to_allow));
      }
    }
    for (const auto& [entry, normal] : entries) {
      if (c.plugin_loader() == nullptr) continue;
      try {
        LoadLawPlugin(normal, *c.plugin_loader());
      } catch (const std::exception& error) {
        c.Fail(entry, error.what());
      }
    }
  }
  value->clear();
  for (const PluginRecord& plugin : c.registry().plugins()) {
    value->push_back(plugin.path);
  }
}

}  // namespace hbird
