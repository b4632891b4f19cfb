// The file `hbird identify` writes and a scenario's `controller_model:
// {source: identified, file: PATH}` reads (docs/identify.md): the lifted
// model of the stand as Markov blocks estimated from trial records, with the
// fit quality and the data it came from. JSON, numbers in their shortest
// exact form, so reading back gives the blocks bit for bit.
//
// What the scenario needs of it is `IdentifiedModel`: the sample period, N,
// the relative degree per output channel and the lifted blocks g_0..g_(M-1)
// (3 x 3 each: rows roll, pitch, yaw angle; columns roll, pitch, yaw
// torque), g_i = 0 past the last. The rest (fit, data, provenance) is for
// people and is carried as JSON text.
#ifndef HBIRD_SCENARIO_IDENTIFIED_MODEL_FILE_H_
#define HBIRD_SCENARIO_IDENTIFIED_MODEL_FILE_H_

#include <Eigen/Dense>
#include <cstddef>
#include <string>
#include <vector>

#include "hbird/base/error_kinds.h"

namespace hbird {

inline constexpr const char* kIdentifiedModelFormat = "hbird-identified-model";
inline constexpr int kIdentifiedModelVersion = 1;
// Far above a model of the largest N scenario_limits.h allows at 9 numbers
// of ~25 bytes a block, far below what would exhaust memory.
inline constexpr std::size_t kMaxIdentifiedModelBytes = std::size_t{256} << 20;

// The file is missing, not a regular file, too large or malformed; what()
// is one line "PATH: KEY: what was expected".
class IdentifiedModelError : public InputError {
 public:
  using InputError::InputError;
};

struct IdentifiedModel {
  double sample_period_s = 0.0;
  int num_samples = 0;                  // N of the lifted model
  std::vector<int> relative_degrees;    // one per output channel (3)
  std::vector<Eigen::MatrixXd> blocks;  // g_0..g_(M-1), 3 x 3, 1 <= M <= N
  std::string sha256;                   // of the file's bytes, when read
};

// The file's text: `model` plus `details`, a JSON object text whose keys
// (regularisation, fit, data, provenance) are written after the model's.
std::string FormatIdentifiedModel(const IdentifiedModel& model,
                                  const std::string& details_json);

// Reads `path` through the bounded reader (text_file.h). Throws
// IdentifiedModelError naming the file and the key.
IdentifiedModel ReadIdentifiedModel(const std::string& path);
IdentifiedModel ParseIdentifiedModel(const std::string& text,
                                     const std::string& source);

}  // namespace hbird

#endif  // HBIRD_SCENARIO_IDENTIFIED_MODEL_FILE_H_
