// Runs one trial on the simulated stand: reset to the same initial state,
// step MuJoCo at the physics time step, hold each ILC input over its sample
// (zero-order hold), and record what happened. Steps with mj_step1 / write
// ctrl and applied forces / mj_step2 (RK4: write, then mj_step), so no
// global callback is involved and runners on other threads do not interact.
#ifndef HBIRD_TRIAL_TRIAL_RUNNER_H_
#define HBIRD_TRIAL_TRIAL_RUNNER_H_

#include <Eigen/Dense>

#include "hbird/disturbances/disturbance_set.h"
#include "hbird/plant/mujoco_handles.h"
#include "hbird/plant/plant.h"
#include "hbird/scenario/scenario.h"
#include "hbird/trial/trial_record.h"

namespace hbird {

struct TrialSettings {
  double sample_period_s = 0.01;
  int num_samples = 1000;  // S: rows recorded; the input is held S-1 times
  FeedbackSettings feedback;
  // Initial-state scatter (stand.initial_*_std), drawn per trial from
  // DeriveSeed(seed, kInitialStateStream, trial); zero: the paper's
  // assumption II, every trial from level and rest.
  Vec3 initial_angle_std_rad = {0.0, 0.0, 0.0};
  Vec3 initial_rate_std_radps = {0.0, 0.0, 0.0};
  std::uint64_t seed = 0;
};

// The scenario's settings of one trial (sample period, rows, feedback and
// the stand's initial-state scatter).
TrialSettings TrialSettingsOf(const Scenario& scenario, int num_samples);

class TrialRunner {
 public:
  // `plant` must outlive the runner.
  TrialRunner(const Plant& plant, const TrialSettings& settings);

  // `ilc_torque_nm`: S x 3 body torques (u2, u3, u4); row n is held over
  // [n Ts, (n+1) Ts). `reference_rad`: S x 3, recorded alongside.
  TrialRecord Run(int trial, const Eigen::MatrixXd& ilc_torque_nm,
                  const Eigen::MatrixXd& reference_rad);

  int steps_per_sample() const { return steps_per_sample_; }

  // Sets `data` (already reset) to trial `trial`'s scattered initial state:
  // ZYX angles and body rates from N(0, std^2) per axis. Returns the angles
  // and rates drawn (zero without scatter).
  Eigen::Matrix<double, 6, 1> ScatterInitialState(int trial,
                                                  mjData* data) const;

  // Disturbances summed into xfrc_applied every physics step (not owned;
  // nullptr or empty: none). The caller seeds them before each Run.
  void set_disturbances(DisturbanceSet* disturbances) {
    disturbances_ = disturbances;
  }

 private:
  // One physics step with body torque command `torque_nm`; returns true if
  // any rotor was clipped. Accumulates the applied torque.
  bool Step(const Eigen::Vector3d& torque_nm, Eigen::Vector3d* applied_sum,
            Eigen::Matrix<double, 6, 1>* wrench_sum);
  // Writes the disturbances' wrench at the current state into xfrc_applied.
  Wrench ApplyDisturbances();

  const Plant& plant_;
  TrialSettings settings_;
  UniqueMjData data_;
  int steps_per_sample_ = 1;
  double lag_blend_ = 1.0;  // per-step first-order motor lag factor (1 = none)
  Eigen::Vector4d rotor_control_;  // lagged W_i actually applied
  DisturbanceSet* disturbances_ = nullptr;
};

}  // namespace hbird

#endif  // HBIRD_TRIAL_TRIAL_RUNNER_H_
