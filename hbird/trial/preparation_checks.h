// What a campaign checks while it prepares, before trial 1, about values
// that read fine one by one but make the plant's simulation, the
// linearised model or the law meaningless together: each failure one
// ScenarioError naming the scenario file and the key (key_location.h).
// `validate` runs the same preparation, so it refuses what `run` refuses.
#ifndef HBIRD_TRIAL_PREPARATION_CHECKS_H_
#define HBIRD_TRIAL_PREPARATION_CHECKS_H_

#include <Eigen/Dense>

#include "hbird/ilc/lifted_model.h"
#include "hbird/plant/plant.h"
#include "hbird/scenario/scenario.h"

namespace hbird {

// The PD stabiliser runs once per physics step (explicit in its torque):
// semi-implicit Euler keeps the loop stable only while sqrt(kp / I) dt and
// kd dt / I stay below 2, and accurate well below. Refused from half that.
inline constexpr double kMaxFeedbackStepProduct = 1.0;

// feedback.kp_nm_per_rad / kd_nms_per_rad against each axis' inertia about
// the pivot (the compiled model's) and plant.timestep_s.
void CheckFeedbackGains(const Scenario& scenario, const Plant& plant);

// The sampled reference (rows x 3, rad): finite, roll and pitch inside
// plant.tilt_limit_rad (beyond it every trial is declared diverged), yaw
// inside [-pi, pi] (the measured yaw wraps there).
void CheckSampledReference(const Scenario& scenario,
                           const Eigen::MatrixXd& reference);

// The controller's lifted model G: its largest singular value finite and
// > 0, and the gradient bound 2 / sigma_max^2 it gives finite and > 0.
void CheckLiftedModel(const Scenario& scenario, const LiftedModel& lifted);

}  // namespace hbird

#endif  // HBIRD_TRIAL_PREPARATION_CHECKS_H_
