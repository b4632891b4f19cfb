#include "hbird/scenario/scenario_emitter.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hbird/scenario/scenario_schema.h"
#include "hbird/scenario/shipped_files.h"

namespace hbird {
namespace {

// Writes the keys of one map; `only` (if set) limits them to those named
// (a disturbance's type's keys), `omit` leaves out whole key paths.
class EmitArchive {
 public:
  EmitArchive(YAML::Emitter* out, std::string prefix,
              const std::vector<std::string>* omit,
              std::vector<std::string> only = {})
      : out_(out),
        prefix_(std::move(prefix)),
        omit_(omit),
        only_(std::move(only)) {}

  template <typename T, typename Rule>
  void Visit(const FieldSpec<T, Rule>& field) {
    if (Skip(field.name)) return;
    if (field.omit_default && *field.value == T{}) return;
    *out_ << YAML::Key << std::string(field.name) << YAML::Value;
    WriteValue(out_, field.rule, *field.value);
  }

  template <typename T>
  void Visit(const SectionSpec<T>& section) {
    if (Skip(section.name)) return;
    if (section.omit_default && *section.value == T{}) return;
    *out_ << YAML::Key << std::string(section.name) << YAML::Value;
    if (section.flow) {
      *out_ << YAML::Flow;
    } else {
      *out_ << YAML::Comment(std::string(section.description));
    }
    *out_ << YAML::BeginMap;
    EmitArchive child(out_, JoinPath(section.name), omit_);
    Serialize(&child, section.value);
    *out_ << YAML::EndMap;
  }

  void Visit(const TypedListSpec<DisturbanceSettings>& list) {
    *out_ << YAML::Key << std::string(list.name) << YAML::Value;
    if (list.value->empty()) {
      *out_ << YAML::Flow << YAML::BeginSeq << YAML::EndSeq;
      return;
    }
    *out_ << YAML::Comment(std::string(list.description)) << YAML::BeginSeq;
    for (DisturbanceSettings element : *list.value) {
      *out_ << YAML::BeginMap;
      EmitArchive child(out_, JoinPath(list.name) + "[]", omit_,
                        DisturbanceKeys(element.type));
      Serialize(&child, &element);
      *out_ << YAML::EndMap;
    }
    *out_ << YAML::EndSeq;
  }

  // One term as a flow map; several as a list of them. A csv term's
  // samples come from its file, so only the file (and its hash) is written.
  void Visit(const ChannelTermsSpec<ChannelReference>& channel) {
    *out_ << YAML::Key << std::string(channel.name) << YAML::Value;
    const std::vector<ReferenceTerm>& terms = channel.value->terms;
    if (terms.size() == 1) {
      EmitTerm(terms.front(), std::string(channel.name));
      return;
    }
    if (terms.empty()) {
      *out_ << YAML::Flow << YAML::BeginMap << YAML::Key << "type"
            << YAML::Value << "zero" << YAML::EndMap;
      return;
    }
    *out_ << YAML::BeginSeq;
    for (const ReferenceTerm& term : terms) {
      EmitTerm(term, std::string(channel.name) + "[]");
    }
    *out_ << YAML::EndSeq;
  }

  template <typename T>
  void Visit(const SectionListSpec<T>& list) {
    *out_ << YAML::Key << std::string(list.name) << YAML::Value;
    if (list.value->empty()) {
      *out_ << YAML::Flow << YAML::BeginSeq << YAML::EndSeq;
      return;
    }
    *out_ << YAML::Comment(std::string(list.description)) << YAML::BeginSeq;
    for (T element : *list.value) {
      *out_ << YAML::BeginMap;
      EmitArchive child(out_, JoinPath(list.name) + "[]", omit_);
      Serialize(&child, &element);
      *out_ << YAML::EndMap;
    }
    *out_ << YAML::EndSeq;
  }

  void Visit(const IgnoredSpec&) {}
  template <typename T>
  void Check(T*, CheckFn<T>) {}

 private:
  std::string JoinPath(std::string_view name) const {
    return prefix_.empty() ? std::string(name)
                           : prefix_ + "." + std::string(name);
  }
  bool Skip(std::string_view name) const {
    if (!only_.empty() &&
        std::find(only_.begin(), only_.end(), name) == only_.end()) {
      return true;
    }
    const std::string path = JoinPath(name);
    return std::find(omit_->begin(), omit_->end(), path) != omit_->end();
  }

  void EmitTerm(ReferenceTerm term, const std::string& name) {
    std::vector<std::string> keys = ReferenceKeys(term.type);
    if (term.type == ReferenceType::kCsv) {
      keys.erase(std::remove_if(keys.begin(), keys.end(),
                                [](const std::string& key) {
                                  return key == "times_s" ||
                                         key == "values_rad";
                                }),
                 keys.end());
    }
    *out_ << YAML::Flow << YAML::BeginMap;
    EmitArchive child(out_, JoinPath(name), omit_, std::move(keys));
    Serialize(&child, &term);
    *out_ << YAML::EndMap;
  }

