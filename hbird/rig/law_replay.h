// Bringing a freshly built law to where the last `hbird learn` left it: the
// law is Reset on the controller's model and Update is replayed over the
// recorded trials, so a law whose gain varies by trial (norm-optimal's
// q_growth, gradient-optimal's first_trials) or that keeps any state of its
// own (a plugin's) continues exactly as in one in-process campaign. The
// replayed input must equal the stored one to the bit: for a deterministic
// law that holds, and a state edited by hand, written for another law
// build, or by a law that is not deterministic, is refused.
#ifndef HBIRD_RIG_LAW_REPLAY_H_
#define HBIRD_RIG_LAW_REPLAY_H_

#include <Eigen/Dense>
#include <string>

#include "hbird/ilc/task_lifted_model.h"
#include "hbird/laws/learning_law.h"
#include "hbird/rig/learning_state.h"

namespace hbird {

// The input u_{k+1} of one update: u_k as the state's input source says
// (`commanded` the input replayed so far, `log` the trial's applied input).
Eigen::VectorXd UpdateInputOf(const LearningState& state,
                              const LearntTrial& trial,
                              const Eigen::VectorXd& commanded);

// Replays `law` (already Reset) over state.trials from a zero input, each
// trial's error weighted by `task` when given (the scenario's `tracking:`,
// trial/tracking_task.h; the state keeps the unweighted error). Throws
// LearningStateError naming `state_path` if the update fails, changes the
// input's size, is not finite, or ends at another input than state.input_nm
// (the largest difference and its sample in the message).
void ReplayLaw(LearningLaw& law, const LearningState& state,
               const std::string& state_path,
               const TaskLiftedModel* task = nullptr);

}  // namespace hbird

#endif  // HBIRD_RIG_LAW_REPLAY_H_
