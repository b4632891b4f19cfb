// Reads a YAML document into a validated Scenario by visiting the schema
// (scenario_schema.h): every key of every section checked against its rule,
// unknown and duplicate keys rejected, cross-field checks run where the
// table lists them. Errors are ScenarioError, one line (yaml_context.h).
#ifndef HBIRD_SCENARIO_SCENARIO_READER_H_
#define HBIRD_SCENARIO_SCENARIO_READER_H_

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "hbird/laws/law_registry.h"
#include "hbird/scenario/field_rules.h"
#include "hbird/scenario/scenario.h"
#include "hbird/scenario/yaml_context.h"

namespace hbird {

// What a cross-field check (scenario_schema.h) may ask: where each key the
// reader has looked up is (present or not), and the law registry.
class Checker {
 public:
  Checker(const ErrorContext& context, const LawRegistry& registry,
          LawRegistry* plugin_loader, std::filesystem::path scenario_dir)
      : context_(context),
        registry_(registry),
        plugin_loader_(plugin_loader),
        scenario_dir_(std::move(scenario_dir)) {}

  // The key at `path` as the reader found it; absent and unlocated if the
  // reader has not looked it up.
  NodeRef Ref(const std::string& path) const;
  void Record(const NodeRef& ref) { refs_[ref.path] = ref; }
  const std::map<std::string, NodeRef>& refs() const { return refs_; }

  [[noreturn]] void Fail(const NodeRef& ref, const std::string& message) const {
    context_.Fail(ref, message);
  }
  // Something to tell the user that is no error (Scenario::notes).
  void Note(std::string line) const { notes_.push_back(std::move(line)); }
  const std::vector<std::string>& notes() const { return notes_; }

  const ErrorContext& context() const { return context_; }
  const LawRegistry& registry() const { return registry_; }
  // Where reading `plugins:` loads laws; nullptr: they must be loaded.
  LawRegistry* plugin_loader() const { return plugin_loader_; }
  const std::filesystem::path& scenario_dir() const { return scenario_dir_; }

 private:
  const ErrorContext& context_;
  const LawRegistry& registry_;
  LawRegistry* plugin_loader_;
  std::filesystem::path scenario_dir_;
  std::map<std::string, NodeRef> refs_;
  mutable std::vector<std::string> notes_;  // checks are const; notes are not
};

// The number at `ref` by `rule` (finite unless the rule takes infinity);
// otherwise a one-line ScenarioError naming the key. Every reader of a
// number calls it (law_settings_reader.cc too).
double ReadNumber(const ErrorContext& context, const NodeRef& ref,
                  const NumberRule& rule);

// `root` must be a map. `source_name` names the file in messages; its
// directory resolves plant.model_file and its stem is the default name.
// Plugins the document lists are loaded into `plugin_loader` (normally
// `registry` itself); with nullptr they must already be in `registry`.
Scenario ReadScenario(const ErrorContext& context, const YAML::Node& root,
                      const std::string& source_name,
                      const LawRegistry& registry, LawRegistry* plugin_loader);

}  // namespace hbird

#endif  // HBIRD_SCENARIO_SCENARIO_READER_H_
