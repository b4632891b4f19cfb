#include "hbird/trial/trial_runner.h"

#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <random>
#include <stdexcept>

#include "hbird/plant/attitude.h"
#include "hbird/trial/mujoco_warnings.h"

namespace hbird {
namespace {

int StepsPerSample(double sample_period_s, double timestep_s) {
  const double ratio = sample_period_s / timestep_s;
  const long steps = std::lround(ratio);
  if (steps < 1 || std::abs(ratio - steps) > 1e-9 * ratio) {
    throw std::invalid_argument(
        fmt::format("timing.sample_period_s ({} s) must be a whole multiple of "
                    "plant.timestep_s ({} s)",
                    sample_period_s, timestep_s));
  }
  return static_cast<int>(steps);
}

bool IsFinite(const double* v, int n) {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

}  // namespace

TrialSettings TrialSettingsOf(const Scenario& scenario, int num_samples) {
  TrialSettings settings;
  settings.sample_period_s = scenario.timing.sample_period_s;
  settings.num_samples = num_samples;
  settings.feedback = scenario.feedback;
  settings.initial_angle_std_rad = scenario.stand.initial_angle_std_rad;
  settings.initial_rate_std_radps = scenario.stand.initial_rate_std_radps;
  settings.seed = scenario.seed;
  return settings;
}

Eigen::Matrix<double, 6, 1> TrialRunner::ScatterInitialState(
    int trial, mjData* data) const {
  Eigen::Matrix<double, 6, 1> drawn = Eigen::Matrix<double, 6, 1>::Zero();
  bool any = false;
  for (int i = 0; i < 3; ++i) {
    any |= settings_.initial_angle_std_rad[i] > 0 ||
           settings_.initial_rate_std_radps[i] > 0;
  }
  if (!any) return drawn;
  std::mt19937_64 rng(DeriveSeed(settings_.seed, kInitialStateStream,
                                 static_cast<std::uint64_t>(trial)));
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int i = 0; i < 3; ++i) {
    drawn[i] = settings_.initial_angle_std_rad[i] * normal(rng);
  }
  for (int i = 0; i < 3; ++i) {
    drawn[3 + i] = settings_.initial_rate_std_radps[i] * normal(rng);
  }
  EulerZyxToWxyz(Eigen::Vector3d(drawn[0], drawn[1], drawn[2]),
                 data->qpos + plant_.qpos_address());
  for (int i = 0; i < 3; ++i) {
    data->qvel[plant_.dof_address() + i] = drawn[3 + i];
  }
  return drawn;
}

TrialRunner::TrialRunner(const Plant& plant, const TrialSettings& settings)
    : plant_(plant),
      settings_(settings),
      data_(MakeData(plant.model())),
      steps_per_sample_(StepsPerSample(settings.sample_period_s,
                                       plant.model()->opt.timestep)) {
  const double tau = plant.settings().motor_time_constant_s;
  // Exact discretisation of W' = (W_cmd - W) / tau over one physics step.
  lag_blend_ =
      tau > 0 ? 1.0 - std::exp(-plant.model()->opt.timestep / tau) : 1.0;
}

Wrench TrialRunner::ApplyDisturbances() {
  const mjModel* m = plant_.model();
  mjData* d = data_.get();
  const int body = plant_.body_id();
  // Frames must be those of the current state: mj_step1 computed them on
  // the Euler path; RK4 steps without it, so compute them here.
  if (m->opt.integrator != mjINT_EULER) mj_kinematics(m, d);
  BodyState state;
  state.time_s = d->time;
  state.body_to_world =
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat +
                                                                     9 * body);
  state.pivot_m = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body);
  state.com_m = Eigen::Map<const Eigen::Vector3d>(d->xipos + 3 * body);
  state.angular_velocity_radps =
      state.body_to_world *
      Eigen::Map<const Eigen::Vector3d>(d->qvel + plant_.dof_address());
  state.rotor_speed_radps = rotor_control_.cwiseMax(0.0).cwiseSqrt();
  const Wrench wrench = disturbances_->Evaluate(state);
  Eigen::Map<Eigen::Vector3d>(d->xfrc_applied + 6 * body) = wrench.force_n;
  Eigen::Map<Eigen::Vector3d>(d->xfrc_applied + 6 * body + 3) =
      wrench.torque_nm;
  return wrench;
}

