// The reader archive and one Read overload per field rule (an event's
// `set:` map, AssignmentsRule, is read in event_assignments_reader.cc, the
// `plugins:` list, PluginListRule, in plugin_list_reader.cc, and
// `law.settings`, LawSettingsRule, in law_settings_reader.cc).
#include "hbird/scenario/scenario_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string_view>
#include <utility>
#include <vector>

#include "hbird/laws/law_config.h"
#include "hbird/laws/plugin_loader.h"
#include "hbird/reference/reference_csv.h"
#include "hbird/scenario/event_assignments_reader.h"
#include "hbird/scenario/law_settings_reader.h"
#include "hbird/scenario/plugin_list_reader.h"
#include "hbird/scenario/scenario_limits.h"
#include "hbird/scenario/scenario_schema.h"
#include "hbird/scenario/shipped_files.h"
#include "hbird/scenario/yaml_scalars.h"

namespace hbird {

double ReadNumber(const ErrorContext& context, const NodeRef& ref,
                  const NumberRule& rule) {
  const std::optional<double> value = ParseDouble(ref.node);
  if (!value) {
    context.Fail(ref, fmt::format("expected {}, got {}", rule.expected,
                                  Describe(ref.node)));
  }
  const bool allowed_infinity =
      rule.infinity_ok && *value == std::numeric_limits<double>::infinity();
  if (!std::isfinite(*value) && !allowed_infinity) {
    context.Fail(ref, "expected a finite number, got " + Describe(ref.node));
  }
  if (!rule.ok(*value)) {
    context.Fail(ref, fmt::format("expected {}, got {}", rule.expected,
                                  Describe(ref.node)));
  }
  return *value;
}

namespace {

namespace fs = std::filesystem;

// --- One value per rule: absent keeps the default already in `value`. -----

void Read(const Checker& c, const NodeRef& ref, const NumberRule& rule,
          double* value) {
  if (ref.present) *value = ReadNumber(c.context(), ref, rule);
}

// Three numbers, or one for all three (every 3-vector key alike, in a file,
// in --set and in a sweep's values).
void Read(const Checker& c, const NodeRef& ref, const NumberRule& rule,
          Vec3* value) {
  if (!ref.present) return;
  if (ref.node.IsScalar()) {
    const double number = ReadNumber(c.context(), ref, rule);
    *value = {number, number, number};
    return;
  }
  if (!ref.node.IsSequence() || ref.node.size() != 3) {
    c.Fail(ref, fmt::format("expected a list of 3 numbers ({}) or one number "
                            "for all three, got {}",
                            rule.expected, Describe(ref.node)));
  }
  for (std::size_t i = 0; i < 3; ++i) {
    (*value)[i] = ReadNumber(c.context(),
                             NodeRef{true, ref.node[i], ref.node,
                                     fmt::format("{}[{}]", ref.path, i)},
                             rule);
  }
}

// A list of numbers of any length (none: empty).
void Read(const Checker& c, const NodeRef& ref, const NumberRule& rule,
          std::vector<double>* value) {
  if (!ref.present) return;
  if (!ref.node.IsSequence()) {
    c.Fail(ref, fmt::format("expected a list of numbers ({}), got {}",
                            rule.expected, Describe(ref.node)));
  }
  value->clear();
  for (std::size_t i = 0; i < ref.node.size(); ++i) {
    value->push_back(ReadNumber(c.context(),
                                NodeRef{true, ref.node[i], ref.node,
                                        fmt::format("{}[{}]", ref.path, i)},
                                rule));
  }
}

void Read(const Checker& c, const NodeRef& ref, const IntegerRule& rule,
          int* value) {
  if (!ref.present) return;
  const auto parsed = ParseInteger<long long>(ref.node);
  if (!parsed || *parsed < rule.low || *parsed > rule.high ||
      (rule.even && *parsed % 2 != 0)) {
    c.Fail(ref, fmt::format("expected {} in [{}, {}], got {}",
                            rule.even ? "an even integer" : "an integer",
                            rule.low, rule.high, Describe(ref.node)));
  }
  *value = static_cast<int>(*parsed);
}

void Read(const Checker& c, const NodeRef& ref, SeedRule,
          std::uint64_t* value) {
  if (!ref.present) return;
  const auto parsed = ParseInteger<std::uint64_t>(ref.node);
  if (!parsed) {
    c.Fail(ref, "expected an integer in [0, 2^64), got " + Describe(ref.node));
  }
  *value = *parsed;
}

void Read(const Checker& c, const NodeRef& ref, FlagRule, bool* value) {
  if (!ref.present) return;
  const std::optional<bool> parsed = ParseBool(ref.node);
  if (!parsed) {
    c.Fail(ref, "expected true or false, got " + Describe(ref.node));
  }
  *value = *parsed;
}

std::string ReadText(const Checker& c, const NodeRef& ref) {
  if (ref.node.IsNull()) return "";
  if (!ref.node.IsScalar()) {
    c.Fail(ref, "expected a string, got " + Describe(ref.node));
  }
  return ref.node.Scalar();
}

void Read(const Checker& c, const NodeRef& ref, const TextRule& rule,
          std::string* value) {
  if (!ref.present) return;
  *value = ReadText(c, ref);
  if (value->empty() && rule.empty_expected != nullptr) {
    c.Fail(ref, fmt::format("expected {}, got nothing", rule.empty_expected));
  }
}

// A number, or the word `reference` (nullopt): a tracking point's target.
void Read(const Checker& c, const NodeRef& ref, TargetRule,
          std::optional<double>* value) {
  if (!ref.present) return;
  if (ref.node.IsScalar() && !IsQuoted(ref.node) &&
      ref.node.Scalar() == "reference") {
    *value = std::nullopt;
    return;
  }
  constexpr NumberRule kTarget{"a number (rad) or reference", kAnyNumber.ok};
  *value = ReadNumber(c.context(), ref, kTarget);
}

// One of `names` exactly; returns its index.
std::size_t ReadChoice(const Checker& c, const NodeRef& ref,
                       const std::vector<std::string>& names) {
  if (ref.node.IsScalar()) {
    const auto it = std::find(names.begin(), names.end(), ref.node.Scalar());
    if (it != names.end()) return static_cast<std::size_t>(it - names.begin());
    c.Fail(ref, fmt::format("expected one of {}, got {} (did you mean '{}'?)",
                            JoinNames(names), Describe(ref.node),
                            NearestKey(ref.node.Scalar(), names)));
  }
  c.Fail(ref, fmt::format("expected one of {}, got {}", JoinNames(names),
                          Describe(ref.node)));
}

template <typename Enum>
void Read(const Checker& c, const NodeRef& ref, const ChoiceRule<Enum>& rule,
          Enum* value) {
  if (!ref.present) return;
  std::vector<std::string> names;
  for (const Choice<Enum>& choice : rule.choices) {
    names.emplace_back(choice.name);
  }
  *value = rule.choices[ReadChoice(c, ref, names)].value;
}

void Read(const Checker& c, const NodeRef& ref, const NameChoiceRule& rule,
          std::string* value) {
  if (!ref.present) return;
  const std::vector<std::string>& names = rule.names();
  *value = names[ReadChoice(c, ref, names)];
}

// Relative paths are relative to the scenario file, except on the command
// line (--set), where the shell's directory is what the user sees.
// A bare name not found there is looked up in hbird's model directories
// (shipped_files.h).
void Read(const Checker& c, const NodeRef& ref, const ModelFileRule& rule,
          std::string* value) {
  const std::string text =
      ref.present ? ReadText(c, ref) : std::string(rule.default_name);
  if (text.empty()) c.Fail(ref, "expected a file name, got nothing");
  *value = ResolveModelPath(text, c.scenario_dir(),
                            ref.present && c.context().FromOverride(ref));
}

void ReadTrialList(const Checker& c, const NodeRef& ref, int trials,
                   TrialListRule rule, std::vector<int>* value) {
  if (!ref.present) return;
  if (!ref.node.IsSequence() || ref.node.size() == 0) {
    c.Fail(ref, "expected a list of trial numbers (or last), got " +
                    Describe(ref.node));
  }
  value->clear();
  for (std::size_t i = 0; i < ref.node.size(); ++i) {
    const YAML::Node element = ref.node[i];
    if (element.IsScalar() && !IsQuoted(element) &&
        element.Scalar() == "last") {
      value->push_back(kLastTrial);
      continue;
    }
    const auto trial = ParseInteger<long long>(element);
    if (rule.events && element.IsScalar() && !IsQuoted(element) &&
        element.Scalar() == "events") {
      value->push_back(kEventTrials);
      continue;
    }
    if (!trial || *trial < 1 || *trial > trials) {
      c.Fail(
          NodeRef{true, element, ref.node, fmt::format("{}[{}]", ref.path, i)},
          fmt::format("expected a trial number in [1, {}]{}, got {}", trials,
                      rule.events ? ", last or events" : " or last",
                      Describe(element)));
    }
    value->push_back(static_cast<int>(*trial));
  }
}

// --- The archives --------------------------------------------------------

// The key names of a struct's table, in order.
class NameArchive {
 public:
  template <typename T, typename Rule>
  void Visit(const FieldSpec<T, Rule>& field) {
    names.emplace_back(field.name);
  }
  template <typename T>
  void Visit(const SectionSpec<T>& section) {
    names.emplace_back(section.name);
  }
  template <typename T>
  void Visit(const TypedListSpec<T>& list) {
    names.emplace_back(list.name);
  }
  template <typename T>
  void Visit(const ChannelTermsSpec<T>& channel) {
    names.emplace_back(channel.name);
  }
  template <typename T>
  void Visit(const SectionListSpec<T>& list) {
    names.emplace_back(list.name);
  }
  void Visit(const IgnoredSpec& ignored) { names.emplace_back(ignored.name); }
  template <typename T>
  void Check(T*, CheckFn<T>) {}