  YAML::Emitter* out_;
  std::string prefix_;
  const std::vector<std::string>* omit_;
  std::vector<std::string> only_;
};

}  // namespace

std::string NumberText(double value) {
  // YAML's spelling, which the reader's grammar takes back.
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  if (std::isnan(value)) return ".nan";
  return fmt::format("{}", value);
}

void WriteValue(YAML::Emitter* out, const NumberRule& rule, double value) {
  *out << NumberText(value);
  if (rule.note != nullptr) *out << YAML::Comment(rule.note);
}

void WriteValue(YAML::Emitter* out, const NumberRule&, const Vec3& value) {
  *out << YAML::Flow << YAML::BeginSeq;
  for (double element : value) *out << NumberText(element);
  *out << YAML::EndSeq;
}

void WriteValue(YAML::Emitter* out, const NumberRule&,
                const std::vector<double>& value) {
  *out << YAML::Flow << YAML::BeginSeq;
  for (double element : value) *out << NumberText(element);
  *out << YAML::EndSeq;
}

void WriteValue(YAML::Emitter* out, PluginListRule,
                const std::vector<std::string>& value) {
  *out << YAML::Flow << YAML::BeginSeq;
  for (const std::string& path : value) *out << YAML::DoubleQuoted << path;
  *out << YAML::EndSeq;
}

// Each value as it was read (flow YAML), so it reads back the same.
void WriteValue(YAML::Emitter* out, AssignmentsRule,
                const std::vector<EventAssignment>& value) {
  *out << YAML::Flow << YAML::BeginMap;
  for (const EventAssignment& assignment : value) {
    *out << YAML::Key << assignment.key << YAML::Value
         << YAML::Load(assignment.value_yaml);
  }
  *out << YAML::EndMap;
}

void WriteValue(YAML::Emitter* out, TargetRule,
                const std::optional<double>& value) {
  if (value) {
    *out << NumberText(*value);
  } else {
    *out << "reference";
  }
}

void WriteValue(YAML::Emitter* out, const IntegerRule&, int value) {
  *out << fmt::format("{}", value);
}

void WriteValue(YAML::Emitter* out, SeedRule, std::uint64_t value) {
  *out << fmt::format("{}", value);
}

void WriteValue(YAML::Emitter* out, FlagRule, bool value) { *out << value; }

void WriteValue(YAML::Emitter* out, const TextRule&, const std::string& value) {
  *out << YAML::DoubleQuoted << value;
}

void WriteValue(YAML::Emitter* out, const NameChoiceRule&,
                const std::string& value) {
  *out << value;
}

void WriteValue(YAML::Emitter* out, const ModelFileRule&,
                const std::string& value) {
  *out << YAML::DoubleQuoted << PortableModelPath(value);
}

void WriteValue(YAML::Emitter* out, TrialListRule,
                const std::vector<int>& value) {
  *out << YAML::Flow << YAML::BeginSeq;
  for (int trial : value) {
    *out << (trial == kLastTrial     ? std::string("last")
             : trial == kEventTrials ? std::string("events")
                                     : fmt::format("{}", trial));
  }
  *out << YAML::EndSeq;
}

void WriteValue(YAML::Emitter* out, LawSettingsRule rule,
                const std::map<std::string, std::vector<double>>& value) {
  if (value.empty()) {
    *out << YAML::Flow << YAML::BeginMap << YAML::EndMap;
    return;
  }
  *out << YAML::BeginMap;
  for (const auto& [key, numbers] : value) {
    *out << YAML::Key << key << YAML::Value;
    // A choice setting as its word.
    const std::vector<std::string>* words = nullptr;
    if (rule.words != nullptr) {
      const auto found = rule.words->find(key);
      if (found != rule.words->end()) words = &found->second;
    }
    if (words != nullptr && numbers.size() == 1 && numbers[0] >= 0 &&
        numbers[0] < static_cast<double>(words->size())) {
      *out << (*words)[static_cast<std::size_t>(numbers[0])];
      continue;
    }
    if (numbers.size() == 1) {
      *out << NumberText(numbers[0]);
    } else {
      *out << YAML::Flow << YAML::BeginSeq;
      for (double number : numbers) *out << NumberText(number);
      *out << YAML::EndSeq;
    }
  }
  *out << YAML::EndMap;
}

std::string EmitResolved(const Scenario& scenario,
                         bool include_output_directory) {
  YAML::Emitter out;
  out << YAML::Comment("Resolved scenario: every setting explicit (hbird).");
  out << YAML::BeginMap;
  const std::vector<std::string> omit =
      include_output_directory ? std::vector<std::string>{}
                               : std::vector<std::string>{"output.directory"};
  EmitArchive archive(&out, "", &omit);
  Scenario copy = scenario;  // Serialize takes a mutable struct
  Serialize(&archive, &copy);
  out << YAML::EndMap;
  if (!out.good()) {
    throw std::logic_error("EmitResolved: " + out.GetLastError());
  }
  return std::string(out.c_str()) + "\n";
}

}  // namespace hbird
