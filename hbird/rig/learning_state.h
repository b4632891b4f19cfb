// What `hbird learn` keeps between calls: the campaign's history (every
// trial's error, and the input it was learnt with when that is not the
// commanded one) and the input handed to the rig for the next trial.
//
// A law may keep state of its own between updates (a trial index, a growing
// weight, a plugin's private memory the ABI cannot serialise), so the input
// alone is not the law's memory. Each `learn` call therefore builds the law
// afresh, Resets it on the model and replays Update over the recorded
// history (law_replay.h); a deterministic law reaches the state it had at
// the end of the last call, and the replayed input must equal the stored
// input_nm to the bit (which also catches an edited or foreign state).
//
// A JSON file, written atomically; numbers are written in their shortest
// exact form, so a campaign on the rig is bit-identical to one in process.
// Reading checks every field against the others (trial count against the
// history, sizes against num_samples, finite numbers, the recorded norms
// against the recorded errors); learn checks them against the scenario.
#ifndef HBIRD_RIG_LEARNING_STATE_H_
#define HBIRD_RIG_LEARNING_STATE_H_

#include <Eigen/Dense>
#include <array>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "hbird/base/error_kinds.h"

namespace hbird {

class LearningStateError : public InputError {
 public:
  using InputError::InputError;
};

// Which input the law's update is given for a trial: the one hbird handed
// out (u_{k+1} = f(u_k, e_k), the in-process campaign's), or the torque the
// rig logged it applied (saturated, delayed: u_{k+1} = f(u_applied, e_k)).
enum class InputSource { kCommanded, kLog };
const char* InputSourceName(InputSource source);  // "commanded" / "log"

struct LearntTrial {
  Eigen::VectorXd error_rad;                // e_k = r - y_k, lifted, 3N
  std::array<double, 3> error_2norm_rad{};  // per channel, of error_rad
  Eigen::VectorXd applied_input_nm;         // 3N with kLog, else empty
  std::string log_sha256;  // of the log learnt from: none is learnt twice
};

struct LearningState {
  std::string scenario_sha256;  // of the resolved scenario (no output dir)
  std::string law;
  std::map<std::string, std::vector<double>> law_settings;
  InputSource input_from = InputSource::kCommanded;
  int next_trial = 1;  // the trial the stored input is for
  int num_samples = 0;
  std::vector<int> relative_degrees;
  Eigen::VectorXd input_nm;  // lifted input u_{next_trial}, 3 * num_samples
  std::vector<LearntTrial> trials;  // trials 1 .. next_trial - 1
};

// Larger state files are refused before they are read (and never written).
inline constexpr std::size_t kMaxLearningStateBytes = std::size_t{256} << 20;

// The 2-norms the state records for a lifted error (channel-interleaved).
std::array<double, 3> ErrorTwoNorms(const Eigen::VectorXd& error_rad);

// Throws LearningStateError, one line naming `source` and the key that is
// wrong (and what was expected).
LearningState ParseLearningState(const std::string& text,
                                 const std::string& source);
LearningState ReadLearningState(const std::string& path);

// The file's text; throws LearningStateError if it would exceed
// kMaxLearningStateBytes.
std::string FormatLearningState(const LearningState& state);
// Throws OutputError if it cannot be written; the old file stays intact.
void WriteLearningState(const std::string& path, const LearningState& state);

}  // namespace hbird

#endif  // HBIRD_RIG_LEARNING_STATE_H_
