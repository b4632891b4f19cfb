#include "hbird/scenario/identified_model_file.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>

#include "hbird/base/json_field_reader.h"
#include "hbird/base/sha256.h"
#include "hbird/base/text_file.h"

namespace hbird {
namespace {

using Json = nlohmann::ordered_json;

constexpr int kChannels = 3;
// A lifted model longer than any trial scenario_limits.h allows is refused
// before anything of that size is allocated.
constexpr int kMaxSamples = 1 << 24;

using ModelReader = JsonFieldReader<IdentifiedModelError, Json>;

}  // namespace

std::string FormatIdentifiedModel(const IdentifiedModel& model,
                                  const std::string& details_json) {
  Json blocks = Json::array();
  for (const Eigen::MatrixXd& g : model.blocks) {
    Json row_major = Json::array();
    for (Eigen::Index r = 0; r < g.rows(); ++r) {
      for (Eigen::Index c = 0; c < g.cols(); ++c) row_major.push_back(g(r, c));
    }
    blocks.push_back(row_major);
  }
  Json out = {
      {"format", kIdentifiedModelFormat},
      {"version", kIdentifiedModelVersion},
      {"sample_period_s", model.sample_period_s},
      {"num_samples", model.num_samples},
      {"inputs", {"tau_roll_nm", "tau_pitch_nm", "tau_yaw_nm"}},
      {"outputs", {"roll_rad", "pitch_rad", "yaw_rad"}},
      {"relative_degrees", model.relative_degrees},
      {"num_blocks", model.blocks.size()},
      {"markov_blocks_meaning",
       "lifted g_0..g_(M-1), each 3 x 3 row-major (row: output angle, column: "
       "input torque), rad per N m; row j of g_i is the response of output j "
       "at sample i + r_j to a unit torque held over sample 0; g_i = 0 for i "
       ">= M"},
  };
  if (!details_json.empty()) {
    const Json details = Json::parse(details_json);
    for (auto it = details.begin(); it != details.end(); ++it) {
      out[it.key()] = it.value();
    }
  }
  // Blocks last: the summary reads first in an editor.
  out["markov_blocks"] = blocks;
  return out.dump(1) + "\n";
}

IdentifiedModel ParseIdentifiedModel(const std::string& text,
                                     const std::string& source) {
  const ModelReader reader(source);
  Json root;
  try {
    root = Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw IdentifiedModelError(fmt::format(
        "{}: byte {}: not a JSON identified model (a file cut short?)", source,
        e.byte));
  } catch (const Json::exception&) {
    throw IdentifiedModelError(fmt::format(
        "{}: a number is out of the range of a double (the model holds "
        "finite numbers only)",
        source));
  }
  if (!root.is_object() || !root.contains("format") ||
      root["format"] != kIdentifiedModelFormat) {
    throw IdentifiedModelError(
        fmt::format("{}: format: expected \"{}\" (a file `hbird identify` "
                    "wrote)",
                    source, kIdentifiedModelFormat));
  }
  const int version =
      reader.Integer(reader.Member(root, "version"), "version", 0, 1 << 30);
  if (version != kIdentifiedModelVersion) {
    reader.Fail("version", fmt::format("expected {}, got {}",
                                       kIdentifiedModelVersion, version));
  }
  IdentifiedModel model;
  model.sample_period_s =
      reader.Number(reader.Member(root, "sample_period_s"), "sample_period_s");
  if (!(model.sample_period_s > 0)) {
    reader.Fail("sample_period_s", "expected a number > 0");
  }
  model.num_samples = reader.Integer(reader.Member(root, "num_samples"),
                                     "num_samples", 1, kMaxSamples);
  const Json& degrees = reader.Member(root, "relative_degrees");
  if (!degrees.is_array() || degrees.size() != kChannels) {
    reader.Fail("relative_degrees", "expected a list of 3 integers");
  }
  for (std::size_t j = 0; j < degrees.size(); ++j) {
    model.relative_degrees.push_back(
        reader.Integer(degrees[j], fmt::format("relative_degrees[{}]", j), 0,
                       model.num_samples));
  }
  const Json& blocks = reader.Member(root, "markov_blocks");
  if (!blocks.is_array() || blocks.empty() ||
      blocks.size() > static_cast<std::size_t>(model.num_samples)) {
    reader.Fail("markov_blocks",
                fmt::format("expected a list of 1 to num_samples = {} blocks",
                            model.num_samples));
  }
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const std::string key = fmt::format("markov_blocks[{}]", i);
    const Json& block = blocks[i];
    if (!block.is_array() || block.size() != kChannels * kChannels) {
      reader.Fail(key, "expected a list of 9 numbers (3 x 3, row-major)");
    }
    Eigen::MatrixXd g(kChannels, kChannels);
    for (int r = 0; r < kChannels; ++r) {
      for (int c = 0; c < kChannels; ++c) {
        g(r, c) = reader.Number(block[r * kChannels + c],
                                fmt::format("{}[{}]", key, r * kChannels + c));
      }
    }
    model.blocks.push_back(g);
  }
  model.sha256 = Sha256Hex(text);
  return model;
}

IdentifiedModel ReadIdentifiedModel(const std::string& path) {
  std::string text;
  try {
    text = ReadTextFile(path, kMaxIdentifiedModelBytes, "identified model");
  } catch (const TextFileError& error) {
    throw IdentifiedModelError(error.what());
  }
  return ParseIdentifiedModel(text, path);
}

}  // namespace hbird