  std::vector<std::string> names;
};

template <typename T>
std::vector<std::string> KeyNames() {
  T scratch{};
  NameArchive archive;
  Serialize(&archive, &scratch);
  return archive.names;
}

class ReadArchive {
 public:
  ReadArchive(Checker* checker, const MapView* map, const Scenario* scenario)
      : checker_(checker), map_(map), scenario_(scenario) {}

  template <typename T, typename Rule>
  void Visit(const FieldSpec<T, Rule>& field) {
    Read(*checker_, Lookup(field.name), field.rule, field.value);
  }
  void Visit(const FieldSpec<std::vector<int>, TrialListRule>& field) {
    ReadTrialList(*checker_, Lookup(field.name), scenario_->trials, field.rule,
                  field.value);
  }

  template <typename T>
  void Visit(const SectionSpec<T>& section) {
    ReadSection(Lookup(section.name), section.value, KeyNames<T>());
  }

  // Each element's `type` decides which keys it may have.
  void Visit(const TypedListSpec<DisturbanceSettings>& list) {
    const NodeRef ref = Lookup(list.name);
    list.value->clear();
    if (!ref.present || ref.node.IsNull()) return;
    ForEachMap(
        ref, "a list of disturbances", "a map with a 'type'",
        [&](const NodeRef& element, std::size_t) {
          const YAML::Node type = element.node["type"];
          if (!type.IsDefined()) {
            checker_->Fail(element,
                           fmt::format("missing key 'type' (one of {})",
                                       JoinNames(DisturbanceTypeNames())));
          }
          DisturbanceSettings settings;
          Read(
              *checker_,
              NodeRef{true, type, element.node, JoinPath(element.path, "type")},
              NameChoiceRule{&DisturbanceTypeNames}, &settings.type);
          ReadSection(element, &settings, DisturbanceKeys(settings.type));
          list.value->push_back(std::move(settings));
        });
  }

