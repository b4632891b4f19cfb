// Typed, validated settings for one learning law. A setting is a number or a
// per-channel list of numbers; scalars broadcast to every channel.
#ifndef HBIRD_LAWS_LAW_CONFIG_H_
#define HBIRD_LAWS_LAW_CONFIG_H_

#include <Eigen/Dense>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "hbird/base/error_kinds.h"

namespace hbird {

// Raised for any invalid law setting; what() is one line naming the key and
// what was expected, e.g. "law.settings.beta: expected a number > 0, got -1".
class ConfigError : public InputError {
 public:
  using InputError::InputError;
};

// Describes one setting a law accepts (for `hbird laws`, defaults, checks).
struct SettingSpec {
  std::string key;
  std::string description;  // with units
  // One value = scalar (broadcast); empty = derived from the model in Reset.
  std::vector<double> default_value;
  double min_exclusive = -1e300;  // values must be > this
  bool per_channel = false;       // true: 1 value or one per channel
  // A choice: the words a scenario writes (e.g. dense, riccati); the law
  // reads the index of the word chosen (0, 1, ...) as the number. Empty:
  // a number.
  std::vector<std::string> choices = {};
};

class LawConfig {
 public:
  LawConfig() = default;
  // `values` as read from the scenario (key -> numbers); `prefix` is used in
  // messages ("law.settings"). Unknown keys are rejected with the nearest
  // valid key; missing keys take their default; values are range-checked.
  LawConfig(const std::vector<SettingSpec>& specs,
            const std::map<std::string, std::vector<double>>& values,
            int num_channels, std::string prefix = "law.settings");

  // False only for a setting whose default is derived from the model (an
  // empty SettingSpec::default_value) and which the scenario did not give.
  bool Has(const std::string& key) const;
  double Number(const std::string& key) const;
  // One value per channel (a scalar setting broadcast to num_channels).
  Eigen::VectorXd PerChannel(const std::string& key) const;
  const std::map<std::string, std::vector<double>>& values() const {
    return values_;
  }
  int num_channels() const { return num_channels_; }
  const std::string& prefix() const { return prefix_; }

 private:
  const std::vector<double>& Values(const std::string& key) const;

  std::map<std::string, std::vector<double>> values_;
  int num_channels_ = 0;
  std::string prefix_;
};

// Levenshtein-nearest candidate (empty if `candidates` is empty).
std::string NearestKey(const std::string& key,
                       const std::vector<std::string>& candidates);

}  // namespace hbird

#endif  // HBIRD_LAWS_LAW_CONFIG_H_
