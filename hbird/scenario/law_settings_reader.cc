#include "hbird/scenario/law_settings_reader.h"

#include <fmt/format.h>

#include <limits>
#include <utility>

#include "hbird/scenario/yaml_scalars.h"

namespace hbird {

void Read(Checker& c, const NodeRef& ref, LawSettingsRule,
          std::map<std::string, std::vector<double>>* value) {
  if (!ref.present || ref.node.IsNull()) return;
  if (!ref.node.IsMap()) {
    c.Fail(ref, "expected a map of law settings, got " + Describe(ref.node));
  }
  constexpr NumberRule kSettingValue{"a number or a list of numbers",
                                     kAnyNumber.ok};
  for (auto it = ref.node.begin(); it != ref.node.end(); ++it) {
    const YAML::Node key = it->first;
    if (!key.IsScalar()) {
      c.context().Fail(key, ref.path,
                       "expected a setting name, got " + Describe(key));
    }
    const std::string path = JoinPath(ref.path, key.Scalar());
    if (value->count(key.Scalar()) != 0) {
      c.context().Fail(key, path,
                       fmt::format("duplicate key '{}'", key.Scalar()));
    }
    const NodeRef entry{true, it->second, key, path};
    std::vector<double> numbers;
    if (entry.node.IsSequence()) {
      for (std::size_t i = 0; i < entry.node.size(); ++i) {
        numbers.push_back(ReadNumber(
            c.context(),
            NodeRef{true, entry.node[i], key, fmt::format("{}[{}]", path, i)},
            kSettingValue));
      }
    } else if (entry.node.IsScalar() && !ParseDouble(entry.node) &&
               !entry.node.Scalar().empty()) {
      // A word, for a choice setting: CheckLawSettings maps it to its index
      // (or refuses it); NaN holds its place.
      numbers.push_back(std::numeric_limits<double>::quiet_NaN());
    } else if (entry.node.IsScalar()) {
      numbers.push_back(ReadNumber(c.context(), entry, kSettingValue));
    } else {
      c.Fail(entry, fmt::format("expected {}, got {}", kSettingValue.expected,
                                Describe(entry.node)));
    }
    (*value)[key.Scalar()] = std::move(numbers);
    c.Record(entry);
  }
}

}  // namespace hbird
