#include "hbird/plant/rotor_set.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hbird/base/error_kinds.h"

namespace hbird {

RotorSet::RotorSet(const Eigen::Matrix4d& allocation,
                   const std::array<double, 4>& spin_direction,
                   double rotor_inertia_kgm2, double omega_max_rad_s)
    : allocation_(allocation),
      spin_(spin_direction),
      rotor_inertia_kgm2_(rotor_inertia_kgm2),
      omega_max_rad_s_(omega_max_rad_s) {
  Eigen::FullPivLU<Eigen::Matrix4d> lu(allocation_);
  if (!lu.isInvertible()) {
    throw InputError(
        "rotor allocation matrix is singular: the four rotors cannot produce "
        "independent thrust, roll, pitch and yaw torque");
  }
  mixer_ = lu.inverse();
}

Eigen::Vector3d RotorSet::GyroscopicTorque(
    const Eigen::Vector3d& body_rate, const Eigen::Vector4d& control) const {
  double net_spin_rad_s = 0.0;
  for (int i = 0; i < 4; ++i) {
    net_spin_rad_s += spin_[i] * std::sqrt(std::max(control[i], 0.0));
  }
  const Eigen::Vector3d momentum(0.0, 0.0,
                                 rotor_inertia_kgm2_ * net_spin_rad_s);
  return -body_rate.cross(momentum);
}

}  // namespace hbird
