#include "hbird/rig/learning_state.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "hbird/base/atomic_file.h"
#include "hbird/base/json_field_reader.h"
#include "hbird/base/text_file.h"

namespace hbird {
namespace {

constexpr const char* kFormat = "hbird-learning-state";
// 1: the next input only (the law's trial index was lost between calls).
// 2: the history the law is replayed over.
constexpr int kFormatVersion = 2;

using Json = nlohmann::json;

// Reads one state file; every message is "SOURCE: KEY: expected ...".
class StateReader : public JsonFieldReader<LearningStateError, Json> {
 public:
  using JsonFieldReader::JsonFieldReader;

  std::string String(const Json& object, const std::string& key,
                     const std::string& where = "") const {
    const Json& value = Member(object, key, where);
    if (!value.is_string()) Fail(where + key, "expected a string");
    return value.get<std::string>();
  }

  int IntegerField(const Json& object, const std::string& key, int min,
                   int max) const {
    return Integer(Member(object, key), key, min, max);
  }

  // A list of exactly `size` finite numbers.
  Eigen::VectorXd Vector(const Json& value, const std::string& key,
                         std::size_t size) const {
    if (!value.is_array() || value.size() != size) {
      Fail(key, fmt::format("expected a list of {} numbers", size));
    }
    Eigen::VectorXd out(static_cast<Eigen::Index>(size));
    for (std::size_t i = 0; i < size; ++i) {
      out[static_cast<Eigen::Index>(i)] =
          Number(value[i], fmt::format("{}[{}]", key, i));
    }
    return out;
  }
};

Json VectorJson(const Eigen::VectorXd& v) {
  Json out = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v[i]);
  return out;
}

}  // namespace

const char* InputSourceName(InputSource source) {
  return source == InputSource::kLog ? "log" : "commanded";
}

std::array<double, 3> ErrorTwoNorms(const Eigen::VectorXd& error_rad) {
  std::array<double, 3> norms = {0, 0, 0};
  for (int c = 0; c < 3; ++c) {
    double sum = 0.0;
    for (Eigen::Index n = c; n < error_rad.size(); n += 3) {
      sum += error_rad[n] * error_rad[n];
    }
    norms[c] = std::sqrt(sum);
  }
  return norms;
}

LearningState ParseLearningState(const std::string& text,
                                 const std::string& source) {
  const StateReader reader(source);
  Json root;
  try {
    root = Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw LearningStateError(fmt::format(
        "{}: byte {}: not a JSON learning state (a file cut short?)", source,
        e.byte));
  } catch (const Json::exception&) {
    // Only a number too large for a double gets here ("1e999").
    throw LearningStateError(fmt::format(
        "{}: a number is out of the range of a double (the state holds "
        "finite numbers only)",
        source));
  }
  if (!root.is_object() || !root.contains("format") ||
      root["format"] != kFormat) {
    throw LearningStateError(fmt::format(
        "{}: format: expected \"{}\" (is this a learning state file?)", source,
        kFormat));
  }
  const int version = reader.IntegerField(root, "version", 0, 1 << 30);
  if (version != kFormatVersion) {
    reader.Fail("version",
                fmt::format("expected {}, got {}{}", kFormatVersion, version,
                            version == 1 ? " (written by an hbird that did not "
                                           "keep the history; start a new "
                                           "state file)"
                                         : ""));
  }
  LearningState state;
  state.scenario_sha256 = reader.String(root, "scenario_sha256");
  state.law = reader.String(root, "law");
  if (state.law.empty()) reader.Fail("law", "expected a law's name");
  const Json& settings = reader.Member(root, "law_settings", "");
  if (!settings.is_object()) {
    reader.Fail("law_settings", "expected a map of setting to numbers");
  }
  for (const auto& [name, values] : settings.items()) {
    const std::string key = "law_settings." + name;
    if (!values.is_array()) reader.Fail(key, "expected a list of numbers");
    std::vector<double>& out = state.law_settings[name];
    for (std::size_t i = 0; i < values.size(); ++i) {
      out.push_back(reader.Number(values[i], fmt::format("{}[{}]", key, i)));
    }
  }
  const std::string input_from = reader.String(root, "input_from");
  if (input_from == "log") {
    state.input_from = InputSource::kLog;
  } else if (input_from != "commanded") {
    reader.Fail("input_from", fmt::format("expected commanded or log, got '{}'",
                                          input_from.substr(0, 20)));
  }
  // A bound that keeps 3N numbers inside the file's size limit.
  state.num_samples = reader.IntegerField(root, "num_samples", 1, 10'000'000);
  const std::size_t size = 3 * static_cast<std::size_t>(state.num_samples);
  const Json& degrees = reader.Member(root, "relative_degrees", "");
  if (!degrees.is_array() || degrees.size() != 3) {
    reader.Fail("relative_degrees", "expected a list of 3 integers");
  }
  for (std::size_t c = 0; c < 3; ++c) {
    const Json& d = degrees[c];
    if (!d.is_number_integer() || d.get<std::int64_t>() < 0 ||
        d.get<std::int64_t>() > state.num_samples) {
      reader.Fail(fmt::format("relative_degrees[{}]", c),
                  fmt::format("expected an integer in [0, num_samples = {}]",
                              state.num_samples));
    }
    state.relative_degrees.push_back(static_cast<int>(d.get<std::int64_t>()));
  }
  state.next_trial = reader.IntegerField(root, "next_trial", 1, 1 << 30);
  state.input_nm =
      reader.Vector(reader.Member(root, "input_nm", ""), "input_nm", size);

  const Json& trials = reader.Member(root, "trials", "");
  if (!trials.is_array()) reader.Fail("trials", "expected a list");
  if (trials.size() + 1 != static_cast<std::size_t>(state.next_trial)) {
    reader.Fail(
        "next_trial",
        fmt::format("expected {} (one more than the {} trials "
                    "recorded), got {}",
                    trials.size() + 1, trials.size(), state.next_trial));
  }
  for (std::size_t k = 0; k < trials.size(); ++k) {
    const std::string where = fmt::format("trials[{}].", k);
    const Json& trial = trials[k];
    if (!trial.is_object())
      reader.Fail(fmt::format("trials[{}]", k), "expected a map");
    LearntTrial learnt;
    learnt.error_rad = reader.Vector(reader.Member(trial, "error_rad", where),
                                     where + "error_rad", size);
    learnt.log_sha256 = reader.String(trial, "log_sha256", where);
    if (learnt.log_sha256.size() != 64 ||
        learnt.log_sha256.find_first_not_of("0123456789abcdef") !=
            std::string::npos) {
      reader.Fail(where + "log_sha256", "expected 64 lower-case hex digits");
    }
    const Eigen::VectorXd norms =
        reader.Vector(reader.Member(trial, "error_2norm_rad", where),
                      where + "error_2norm_rad", 3);
    learnt.error_2norm_rad = ErrorTwoNorms(learnt.error_rad);
    for (int c = 0; c < 3; ++c) {
      if (norms[c] != learnt.error_2norm_rad[c]) {
        reader.Fail(where + "error_2norm_rad",
                    fmt::format("expected the 2-norms of error_rad ({} for "
                                "channel {}), got {}",
                                learnt.error_2norm_rad[c], c, norms[c]));
      }
    }
    const bool has_applied = trial.contains("applied_input_nm");
    if (has_applied != (state.input_from == InputSource::kLog)) {
      reader.Fail(where + "applied_input_nm",
                  has_applied ? "unexpected with input_from: commanded"
                              : "missing (input_from: log)");
    }
    if (has_applied) {
      learnt.applied_input_nm = reader.Vector(trial["applied_input_nm"],
                                              where + "applied_input_nm", size);
    }
    state.trials.push_back(std::move(learnt));
  }
  return state;
}

