#include "hbird/rig/law_replay.h"

#include <fmt/format.h>

#include <cstring>
#include <exception>

namespace hbird {

Eigen::VectorXd UpdateInputOf(const LearningState& state,
                              const LearntTrial& trial,
                              const Eigen::VectorXd& commanded) {
  return state.input_from == InputSource::kLog ? trial.applied_input_nm
                                               : commanded;
}

void ReplayLaw(LearningLaw& law, const LearningState& state,
               const std::string& state_path, const TaskLiftedModel* task) {
  Eigen::VectorXd input = Eigen::VectorXd::Zero(state.input_nm.size());
  for (std::size_t k = 0; k < state.trials.size(); ++k) {
    const LearntTrial& trial = state.trials[k];
    Eigen::VectorXd next;
    try {
      next = law.Update(UpdateInputOf(state, trial, input),
                        task != nullptr ? task->Weighted(trial.error_rad)
                                        : trial.error_rad);
    } catch (const std::exception& error) {
      throw LearningStateError(
          fmt::format("{}: trials[{}]: replaying the {} update failed: {}",
                      state_path, k, state.law, error.what()));
    }
    if (next.size() != input.size() || !next.allFinite()) {
      throw LearningStateError(fmt::format(
          "{}: trials[{}]: replaying the {} update gave a {} input", state_path,
          k, state.law,
          next.size() != input.size() ? "wrong-size" : "non-finite"));
    }
    input = std::move(next);
  }
  // Bit for bit: memcmp also tells -0 from +0, which == does not.
  if (std::memcmp(input.data(), state.input_nm.data(),
                  sizeof(double) * static_cast<std::size_t>(input.size())) !=
      0) {
    Eigen::Index worst = 0;
    const double gap = (input - state.input_nm).cwiseAbs().maxCoeff(&worst);
    throw LearningStateError(fmt::format(
        "{}: input_nm: the {} law replayed over the {} recorded trials gives "
        "another input (up to {:.3g} N m apart, sample {} channel {}): the "
        "state was edited, or written by another law build or by a law that "
        "is not deterministic",
        state_path, state.law, state.trials.size(), gap, worst / 3, worst % 3));
  }
}

}  // namespace hbird
