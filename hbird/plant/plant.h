// The simulated stand: the MJCF model with a scenario's overrides applied,
// plus what hbird reads from it (the rotors, the body and its joint).
// The mjModel is constant once built; each trial runner makes its own mjData.
#ifndef HBIRD_PLANT_PLANT_H_
#define HBIRD_PLANT_PLANT_H_

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <string>

#include "hbird/base/error_kinds.h"
#include "hbird/plant/mujoco_handles.h"
#include "hbird/plant/rotor_set.h"
#include "hbird/scenario/scenario.h"

namespace hbird {

// The model file is missing, does not compile, or is not a stand hbird can
// fly (body, joint, rotors): bad input. what() is one line naming the file.
class ModelError : public InputError {
 public:
  using InputError::InputError;
};

class Plant {
 public:
  // Loads settings.model_file and applies the overrides (time step,
  // integrator, CoM offset, joint damping and friction). Throws ModelError
  // with one line naming the file and the problem.
  static Plant Load(const PlantSettings& settings);

  // The true plant of a model-mismatch study: its own copy of `nominal`'s
  // mjModel with `perturbation` applied (plant_perturbation.cc). The
  // mixer (rotors()) stays the nominal one: it is the controller's belief
  // about the rotors, while the physics uses the perturbed gears and sites.
  static Plant Perturbed(const Plant& nominal,
                         const PerturbationSettings& perturbation);

  Plant(Plant&&) = default;
  Plant& operator=(Plant&&) = default;

  const mjModel* model() const { return model_.get(); }
  // Whether the MJCF defines a camera of this name (render.camera).
  bool HasCamera(const std::string& name) const;
  const PlantSettings& settings() const { return settings_; }
  const RotorSet& rotors() const { return rotors_; }
  int body_id() const { return body_id_; }
  int qpos_address() const { return qpos_address_; }  // ball joint quaternion
  int dof_address() const { return dof_address_; }    // its 3 dofs
  std::array<int, 4> actuator_ids() const { return actuator_ids_; }
  // Rotor thrust points in body axes from the pivot (m).
  std::array<Eigen::Vector3d, 4> rotor_positions_m() const;

  // Largest body torque about each axis alone (N m) that the mixer can
  // produce around the collective thrust without clipping a rotor, the
  // smaller of the two signs.
  Eigen::Vector3d TorqueAuthority() const;

  // The stand joint's smooth dry friction per body axis (friction_model:
  // smooth), -F_c tanh(omega / omega_s); zero for the constraint model,
  // whose friction MuJoCo applies itself.
  Eigen::Vector3d SmoothFrictionTorque(const double* body_rate) const {
    Eigen::Vector3d torque = Eigen::Vector3d::Zero();
    if (smooth_friction_nm_ > 0) {
      const double inverse_scale = 1.0 / settings_.friction_smoothing_radps;
      for (int i = 0; i < 3; ++i) {
        torque[i] =
            -smooth_friction_nm_ * std::tanh(body_rate[i] * inverse_scale);
      }
    }
    return torque;
  }

  // Total thrust around which torques are mixed (N).
  double collective_thrust_n() const { return collective_thrust_n_; }
  // W_i at level attitude with zero torque.
  Eigen::Vector4d TrimControl() const {
    return rotors_.Mix(collective_thrust_n_, Eigen::Vector3d::Zero());
  }

  // The paper's assumption II: every trial starts from the same state
  // (level, at rest, time 0, no applied forces).
  void ResetToInitialState(mjData* data) const;

 private:
  Plant() = default;
  // Puts settings_.joint_frictionloss_nm where settings_.friction_model
  // says: MuJoCo's dof_frictionloss, or the plant's smooth torque.
  void ApplyJointFriction(mjModel* m);

  PlantSettings settings_;
  UniqueMjModel model_;
  RotorSet rotors_;
  int body_id_ = -1;
  int qpos_address_ = -1;
  int dof_address_ = -1;
  std::array<int, 4> actuator_ids_ = {-1, -1, -1, -1};
  double collective_thrust_n_ = 0.0;
  double smooth_friction_nm_ = 0.0;  // F_c of the smooth model, N m
};

// After editing a compiled body's inertial frame (body_ipos): MuJoCo 2.2.2
// compiles "inertial frame = body frame" and "diagonal mass matrix"
// shortcuts (body_sameframe, body_simple, dof_simplenum) that would
// otherwise keep ignoring the new CoM.
void InvalidateInertialShortcuts(mjModel* model, int body);

}  // namespace hbird

#endif  // HBIRD_PLANT_PLANT_H_
