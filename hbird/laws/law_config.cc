#include "hbird/laws/law_config.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

namespace hbird {
namespace {

std::string FormatNumber(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

std::string JoinKeys(const std::vector<SettingSpec>& specs) {
  if (specs.empty()) return "(none)";
  std::string joined;
  for (const SettingSpec& spec : specs) {
    if (!joined.empty()) joined += ", ";
    joined += spec.key;
  }
  return joined;
}

// Classic two-row dynamic programme; keys are short.
int EditDistance(const std::string& a, const std::string& b) {
  std::vector<int> previous(b.size() + 1), current(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) previous[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    current[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] =
          std::min({previous[j] + 1, current[j - 1] + 1, substitution});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

void CheckValues(const SettingSpec& spec, const std::vector<double>& values,
                 int num_channels, const std::string& name) {
  const int count = static_cast<int>(values.size());
  if (spec.per_channel) {
    if (count != 1 && count != num_channels) {
      throw ConfigError(name + ": expected 1 value or " +
                        std::to_string(num_channels) +
                        " (one per channel), got " + std::to_string(count));
    }
  } else if (count != 1) {
    throw ConfigError(name + ": expected 1 value, got " +
                      std::to_string(count));
  }
  if (!spec.choices.empty()) {
    const double value = values[0];
    if (value >= 0 && value < static_cast<double>(spec.choices.size()) &&
        value == std::floor(value)) {
      return;
    }
    std::string words;
    for (std::size_t i = 0; i < spec.choices.size(); ++i) {
      words += (i ? ", " : "") + spec.choices[i];
    }
    throw ConfigError(name + ": expected one of " + words + ", got " +
                      FormatNumber(value));
  }
  for (int i = 0; i < count; ++i) {
    const double value = values[i];
    if (std::isfinite(value) && value > spec.min_exclusive) continue;
    const std::string where =
        count > 1 ? name + "[" + std::to_string(i) + "]" : name;
    const std::string expected =
        spec.min_exclusive > -1e300
            ? "a number > " + FormatNumber(spec.min_exclusive)
            : std::string("a finite number");
    throw ConfigError(where + ": expected " + expected + ", got " +
                      FormatNumber(value));
  }
}

}  // namespace

std::string NearestKey(const std::string& key,
                       const std::vector<std::string>& candidates) {
  const std::string* best = nullptr;
  int best_distance = 0;
  for (const std::string& candidate : candidates) {
    const int distance = EditDistance(key, candidate);
    if (best == nullptr || distance < best_distance) {  // ties: first listed
      best = &candidate;
      best_distance = distance;
    }
  }
  return best == nullptr ? std::string() : *best;
}

LawConfig::LawConfig(const std::vector<SettingSpec>& specs,
                     const std::map<std::string, std::vector<double>>& values,
                     int num_channels, std::string prefix)
    : num_channels_(num_channels), prefix_(std::move(prefix)) {
  std::vector<std::string> keys;
  for (const SettingSpec& spec : specs) keys.push_back(spec.key);
  for (const auto& [key, unused] : values) {
    if (std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
    std::string message = prefix_ + "." + key + ": unknown setting";
    if (!keys.empty()) {
      message += " (did you mean '" + NearestKey(key, keys) + "'?)";
    }
    throw ConfigError(message + "; valid: " + JoinKeys(specs));
  }
  for (const SettingSpec& spec : specs) {
    const auto given = values.find(spec.key);
    if (given == values.end()) {
      // An empty default means "derived from the model at Reset".
      if (!spec.default_value.empty()) values_[spec.key] = spec.default_value;
      continue;
    }
    CheckValues(spec, given->second, num_channels_, prefix_ + "." + spec.key);
    values_[spec.key] = given->second;
  }
}

bool LawConfig::Has(const std::string& key) const {
  return values_.count(key) != 0;
}

const std::vector<double>& LawConfig::Values(const std::string& key) const {
  const auto found = values_.find(key);
  if (found == values_.end()) {
    throw ConfigError(prefix_ + "." + key + ": not set and has no default");
  }
  return found->second;
}

double LawConfig::Number(const std::string& key) const {
  const std::vector<double>& values = Values(key);
  if (values.size() != 1) {
    throw ConfigError(prefix_ + "." + key + ": expected 1 value, got " +
                      std::to_string(values.size()));
  }
  return values.front();
}

Eigen::VectorXd LawConfig::PerChannel(const std::string& key) const {
  const std::vector<double>& values = Values(key);
  if (values.size() == 1) {
    return Eigen::VectorXd::Constant(num_channels_, values.front());
  }
  return Eigen::Map<const Eigen::VectorXd>(
      values.data(), static_cast<Eigen::Index>(values.size()));
}

}  // namespace hbird
