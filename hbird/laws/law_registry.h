// The learning laws a run can use, selected by name in a scenario: the
// built-in ones (one list, in law_registry.cc) plus those of loaded plugins
// (plugin_loader.h). Built once at start-up and passed to the scenario
// reader, the campaign and the sweep; nothing else names a law.
#ifndef HBIRD_LAWS_LAW_REGISTRY_H_
#define HBIRD_LAWS_LAW_REGISTRY_H_

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "hbird/laws/law_config.h"
#include "hbird/laws/law_description.h"
#include "hbird/laws/learning_law.h"
#include "hbird/laws/plugin_consent.h"

namespace hbird {

struct LawInfo : LawDescription {
  std::function<std::unique_ptr<LearningLaw>(const LawConfig&)> create;
  std::string origin = "built-in";  // or the plugin file that provides it
};

// The LawInfo of a law class T with `static LawDescription Info()` and a
// constructor from its LawConfig.
template <typename T>
LawInfo LawInfoOf() {
  LawInfo info;
  static_cast<LawDescription&>(info) = T::Info();
  info.create = [](const LawConfig& config) -> std::unique_ptr<LearningLaw> {
    return std::make_unique<T>(config);
  };
  return info;
}

// A loaded plugin file, for provenance.
struct PluginRecord {
  std::string path;    // absolute, normalised
  std::string sha256;  // of the file's bytes
  std::vector<std::string> law_names;
};

class LawRegistry {
 public:
  // Every law hbird ships (the one place they are listed).
  static LawRegistry Builtin();

  // Throws std::invalid_argument if the name is taken (naming who has it).
  void Register(LawInfo info);
  // Registers a plugin's laws all or none: throws ConfigError if any name or
  // alias is taken or repeated.
  void RegisterPlugin(PluginRecord record, std::vector<LawInfo> laws);
  // By name or alias (LawDescription::aliases); nullptr if unknown.
  const LawInfo* Find(const std::string& name) const;
  // nullptr if no plugin was loaded from `absolute_path`.
  const PluginRecord* FindPlugin(const std::string& absolute_path) const;
  // Throws ConfigError "law.name: unknown law 'x' (did you mean 'y'?)...".
  std::unique_ptr<LearningLaw> Create(
      const std::string& name,
      const std::map<std::string, std::vector<double>>& settings,
      int num_channels) const;
  const std::vector<LawInfo>& laws() const { return laws_; }
  const std::vector<PluginRecord>& plugins() const { return plugins_; }
  // Whether plugins a file names may be loaded into this registry (the
  // scenario reader asks before it opens any); refused unless set.
  const PluginConsent& consent() const { return consent_; }
  void set_consent(PluginConsent consent) { consent_ = std::move(consent); }

 private:
  PluginConsent consent_;
  std::vector<LawInfo> laws_;
  std::vector<PluginRecord> plugins_;
};

}  // namespace hbird

#endif  // HBIRD_LAWS_LAW_REGISTRY_H_
