// The stand's attitude in its two forms: ZYX (aerospace) Euler angles roll,
// pitch, yaw (rad; the scenario's references, the recorded outputs) and the
// ball joint's unit quaternion in MuJoCo's order (w, x, y, z), mapping body
// to world axes: q = Rz(yaw) Ry(pitch) Rx(roll). The one conversion every
// part uses (trial runner, feasibility check, renderer); Eigen only.
#ifndef HBIRD_PLANT_ATTITUDE_H_
#define HBIRD_PLANT_ATTITUDE_H_

#include <Eigen/Geometry>

namespace hbird {

// Quaternion of ZYX Euler angles (roll, pitch, yaw) in rad.
Eigen::Quaterniond QuaternionFromEulerZyx(const Eigen::Vector3d& rpy_rad);

// The same, written as MuJoCo holds it: wxyz[0..3] = (w, x, y, z).
void EulerZyxToWxyz(const Eigen::Vector3d& rpy_rad, double* wxyz);

// ZYX Euler angles (roll, pitch, yaw) in rad of a unit quaternion (w, x, y,
// z); pitch in [-pi/2, pi/2].
Eigen::Vector3d EulerZyxFromQuaternion(const double* wxyz);

// Angle between body z and world z (rad).
double TiltAngle(const double* wxyz);

}  // namespace hbird

#endif  // HBIRD_PLANT_ATTITUDE_H_
