#include "hbird/plant/plant.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "hbird/plant/mjcf_loader.h"
#include "hbird/plant/model_names.h"

namespace hbird {
namespace {

int RequireId(const mjModel* m, mjtObj type, const char* name,
              const std::string& file, const char* what) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) {
    throw ModelError(
        fmt::format("{}: the model has no {} named '{}'", file, what, name));
  }
  return id;
}

// Wrench of rotor `actuator` per unit control, about the body frame origin
// (the pivot), in body axes: force along the site's gear axis and its torque.
Eigen::Matrix<double, 4, 1> RotorColumn(const mjModel* m, int actuator) {
  const int site = m->actuator_trnid[2 * actuator];
  const double* gear = m->actuator_gear + 6 * actuator;
  double site_rot[9];
  mju_quat2Mat(site_rot, m->site_quat + 4 * site);
  Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rot(site_rot);
  const Eigen::Vector3d force =
      rot * Eigen::Vector3d(gear[0], gear[1], gear[2]);
  const Eigen::Vector3d couple =
      rot * Eigen::Vector3d(gear[3], gear[4], gear[5]);
  const Eigen::Vector3d pos(m->site_pos[3 * site], m->site_pos[3 * site + 1],
                            m->site_pos[3 * site + 2]);
  Eigen::Matrix<double, 4, 1> column;
  column << force.z(), pos.cross(force) + couple;
  return column;
}

}  // namespace

bool Plant::HasCamera(const std::string& name) const {
  return mj_name2id(model_.get(), mjOBJ_CAMERA, name.c_str()) >= 0;
}

Plant Plant::Load(const PlantSettings& settings) {
  const std::string& file = settings.model_file;
  if (!std::filesystem::exists(file)) {
    throw ModelError(
        fmt::format("{}: model file not found (plant.model_file)", file));
  }
  // Every file the model names read through the bounded reader first.
  UniqueMjModel model = LoadMjcfModel(file);
  mjModel* m = model.get();

  Plant plant;
  plant.settings_ = settings;
  plant.body_id_ = RequireId(m, mjOBJ_BODY, model_names::kBody, file, "body");
  const int joint =
      RequireId(m, mjOBJ_JOINT, model_names::kBallJoint, file, "joint");
  if (m->jnt_type[joint] != mjJNT_BALL ||
      m->jnt_bodyid[joint] != plant.body_id_) {
    throw ModelError(
        fmt::format("{}: joint '{}' must be a ball joint of body '{}'", file,
                    model_names::kBallJoint, model_names::kBody));
  }
  if (m->nv != 3 || m->nq != 4) {
    throw ModelError(fmt::format(
        "{}: expected the stand's 3 rotational dofs only, found nv = {}", file,
        m->nv));
  }
  plant.qpos_address_ = m->jnt_qposadr[joint];
  plant.dof_address_ = m->jnt_dofadr[joint];

  // Overrides from the scenario.
  m->opt.timestep = settings.timestep_s;
  m->opt.integrator =
      settings.integrator == Integrator::kRk4 ? mjINT_RK4 : mjINT_EULER;
  InvalidateInertialShortcuts(m, plant.body_id_);
  for (int i = 0; i < 3; ++i) {
    m->body_ipos[3 * plant.body_id_ + i] = settings.com_offset_m[i];
    if (settings.joint_damping_nms_per_rad >= 0) {
      m->dof_damping[plant.dof_address_ + i] =
          settings.joint_damping_nms_per_rad;
    }
  }
  if (plant.settings_.joint_frictionloss_nm < 0) {  // -1: the file's
    plant.settings_.joint_frictionloss_nm =
        m->dof_frictionloss[plant.dof_address_];
  }
  plant.ApplyJointFriction(m);
  if (settings.omega_max_rad_s > 0) {
    for (const char* name : model_names::kRotors) {
      const int a = mj_name2id(m, mjOBJ_ACTUATOR, name);
      if (a >= 0) {
        m->actuator_ctrlrange[2 * a + 1] =
            settings.omega_max_rad_s * settings.omega_max_rad_s;
      }
    }
  }

  // Rotors: site transmissions with ctrlrange [0, Omega_max^2].
  Eigen::Matrix4d allocation;
  std::array<double, 4> spin{};
  double max_control = -1.0;
  for (int i = 0; i < 4; ++i) {
    const int a =
        RequireId(m, mjOBJ_ACTUATOR, model_names::kRotors[i], file, "actuator");
    if (m->actuator_trntype[a] != mjTRN_SITE) {
      throw ModelError(
          fmt::format("{}: actuator '{}' must use a site transmission", file,
                      model_names::kRotors[i]));
    }
    if (!m->actuator_ctrllimited[a] || m->actuator_ctrlrange[2 * a] != 0.0) {
      throw ModelError(
          fmt::format("{}: actuator '{}' needs ctrlrange=\"0 Omega_max^2\"",
                      file, model_names::kRotors[i]));
    }
    const double upper = m->actuator_ctrlrange[2 * a + 1];
    if (max_control >= 0 && upper != max_control) {
      throw ModelError(fmt::format(
          "{}: rotors must share one ctrlrange (Omega_max^2)", file));
    }
    max_control = upper;
    plant.actuator_ids_[i] = a;
    allocation.col(i) = RotorColumn(m, a);
    // The drag torque reacts against the spin direction.
    spin[i] = allocation(3, i) > 0 ? -1.0 : 1.0;
  }
  const int numeric =
      mj_name2id(m, mjOBJ_NUMERIC, model_names::kRotorInertiaNumeric);
  const double rotor_inertia =
      numeric >= 0 ? m->numeric_data[m->numeric_adr[numeric]] : 0.0;
  plant.rotors_ =
      RotorSet(allocation, spin, rotor_inertia, std::sqrt(max_control));

  const double max_thrust = allocation.row(0).sum() * max_control;
  // Hover: the thrust that would hold the vehicle's own weight, from the
  // model's mass and gravity (on the stand the pivot carries it).
  const double hover_thrust =
      m->body_subtreemass[plant.body_id_] * mju_norm3(m->opt.gravity);
  plant.collective_thrust_n_ = settings.collective_thrust_n >= 0
                                   ? settings.collective_thrust_n
                                   : hover_thrust;
  if (settings.collective_thrust_n < 0 && hover_thrust > max_thrust) {
    throw ModelError(fmt::format(
        "{}: plant.omega_max_rad_s: {:.4g} rad/s cannot hover: four rotors "
        "give at most {:.4g} N (4 b Omega_max^2), the weight m g is {:.4g} N; "
        "expected at least {:.4g} rad/s",
        file, std::sqrt(max_control), max_thrust, hover_thrust,
        std::sqrt(hover_thrust / allocation.row(0).sum())));
  }
  if (plant.collective_thrust_n_ > max_thrust) {
    throw ModelError(
        fmt::format("{}: plant.collective_thrust_n: expected at most {:.4g} N "
                    "(4 b Omega_max^2), got {:.4g}",
                    file, max_thrust, plant.collective_thrust_n_));
  }
  plant.model_ = std::move(model);
  return plant;
}

