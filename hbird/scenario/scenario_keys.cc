#include "hbird/scenario/scenario_keys.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "hbird/scenario/scenario_emitter.h"
#include "hbird/scenario/scenario_schema.h"
#include "hbird/scenario/yaml_scalars.h"

namespace hbird {
namespace {

struct TypeAndRule {
  std::string type;
  std::string rule;
};

TypeAndRule TypeOf(const NumberRule& rule, const double*) {
  return {"number", rule.expected};
}
TypeAndRule TypeOf(const NumberRule& rule, const Vec3*) {
  return {"list of 3 numbers",
          std::string(rule.expected) + "; one number sets all three"};
}
TypeAndRule TypeOf(const NumberRule& rule, const std::vector<double>*) {
  return {"list of numbers", rule.expected};
}
TypeAndRule TypeOf(const IntegerRule& rule, const int*) {
  return {"integer", fmt::format("{} in [{}, {}]",
                                 rule.even ? "an even integer" : "an integer",
                                 rule.low, rule.high)};
}
TypeAndRule TypeOf(TargetRule, const std::optional<double>*) {
  return {"number or word", "a number, or reference: r(t_s)"};
}
TypeAndRule TypeOf(SeedRule, const std::uint64_t*) {
  return {"integer", "an integer in [0, 2^64)"};
}
TypeAndRule TypeOf(FlagRule, const bool*) {
  return {"boolean", "true or false"};
}
TypeAndRule TypeOf(const TextRule& rule, const std::string*) {
  return {"string", rule.empty_expected ? std::string("not empty") : ""};
}
template <typename Enum>
TypeAndRule TypeOf(const ChoiceRule<Enum>& rule, const Enum*) {
  std::vector<std::string> names;
  for (const Choice<Enum>& choice : rule.choices) {
    names.emplace_back(choice.name);
  }
  return {"name", "one of " + JoinNames(names)};
}
TypeAndRule TypeOf(const NameChoiceRule& rule, const std::string*) {
  return {"name", "one of " + JoinNames(rule.names())};
}
TypeAndRule TypeOf(const ModelFileRule&, const std::string*) {
  return {"file name", "an existing file"};
}
TypeAndRule TypeOf(TrialListRule rule, const std::vector<int>*) {
  return {"list of trials", rule.events
                                ? "trial numbers in [1, trials], last or events"
                                : "trial numbers in [1, trials] or last"};
}
TypeAndRule TypeOf(PluginListRule, const std::vector<std::string>*) {
  return {"list of file names",
          "shared libraries exporting hbird_register_laws"};
}
TypeAndRule TypeOf(AssignmentsRule, const std::vector<EventAssignment>*) {
  return {"map", "scenario key paths (as for --set) to values"};
}
TypeAndRule TypeOf(LawSettingsRule, const void*) {
  return {"map", "the law's settings, each a number or a list of numbers"};
}

template <typename T, typename Rule>
std::string DefaultText(const FieldSpec<T, Rule>& field) {
  YAML::Emitter out;
  WriteValue(&out, field.rule, *field.value);
  return out.c_str();
}
std::string DefaultText(const FieldSpec<std::string, TextRule>& field) {
  if (field.rule.default_text != nullptr) return field.rule.default_text;
  YAML::Emitter out;
  WriteValue(&out, field.rule, *field.value);
  return out.c_str();
}
std::string DefaultText(const FieldSpec<std::string, ModelFileRule>& field) {
  return field.rule.default_name;
}

// The reference types that take each term key, for its description.
std::string ReferenceTypesTaking(std::string_view key) {
  std::vector<std::string> types;
  for (const Choice<ReferenceType>& choice : kReferenceTypeChoices) {
    for (const std::string& own : ReferenceKeys(choice.value)) {
      if (own == key) types.emplace_back(choice.name);
    }
  }
  return types.size() == kReferenceTypeChoices.size() ? "every type"
                                                      : JoinNames(types);
}

// The types that take each disturbance key, for its description.
std::string TypesTaking(std::string_view key) {
  std::vector<std::string> types;
  for (const DisturbanceType& type : DisturbanceTypes()) {
    for (const std::string& own : DisturbanceKeys(type.name)) {
      if (own == key) types.push_back(type.name);
    }
  }
  return types.size() == DisturbanceTypes().size() ? "every type"
                                                   : JoinNames(types);
}

class KeyListArchive {
 public:
  enum class Element { kNone, kDisturbance, kReferenceTerm };
  KeyListArchive(std::vector<SchemaKey>* keys, std::string prefix,
                 Element element = Element::kNone)
      : keys_(keys), prefix_(std::move(prefix)), element_(element) {}

  template <typename T, typename Rule>
  void Visit(const FieldSpec<T, Rule>& field) {
    const TypeAndRule described = TypeOf(field.rule, field.value);
    std::string description(field.description);
    if (element_ == Element::kDisturbance) {
      description += " (" + TypesTaking(field.name) + ")";
    } else if (element_ == Element::kReferenceTerm) {
      description += " (" + ReferenceTypesTaking(field.name) + ")";
    }
    keys_->push_back({Path(field.name), described.type, described.rule,
                      DefaultText(field), std::string(field.unit),
                      description});
  }

  template <typename T>
  void Visit(const SectionSpec<T>& section) {
    keys_->push_back({Path(section.name), "map", "", "", "",
                      std::string(section.description)});
    KeyListArchive child(keys_, Path(section.name));
    Serialize(&child, section.value);
  }

  void Visit(const TypedListSpec<DisturbanceSettings>& list) {
    keys_->push_back(
        {Path(list.name), "list",
         "each a map whose type is one of " + JoinNames(DisturbanceTypeNames()),
         "[]", "", std::string(list.description)});
    DisturbanceSettings defaults;
    KeyListArchive child(keys_, Path(list.name) + "[]", Element::kDisturbance);
    Serialize(&child, &defaults);
  }

  void Visit(const ChannelTermsSpec<ChannelReference>& channel) {
    keys_->push_back(
        {Path(channel.name), "map or list of maps",
         "each a term whose type is one of " +
             JoinNames(std::vector<std::string>(kReferenceTypeNames.begin(),
                                                kReferenceTypeNames.end())),
         "{type: zero}", "", std::string(channel.description)});
    ReferenceTerm defaults;
    // As --set addresses a one-term channel (a list repeats these keys).
    KeyListArchive child(keys_, Path(channel.name), Element::kReferenceTerm);
    Serialize(&child, &defaults);
  }

  template <typename T>
  void Visit(const SectionListSpec<T>& list) {
    keys_->push_back({Path(list.name), "list", "each a map", "[]", "",
                      std::string(list.description)});
    T defaults;
    KeyListArchive child(keys_, Path(list.name) + "[]");
    Serialize(&child, &defaults);
  }

  void Visit(const IgnoredSpec& ignored) {
    keys_->push_back({Path(ignored.name), "map", "", "", "",
                      std::string(ignored.description)});
  }

  template <typename T>
  void Check(T*, CheckFn<T>) {}

 private:
  std::string Path(std::string_view name) const {
    return prefix_.empty() ? std::string(name)
                           : prefix_ + "." + std::string(name);
  }

  std::vector<SchemaKey>* keys_;
  std::string prefix_;
  Element element_;
};

}  // namespace

std::vector<SchemaKey> ScenarioSchemaKeys() {
  std::vector<SchemaKey> keys;
  Scenario defaults;
  KeyListArchive archive(&keys, "");
  Serialize(&archive, &defaults);
  return keys;
}

}  // namespace hbird