bool TrialRunner::Step(const Eigen::Vector3d& torque_nm,
                       Eigen::Vector3d* applied_sum,
                       Eigen::Matrix<double, 6, 1>* wrench_sum) {
  const mjModel* m = plant_.model();
  mjData* d = data_.get();
  const bool euler = m->opt.integrator == mjINT_EULER;
  if (euler) mj_step1(m, d);

  const double* quat = d->qpos + plant_.qpos_address();
  const Eigen::Map<const Eigen::Vector3d> body_rate(d->qvel +
                                                    plant_.dof_address());
  Eigen::Vector3d command = torque_nm;
  const FeedbackSettings& fb = settings_.feedback;
  if (fb.enabled) {
    const Eigen::Vector3d angles = EulerZyxFromQuaternion(quat);
    for (int i = 0; i < 3; ++i) {
      command[i] -=
          fb.kp_nm_per_rad[i] * angles[i] + fb.kd_nms_per_rad[i] * body_rate[i];
    }
  }

  const RotorSet& rotors = plant_.rotors();
  Eigen::Vector4d wanted = rotors.Mix(plant_.collective_thrust_n(), command);
  bool clipped = false;
  for (int i = 0; i < 4; ++i) {
    if (wanted[i] < 0.0 || wanted[i] > rotors.max_control()) {
      clipped = true;
      wanted[i] = std::clamp(wanted[i], 0.0, rotors.max_control());
    }
  }
  rotor_control_ += lag_blend_ * (wanted - rotor_control_);
  const auto& ids = plant_.actuator_ids();
  for (int i = 0; i < 4; ++i) d->ctrl[ids[i]] = rotor_control_[i];
  *applied_sum += rotors.Torque(rotor_control_);

  // Ball-joint dofs are body axes, so a body torque is their force.
  Eigen::Map<Eigen::Vector3d> joint_force(d->qfrc_applied +
                                          plant_.dof_address());
  joint_force = plant_.SmoothFrictionTorque(body_rate.data());
  if (plant_.settings().gyroscopic) {
    joint_force += rotors.GyroscopicTorque(body_rate, rotor_control_);
  }

  if (disturbances_ != nullptr && !disturbances_->empty()) {
    const Wrench wrench = ApplyDisturbances();
    wrench_sum->head<3>() += wrench.force_n;
    wrench_sum->tail<3>() += wrench.torque_nm;
  }

  if (euler) {
    mj_step2(m, d);
  } else {
    mj_step(m, d);
  }
  return clipped;
}