LearningState ReadLearningState(const std::string& path) {
  std::string text;
  try {
    text = ReadTextFile(path, kMaxLearningStateBytes, "learning state");
  } catch (const TextFileError& error) {
    throw LearningStateError(error.what());
  }
  return ParseLearningState(text, path);
}

std::string FormatLearningState(const LearningState& state) {
  Json settings = Json::object();
  for (const auto& [name, values] : state.law_settings) settings[name] = values;
  // One key per line, each list on its line: readable, and a diff shows
  // which field changed.
  std::vector<std::pair<std::string, Json>> fields = {
      {"format", kFormat},
      {"version", kFormatVersion},
      {"scenario_sha256", state.scenario_sha256},
      {"law", state.law},
      {"law_settings", settings},
      {"input_from", InputSourceName(state.input_from)},
      {"num_samples", state.num_samples},
      {"relative_degrees", state.relative_degrees},
      {"next_trial", state.next_trial},
      {"input_nm", VectorJson(state.input_nm)}};
  std::string text = "{\n";
  for (const auto& [key, value] : fields) {
    text += fmt::format(" {}: {},\n", Json(key).dump(), value.dump());
  }
  text += " \"trials\": [";
  for (std::size_t k = 0; k < state.trials.size(); ++k) {
    const LearntTrial& trial = state.trials[k];
    Json object = {{"log_sha256", trial.log_sha256},
                   {"error_2norm_rad", trial.error_2norm_rad},
                   {"error_rad", VectorJson(trial.error_rad)}};
    if (state.input_from == InputSource::kLog) {
      object["applied_input_nm"] = VectorJson(trial.applied_input_nm);
    }
    text += (k == 0 ? "\n  " : ",\n  ") + object.dump();
  }
  text += state.trials.empty() ? "]\n}\n" : "\n ]\n}\n";
  if (text.size() > kMaxLearningStateBytes) {
    throw LearningStateError(fmt::format(
        "the learning state after trial {} would be {} MB, over the {} MB "
        "limit (fewer trials or samples per state file)",
        state.next_trial - 1, text.size() >> 20, kMaxLearningStateBytes >> 20));
  }
  return text;
}

void WriteLearningState(const std::string& path, const LearningState& state) {
  WriteFileAtomically(path, FormatLearningState(state));
}

}  // namespace hbird
