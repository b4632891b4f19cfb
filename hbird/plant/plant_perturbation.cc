// Plant::Perturbed: the true plant of a model-mismatch study (plant.h).
#include <fmt/format.h>

#include "hbird/plant/plant.h"

namespace hbird {

Plant Plant::Perturbed(const Plant& nominal,
                       const PerturbationSettings& perturbation) {
  const PerturbationSettings& p = perturbation;
  Plant plant;
  plant.settings_ = nominal.settings_;
  plant.model_ = CopyModel(nominal.model());  // the nominal model never changes
  plant.rotors_ = nominal.rotors_;
  plant.body_id_ = nominal.body_id_;
  plant.qpos_address_ = nominal.qpos_address_;
  plant.dof_address_ = nominal.dof_address_;
  plant.actuator_ids_ = nominal.actuator_ids_;
  plant.collective_thrust_n_ = nominal.collective_thrust_n_;

  mjModel* m = plant.model_.get();
  const int body = plant.body_id_;
  InvalidateInertialShortcuts(m, body);
  m->body_mass[body] *= p.mass_scale;
  for (int i = 0; i < 3; ++i) {
    // body_inertia is the principal inertia about the CoM (diaginertia).
    m->body_inertia[3 * body + i] *= p.inertia_scale[i];
    m->body_ipos[3 * body + i] += p.com_offset_m[i];
    plant.settings_.com_offset_m[i] += p.com_offset_m[i];
    if (p.joint_damping_nms_per_rad >= 0) {
      m->dof_damping[plant.dof_address_ + i] = p.joint_damping_nms_per_rad;
    }
  }
  if (p.joint_damping_nms_per_rad >= 0) {
    plant.settings_.joint_damping_nms_per_rad = p.joint_damping_nms_per_rad;
  }
  if (p.joint_frictionloss_nm >= 0) {
    plant.settings_.joint_frictionloss_nm = p.joint_frictionloss_nm;
  }
  plant.smooth_friction_nm_ = nominal.smooth_friction_nm_;
  plant.ApplyJointFriction(m);  // in the nominal plant's friction model
  // The trial runner and the linearisation read the lag from the settings.
  if (p.motor_time_constant_s >= 0) {
    plant.settings_.motor_time_constant_s = p.motor_time_constant_s;
  }
  for (int a : plant.actuator_ids_) {
    for (int k = 0; k < 3; ++k) {
      m->actuator_gear[6 * a + k] *= p.thrust_coefficient_scale;
      m->actuator_gear[6 * a + 3 + k] *= p.drag_coefficient_scale;
    }
    // Arm length: the rotor's distance from the hub in the body's x-y plane;
    // its height above the arms is kept.
    const int site = m->actuator_trnid[2 * a];
    m->site_pos[3 * site] *= p.arm_length_scale;
    m->site_pos[3 * site + 1] *= p.arm_length_scale;
  }
  // Derived constants (subtree mass, inverse weights, actuator lengths)
  // follow the edited model.
  UniqueMjData data = MakeData(m);
  mj_setConst(m, data.get());
  return plant;
}

}  // namespace hbird
