#include "hbird/laws/law_registry.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "hbird/laws/constrained_norm_optimal_law.h"
#include "hbird/laws/d_type_law.h"
#include "hbird/laws/gradient_law.h"
#include "hbird/laws/gradient_optimal_law.h"
#include "hbird/laws/norm_optimal_law.h"
#include "hbird/laws/p_type_law.h"
#include "hbird/laws/pd_type_law.h"

namespace hbird {

LawRegistry LawRegistry::Builtin() {
  LawRegistry registry;
  // The one list of the laws hbird ships, in the paper's order.
  registry.Register(LawInfoOf<PTypeLaw>());
  registry.Register(LawInfoOf<DTypeLaw>());
  registry.Register(LawInfoOf<PdTypeLaw>());
  registry.Register(LawInfoOf<GradientLaw>());
  registry.Register(LawInfoOf<GradientOptimalLaw>());
  registry.Register(LawInfoOf<NormOptimalLaw>());
  registry.Register(LawInfoOf<ConstrainedNormOptimalLaw>());
  return registry;
}

void LawRegistry::Register(LawInfo info) {
  if (info.name.empty() || !info.create) {
    throw std::invalid_argument(
        "law registry: a law needs a name and a factory");
  }
  std::vector<std::string> names = info.aliases;
  names.insert(names.begin(), info.name);
  for (const std::string& name : names) {
    if (const LawInfo* taken = Find(name)) {
      throw std::invalid_argument("law registry: a law named '" + name +
                                  "' is already registered (" + taken->origin +
                                  ")");
    }
  }
  laws_.push_back(std::move(info));
}

void LawRegistry::RegisterPlugin(PluginRecord record,
                                 std::vector<LawInfo> laws) {
  // Names and aliases alike: a scenario writes either.
  std::vector<std::string> seen;
  for (const LawInfo& law : laws) {
    std::vector<std::string> names = law.aliases;
    names.insert(names.begin(), law.name);
    for (const std::string& name : names) {
      const std::string what =
          (name == law.name ? "law '" : "law '" + law.name + "': alias '") +
          name + "'";
      if (const LawInfo* taken = Find(name)) {
        throw ConfigError(
            record.path + ": " + what + " clashes with the " +
            (taken->origin == "built-in" ? std::string("built-in law ")
                                         : "law ") +
            "'" + taken->name + "'" +
            (taken->origin == "built-in" ? std::string()
                                         : " in " + taken->origin));
      }
      if (std::find(seen.begin(), seen.end(), name) != seen.end()) {
        throw ConfigError(record.path + ": registers the name '" + name +
                          "' twice");
      }
      seen.push_back(name);
    }
  }
  for (LawInfo& info : laws) {
    record.law_names.push_back(info.name);
    info.origin = record.path;
    Register(std::move(info));
  }
  plugins_.push_back(std::move(record));
}

const PluginRecord* LawRegistry::FindPlugin(
    const std::string& absolute_path) const {
  for (const PluginRecord& plugin : plugins_) {
    if (plugin.path == absolute_path) return &plugin;
  }
  return nullptr;
}

const LawInfo* LawRegistry::Find(const std::string& name) const {
  for (const LawInfo& info : laws_) {
    if (info.name == name) return &info;
    for (const std::string& alias : info.aliases) {
      if (alias == name) return &info;
    }
  }
  return nullptr;
}

std::unique_ptr<LearningLaw> LawRegistry::Create(
    const std::string& name,
    const std::map<std::string, std::vector<double>>& settings,
    int num_channels) const {
  const LawInfo* info = Find(name);
  if (info == nullptr) {
    std::vector<std::string> names;
    std::string known;
    for (const LawInfo& law : laws_) {
      names.push_back(law.name);
      known += (known.empty() ? "" : ", ") + law.name;
    }
    std::string message = "law.name: unknown law '" + name + "'";
    if (!names.empty()) {
      message += " (did you mean '" + NearestKey(name, names) + "'?)";
    }
    throw ConfigError(message +
                      "; known: " + (known.empty() ? "(none)" : known));
  }
  const LawConfig config(info->settings, settings, num_channels);
  return info->create(config);
}

}  // namespace hbird
