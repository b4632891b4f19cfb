// Writes a Scenario back out as YAML by visiting the schema
// (scenario_schema.h), through YAML::Emitter, every default filled in.
#ifndef HBIRD_SCENARIO_SCENARIO_EMITTER_H_
#define HBIRD_SCENARIO_SCENARIO_EMITTER_H_

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "hbird/scenario/field_rules.h"
#include "hbird/scenario/scenario.h"

namespace hbird {

// The scenario with every default filled in, as YAML that parses back to an
// equal Scenario (apart from source_file). Numbers are written in their
// shortest exact form, so the text is a stable fingerprint of the scenario.
// With include_output_directory = false output.directory is left out (it
// then defaults to runs/<name>), so the same experiment written to two
// directories has the same text.
std::string EmitResolved(const Scenario& scenario,
                         bool include_output_directory = true);

// One value as the emitter writes it (also the defaults `hbird schema`
// lists). Numbers: shortest text that reads back exactly.
std::string NumberText(double value);
void WriteValue(YAML::Emitter* out, const NumberRule& rule, double value);
void WriteValue(YAML::Emitter* out, const NumberRule& rule, const Vec3& value);
void WriteValue(YAML::Emitter* out, const NumberRule& rule,
                const std::vector<double>& value);
void WriteValue(YAML::Emitter* out, PluginListRule rule,
                const std::vector<std::string>& value);
void WriteValue(YAML::Emitter* out, const IntegerRule& rule, int value);
void WriteValue(YAML::Emitter* out, TargetRule rule,
                const std::optional<double>& value);
void WriteValue(YAML::Emitter* out, AssignmentsRule rule,
                const std::vector<EventAssignment>& value);
void WriteValue(YAML::Emitter* out, SeedRule rule, std::uint64_t value);
void WriteValue(YAML::Emitter* out, FlagRule rule, bool value);
void WriteValue(YAML::Emitter* out, const TextRule& rule,
                const std::string& value);
void WriteValue(YAML::Emitter* out, const NameChoiceRule& rule,
                const std::string& value);
void WriteValue(YAML::Emitter* out, const ModelFileRule& rule,
                const std::string& value);
void WriteValue(YAML::Emitter* out, TrialListRule rule,
                const std::vector<int>& value);
void WriteValue(YAML::Emitter* out, LawSettingsRule rule,
                const std::map<std::string, std::vector<double>>& value);
template <typename Enum>
void WriteValue(YAML::Emitter* out, const ChoiceRule<Enum>& rule, Enum value) {
  for (const Choice<Enum>& choice : rule.choices) {
    if (choice.value == value) *out << std::string(choice.name);
  }
}

}  // namespace hbird

#endif  // HBIRD_SCENARIO_SCENARIO_EMITTER_H_