void Plant::ApplyJointFriction(mjModel* m) {
  const bool smooth = settings_.friction_model == FrictionModel::kSmooth;
  for (int i = 0; i < 3; ++i) {
    m->dof_frictionloss[dof_address_ + i] =
        smooth ? 0.0 : settings_.joint_frictionloss_nm;
  }
  smooth_friction_nm_ = smooth ? settings_.joint_frictionloss_nm : 0.0;
}

Eigen::Vector3d Plant::TorqueAuthority() const {
  const Eigen::Vector4d trim = TrimControl();
  const double max_control = rotors_.max_control();
  Eigen::Vector3d authority;
  for (int axis = 0; axis < 3; ++axis) {
    // W = trim + t m: the largest |t| for which every W_i stays in
    // [0, Omega_max^2], in both directions; the smaller of the two.
    const Eigen::Vector4d per_nm = rotors_.mixer().col(1 + axis);
    double up = std::numeric_limits<double>::infinity();
    double down = up;
    for (int i = 0; i < 4; ++i) {
      const double slope = per_nm[i];
      if (slope > 0) {
        up = std::min(up, (max_control - trim[i]) / slope);
        down = std::min(down, trim[i] / slope);
      } else if (slope < 0) {
        up = std::min(up, trim[i] / -slope);
        down = std::min(down, (max_control - trim[i]) / -slope);
      }
    }
    authority[axis] = std::max(0.0, std::min(up, down));
  }
  return authority;
}

std::array<Eigen::Vector3d, 4> Plant::rotor_positions_m() const {
  std::array<Eigen::Vector3d, 4> positions;
  for (int i = 0; i < 4; ++i) {
    const int site = model_->actuator_trnid[2 * actuator_ids_[i]];
    positions[i] =
        Eigen::Map<const Eigen::Vector3d>(model_->site_pos + 3 * site);
  }
  return positions;
}

void Plant::ResetToInitialState(mjData* data) const {
  mj_resetData(model_.get(), data);  // level (qpos0), at rest, t = 0
  const Eigen::Vector4d trim = TrimControl();
  for (int i = 0; i < 4; ++i) data->ctrl[actuator_ids_[i]] = trim[i];
}

void InvalidateInertialShortcuts(mjModel* m, int body) {
  m->body_sameframe[body] = 0;
  m->body_simple[body] = 0;
  for (int j = 0; j < m->body_dofnum[body]; ++j) {
    m->dof_simplenum[m->body_dofadr[body] + j] = 0;
  }
}

}  // namespace hbird