  // A map (one term) or a list of maps (their sum).
  void Visit(const ChannelTermsSpec<ChannelReference>& channel) {
    const NodeRef ref = Lookup(channel.name);
    if (!ref.present || ref.node.IsNull()) return;
    channel.value->terms.clear();
    if (ref.node.IsMap()) {
      channel.value->terms.push_back(ReadTerm(ref, channel.name));
      DropZeroTerms(channel.value);
      return;
    }
    ForEachMap(
        ref, "a reference term (a map with a 'type') or a list of them",
        "a map with a 'type'", [&](const NodeRef& element, std::size_t) {
          channel.value->terms.push_back(ReadTerm(element, channel.name));
        });
    DropZeroTerms(channel.value);
  }

  // A zero term adds nothing: the channel holds only the others, so
  // `{type: zero}` and no key read the same (and emit the same).
  static void DropZeroTerms(ChannelReference* channel) {
    std::erase_if(channel->terms, [](const ReferenceTerm& term) {
      return term.type == ReferenceType::kZero;
    });
  }

  // A list of maps of one kind (a channel's tracking points or windows):
  // each element read by its Serialize, its required keys present.
  template <typename T>
  void Visit(const SectionListSpec<T>& list) {
    const NodeRef ref = Lookup(list.name);
    list.value->clear();
    if (!ref.present || ref.node.IsNull()) return;
    const std::vector<std::string> keys = KeyNames<T>();
    ForEachMap(
        ref, "a list of maps with " + JoinNames(keys),
        "a map with " + JoinNames(keys),
        [&](const NodeRef& element, std::size_t) {
          for (const char* required : RequiredKeys(static_cast<T*>(nullptr))) {
            if (!element.node[required].IsDefined()) {
              checker_->Fail(element,
                             fmt::format("missing key '{}'", required));
            }
          }
          T value;
          ReadSection(element, &value, keys);
          list.value->push_back(std::move(value));
        });
  }
  static std::vector<const char*> RequiredKeys(TrackingPoint*) {
    return {"t_s"};
  }
  static std::vector<const char*> RequiredKeys(TrackingWindow*) {
    return {"from_s", "to_s"};
  }

