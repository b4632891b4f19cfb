// The learning task of a scenario (ilc/task_lifted_model.h) over the
// controller's lifted model: the tracking weight of `tracking:` and the
// targets its instants set. The campaign and `hbird learn` build it the same
// way, so both hand a law the same weighted problem. A scenario without
// `tracking:` has no task: the law gets the plain lifted model and the
// error unchanged, the bits of a run before tracking existed.
#ifndef HBIRD_TRIAL_TRACKING_TASK_H_
#define HBIRD_TRIAL_TRACKING_TASK_H_

#include <Eigen/Dense>
#include <array>
#include <memory>

#include "hbird/ilc/task_lifted_model.h"
#include "hbird/laws/law_registry.h"
#include "hbird/scenario/scenario.h"
#include "hbird/trial/campaign_setup.h"

namespace hbird {

// nullptr when scenario.tracking is not Active and no limits are asked
// for. `with_input_limits` (a law whose LawDescription::uses_input_limits):
// the box +-belief.nominal.TorqueAuthority() per channel, the rotors'
// authority about hover on the plant the controller believes in. The task
// refers to `belief.lifted`, which must outlive it. Throws ScenarioError at
// the key of an instant the channel's output cannot reach.
std::unique_ptr<TaskLiftedModel> MakeTrackingTask(
    const Scenario& scenario, const CampaignSetup& belief,
    bool with_input_limits = false);

// Whether the registry's law `name` honours input limits (false if unknown).
bool LawUsesInputLimits(const LawRegistry& registry, const std::string& name);

// The lifted reference (3N) of the sampled `reference` (rows x 3) with each
// instant's target_rad in place: what the error is measured against.
Eigen::VectorXd TrackedReference(const Scenario& scenario,
                                 const CampaignSetup& belief,
                                 const Eigen::MatrixXd& reference);

// The error the law learns from: S e with a task, e itself without one.
Eigen::VectorXd LawError(const TaskLiftedModel* task,
                         const Eigen::VectorXd& error);

// Per channel: the weighted 2-norm sqrt(sum w e^2) and the weighted RMS
// sqrt(sum w e^2 / sum w) (0 where the channel is free, sum w = 0).
struct WeightedNorms {
  std::array<double, 3> two_norm{};
  std::array<double, 3> rms{};
};
WeightedNorms WeightedErrorNorms(const TaskLiftedModel& task,
                                 const Eigen::VectorXd& error);

}  // namespace hbird

#endif  // HBIRD_TRIAL_TRACKING_TASK_H_
