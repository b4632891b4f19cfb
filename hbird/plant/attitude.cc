#include "hbird/plant/attitude.h"

#include <algorithm>
#include <cmath>

namespace hbird {

Eigen::Quaterniond QuaternionFromEulerZyx(const Eigen::Vector3d& rpy_rad) {
  return Eigen::AngleAxisd(rpy_rad[2], Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(rpy_rad[1], Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(rpy_rad[0], Eigen::Vector3d::UnitX());
}

void EulerZyxToWxyz(const Eigen::Vector3d& rpy_rad, double* wxyz) {
  const Eigen::Quaterniond q = QuaternionFromEulerZyx(rpy_rad);
  wxyz[0] = q.w(), wxyz[1] = q.x(), wxyz[2] = q.y(), wxyz[3] = q.z();
}

Eigen::Vector3d EulerZyxFromQuaternion(const double* q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double roll =
      std::atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y));
  const double sin_pitch = std::clamp(2.0 * (w * y - z * x), -1.0, 1.0);
  const double yaw =
      std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
  return {roll, std::asin(sin_pitch), yaw};
}

double TiltAngle(const double* q) {
  const double cos_tilt = 1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2]);
  return std::acos(std::clamp(cos_tilt, -1.0, 1.0));
}

}  // namespace hbird