  void Visit(const SectionListSpec<EventSettings>& list) {
    const NodeRef ref = Lookup(list.name);
    list.value->clear();
    if (!ref.present || ref.node.IsNull()) return;
    ForEachMap(
        ref, "a list of events (maps with from_trial and set)",
        "a map with from_trial and set",
        [&](const NodeRef& element, std::size_t i) {
          EventSettings event;
          ReadSection(element, &event, KeyNames<EventSettings>());
          if (event.name.empty()) event.name = fmt::format("event {}", i + 1);
          const int trials = scenario_->trials;
          if (event.from_trial > trials) {
            checker_->Fail(
                checker_->Ref(JoinPath(element.path, "from_trial")),
                fmt::format("expected a trial in [1, trials = {}], got {}",
                            trials, event.from_trial));
          }
          if (event.to_trial != 0 &&
              (event.to_trial < event.from_trial || event.to_trial > trials)) {
            checker_->Fail(
                checker_->Ref(JoinPath(element.path, "to_trial")),
                fmt::format(
                    "expected 0 (to the end) or a trial in [from_trial = "
                    "{}, trials = {}], got {}",
                    event.from_trial, trials, event.to_trial));
          }
          if (event.set.empty() && !event.reset_law) {
            checker_->Fail(element,
                           "an event must set a key or reset the law "
                           "(it has neither set nor reset_law: true)");
          }
          list.value->push_back(std::move(event));
        });
  }

  void Visit(const IgnoredSpec& ignored) { Lookup(ignored.name); }

  template <typename T>
  void Check(T* object, CheckFn<T> check) {
    check(object, *checker_);
  }

 private:
  // Calls `read(element, i)` for each element of the list `ref`, each
  // checked to be a map; `list` and `map` say what was expected.
  template <typename ReadElement>
  void ForEachMap(const NodeRef& ref, const std::string& list,
                  const std::string& map, ReadElement read) {
    if (!ref.node.IsSequence()) {
      checker_->Fail(
          ref, fmt::format("expected {}, got {}", list, Describe(ref.node)));
    }
    for (std::size_t i = 0; i < ref.node.size(); ++i) {
      const NodeRef element{true, ref.node[i], ref.node,
                            fmt::format("{}[{}]", ref.path, i)};
      if (!element.node.IsMap()) {
        checker_->Fail(element, fmt::format("expected {}, got {}", map,
                                            Describe(element.node)));
      }
      read(element, i);
    }
  }

  NodeRef Lookup(std::string_view name) {
    NodeRef ref = map_->Get(std::string(name));
    checker_->Record(ref);
    return ref;
  }

  template <typename T>
  void ReadSection(const NodeRef& ref, T* value,
                   std::vector<std::string> keys) {
    const MapView map(checker_->context(), ref, std::move(keys));
    ReadArchive child(checker_, &map, scenario_);
    Serialize(&child, value);
  }