TrialRecord TrialRunner::Run(int trial, const Eigen::MatrixXd& ilc_torque_nm,
                             const Eigen::MatrixXd& reference_rad) {
  const int samples = settings_.num_samples;
  if (ilc_torque_nm.rows() != samples || ilc_torque_nm.cols() != 3 ||
      reference_rad.rows() != samples || reference_rad.cols() != 3) {
    throw std::invalid_argument(fmt::format(
        "TrialRunner::Run: expected {} x 3 input and reference, got {} x {} "
        "and {} x {}",
        samples, ilc_torque_nm.rows(), ilc_torque_nm.cols(),
        reference_rad.rows(), reference_rad.cols()));
  }
  const mjModel* m = plant_.model();
  mjData* d = data_.get();
  plant_.ResetToInitialState(d);
  ScatterInitialState(trial, d);
  for (int i = 0; i < 4; ++i)
    rotor_control_[i] = d->ctrl[plant_.actuator_ids()[i]];

  TrialRecord record;
  record.trial = trial;
  record.time_s = Eigen::VectorXd::LinSpaced(
      samples, 0.0, (samples - 1) * settings_.sample_period_s);
  record.reference_rad = reference_rad;
  record.output_rad = Eigen::MatrixXd::Zero(samples, 3);
  record.requested_torque_nm = ilc_torque_nm;
  record.applied_torque_nm = Eigen::MatrixXd::Zero(samples, 3);
  record.disturbance_wrench = Eigen::MatrixXd::Zero(samples, 6);
  record.qpos = Eigen::MatrixXd::Zero(samples, m->nq);
  ClearMujocoWarnings(d);
  // A warning MuJoCo raised in the steps after the last recorded sample.
  std::optional<MujocoWarning> warning;
  double warning_time_s = 0.0;

  for (int n = 0; n < samples; ++n) {
    const double* quat = d->qpos + plant_.qpos_address();
    const double tilt = TiltAngle(quat);
    if (warning) {
      // MuJoCo reset the state after warning: what follows is not a flight.
      record.diverged = true;
      record.mujoco_warning = warning->name;
      record.mujoco_warning_time_s = warning_time_s;
      record.divergence_reason = fmt::format(
          "the simulation became unstable: MuJoCo warned {} ({}, info {}) at "
          "t = {:.4f} s",
          warning->name, warning->meaning, warning->info, warning_time_s);
    } else if (!IsFinite(d->qpos, m->nq) || !IsFinite(d->qvel, m->nv)) {
      record.diverged = true;
      record.divergence_reason = fmt::format(
          "the simulation became unstable (non-finite state) at t = {:.3f} s",
          n * settings_.sample_period_s);
    } else if (tilt > plant_.settings().tilt_limit_rad) {
      record.diverged = true;
      record.divergence_reason = fmt::format(
          "tilt {:.3f} rad exceeded plant.tilt_limit_rad = {} at t = {:.3f} s",
          tilt, plant_.settings().tilt_limit_rad,
          n * settings_.sample_period_s);
    }
    if (record.diverged) {
      // Keep the rows that were simulated; mark the rest as missing.
      const int rest = samples - n;
      record.output_rad.bottomRows(rest).setConstant(std::nan(""));
      record.applied_torque_nm.bottomRows(rest).setConstant(std::nan(""));
      record.qpos.bottomRows(rest).setConstant(std::nan(""));
      break;
    }
    record.output_rad.row(n) = EulerZyxFromQuaternion(quat).transpose();
    record.qpos.row(n) = Eigen::Map<const Eigen::RowVectorXd>(d->qpos, m->nq);
    if (n == samples - 1) break;  // the last row is a measurement only

    const Eigen::Vector3d torque = ilc_torque_nm.row(n).transpose();
    Eigen::Vector3d applied_sum = Eigen::Vector3d::Zero();
    Eigen::Matrix<double, 6, 1> wrench_sum =
        Eigen::Matrix<double, 6, 1>::Zero();
    bool clipped = false;
    for (int s = 0; s < steps_per_sample_; ++s) {
      // Our own clock: MuJoCo's d->time goes back to 0 when it resets.
      const double step_time_s =
          n * settings_.sample_period_s + s * m->opt.timestep;
      const double time_before_s = d->time;
      clipped |= Step(torque, &applied_sum, &wrench_sum);
      warning = RaisedMujocoWarning(d, time_before_s);
      if (warning) {
        warning_time_s = step_time_s;
        break;
      }
    }
    record.applied_torque_nm.row(n) =
        (applied_sum / steps_per_sample_).transpose();
    record.disturbance_wrench.row(n) =
        (wrench_sum / steps_per_sample_).transpose();
    if (clipped) ++record.saturated_samples;
  }
  return record;
}

}  // namespace hbird
