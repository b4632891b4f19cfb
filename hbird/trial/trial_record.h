// Everything recorded about one trial, one row per ILC sample.
#ifndef HBIRD_TRIAL_TRIAL_RECORD_H_
#define HBIRD_TRIAL_TRIAL_RECORD_H_

#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <vector>

namespace hbird {

struct TrialRecord {
  int trial = 0;  // 1-based
  // Row n is ILC sample n (time n * Ts, n = 0..S-1, S = N + max r). Columns
  // are roll, pitch, yaw unless stated.
  Eigen::VectorXd time_s;
  Eigen::MatrixXd reference_rad;  // S x 3, r(t)
  Eigen::MatrixXd output_rad;     // S x 3, ZYX Euler angles at t
  // S x 3, what the law saw: output_rad delayed and with noise
  // (measurement_model.h); equal to output_rad for an ideal measurement.
  Eigen::MatrixXd measured_rad;
  Eigen::MatrixXd requested_torque_nm;  // S x 3, ILC input held over sample
  // S x 3, mean body torque actually produced by the rotors over the sample
  // (ILC + feedback, after clipping Omega^2 to [0, Omega_max^2]).
  Eigen::MatrixXd applied_torque_nm;
  // S x 6, mean disturbance wrench over the sample: world-frame force (N) and
  // torque (N m) at the body CoM, as written to xfrc_applied.
  Eigen::MatrixXd disturbance_wrench;
  Eigen::MatrixXd qpos;       // S x nq, state at t (for replay and rendering)
  int saturated_samples = 0;  // ILC samples in which any rotor was clipped
  std::vector<std::uint64_t> disturbance_seeds;  // one per disturbance
  std::uint64_t measurement_seed = 0;
  bool diverged = false;
  std::string divergence_reason;  // empty unless diverged
  // The MuJoCo warning that made the trial diverge (mujoco_warnings.h), its
  // name ("mjWARN_BADQVEL") and the simulation time of the step that raised
  // it; empty name if none.
  std::string mujoco_warning;
  double mujoco_warning_time_s = 0.0;
};

}  // namespace hbird

#endif  // HBIRD_TRIAL_TRIAL_RECORD_H_