  // The term's type decides its keys; then the term is checked as a whole
  // and a csv term's file read (relative to the scenario file).
  ReferenceTerm ReadTerm(const NodeRef& element, std::string_view channel) {
    ReferenceTerm term;
    const YAML::Node type = element.node["type"];
    if (type.IsDefined()) {
      Read(*checker_,
           NodeRef{true, type, element.node, JoinPath(element.path, "type")},
           ChoiceRule<ReferenceType>{kReferenceTypeChoices}, &term.type);
    }
    ReadSection(element, &term, ReferenceKeys(term.type));
    const auto at = [&](std::string_view key) {
      const YAML::Node node = element.node[std::string(key)];
      return NodeRef{node.IsDefined(), node.IsDefined() ? node : element.node,
                     element.node, JoinPath(element.path, std::string(key))};
    };
    if (term.type == ReferenceType::kCsv) {
      if (term.column.empty()) term.column = std::string(channel);
      fs::path file(term.file);
      if (file.is_relative()) file = checker_->scenario_dir() / file;
      ReferenceCsv csv;
      try {
        csv = ReadReferenceCsv(file.lexically_normal().string());
      } catch (const CsvError& error) {
        checker_->Fail(at("file"), error.what());
      }
      if (!term.file_sha256.empty() && term.file_sha256 != csv.sha256) {
        checker_->Fail(at("file_sha256"),
                       fmt::format("the file's SHA-256 is {}: it changed "
                                   "since this scenario was written",
                                   csv.sha256));
      }
      const auto column = csv.columns_rad.find(term.column);
      if (column == csv.columns_rad.end()) {
        // Its own column names are not repeated: they are the file's text.
        checker_->Fail(at(term.column == channel ? "file" : "column"),
                       fmt::format("expected a column {}_rad or {}_deg in {} "
                                   "(it has {} angle columns, none of them {})",
                                   term.column, term.column, file.string(),
                                   csv.columns_rad.size(), term.column));
      }
      term.file = file.lexically_normal().string();
      term.file_sha256 = csv.sha256;
      term.times_s = csv.times_s;
      term.values_rad = column->second;
    }
    if (const auto problem = CheckReferenceTerm(term)) {
      checker_->Fail(at(problem->key), problem->message);
    }
    return term;
  }

  Checker* checker_;
  const MapView* map_;
  const Scenario* scenario_;
};

// Every key present, and each element of a list, with where it was written
// (Scenario::notes.where).
void RecordLocations(const Checker& checker, Scenario* scenario) {
  const ErrorContext& context = checker.context();
  for (const auto& [path, ref] : checker.refs()) {
    if (!ref.present || path.empty()) continue;
    scenario->notes.where[path] =
        context.Locate(ref.node, path, ref.key, /*with_path=*/false);
    if (!ref.node.IsSequence()) continue;
    for (std::size_t i = 0; i < ref.node.size(); ++i) {
      const std::string element = fmt::format("{}[{}]", path, i);
      scenario->notes.where[element] =
          context.Locate(ref.node[i], element, ref.node, /*with_path=*/false);
    }
  }
}

}  // namespace

NodeRef Checker::Ref(const std::string& path) const {
  if (const auto it = refs_.find(path); it != refs_.end()) return it->second;
  return NodeRef{false, YAML::Node(), YAML::Node(), path};
}

Scenario ReadScenario(const ErrorContext& context, const YAML::Node& root,
                      const std::string& source_name,
                      const LawRegistry& registry, LawRegistry* plugin_loader) {
  const fs::path source_path(source_name);
  Checker checker(context, registry, plugin_loader, source_path.parent_path());
  const NodeRef root_ref{true, root, YAML::Node(), ""};
  checker.Record(root_ref);
  const MapView map(context, root_ref, KeyNames<Scenario>());
  Scenario scenario;
  scenario.source_file = source_name;
  scenario.name = source_path.stem().string();
  ReadArchive archive(&checker, &map, &scenario);
  Serialize(&archive, &scenario);
  scenario.notes.lines = checker.notes();
  RecordLocations(checker, &scenario);
  CheckScenarioLimits(scenario);  // sizes, before anything is allocated
  return scenario;
}

}  // namespace hbird
