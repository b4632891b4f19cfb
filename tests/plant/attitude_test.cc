// The one Euler/quaternion conversion (attitude.h) against two independent
// computations: the rotation matrix Rz(yaw) Ry(pitch) Rx(roll) written out
// element by element, and MuJoCo's own quaternion algebra (axis-angle
// quaternions multiplied by mju_mulQuat, turned into a matrix by
// mju_quat2Mat).
#include "hbird/plant/attitude.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <array>
#include <cmath>

namespace hbird {
namespace {

// Rz(yaw) Ry(pitch) Rx(roll), row-major, from the elementary rotations.
std::array<double, 9> ZyxMatrixByHand(double roll, double pitch, double yaw) {
  const double cr = std::cos(roll), sr = std::sin(roll);
  const double cp = std::cos(pitch), sp = std::sin(pitch);
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  return {cy * cp,
          cy * sp * sr - sy * cr,
          cy * sp * cr + sy * sr,
          sy * cp,
          sy * sp * sr + cy * cr,
          sy * sp * cr - cy * sr,
          -sp,
          cp * sr,
          cp * cr};
}

constexpr std::array<std::array<double, 3>, 6> kAttitudes = {{
    {0.3, -0.1, 0.2},
    {0.0, 0.0, 0.0},
    {-1.2, 0.7, -2.9},
    {0.096, 0.096, 0.0},
    {2.5, -1.4, 3.0},
    {-0.4, 1.5, 1.0},
}};

TEST(AttitudeTest, QuaternionMatchesTheHandWrittenZyxMatrix) {
  for (const auto& rpy : kAttitudes) {
    double wxyz[4];
    EulerZyxToWxyz(Eigen::Vector3d(rpy[0], rpy[1], rpy[2]), wxyz);
    mjtNum matrix[9];
    mju_quat2Mat(matrix, wxyz);  // MuJoCo's reading of (w, x, y, z)
    const std::array<double, 9> expected =
        ZyxMatrixByHand(rpy[0], rpy[1], rpy[2]);
    for (int i = 0; i < 9; ++i) {
      EXPECT_NEAR(matrix[i], expected[i], 1e-14)
          << "element " << i << " of rpy " << rpy[0] << ", " << rpy[1] << ", "
          << rpy[2];
    }
  }
}

TEST(AttitudeTest, QuaternionEqualsMujocoAxisAngleProduct) {
  const mjtNum x_axis[3] = {1, 0, 0}, y_axis[3] = {0, 1, 0},
               z_axis[3] = {0, 0, 1};
  for (const auto& rpy : kAttitudes) {
    mjtNum qx[4], qy[4], qz[4], qzy[4], expected[4];
    mju_axisAngle2Quat(qx, x_axis, rpy[0]);
    mju_axisAngle2Quat(qy, y_axis, rpy[1]);
    mju_axisAngle2Quat(qz, z_axis, rpy[2]);
    mju_mulQuat(qzy, qz, qy);
    mju_mulQuat(expected, qzy, qx);
    double wxyz[4];
    EulerZyxToWxyz(Eigen::Vector3d(rpy[0], rpy[1], rpy[2]), wxyz);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(wxyz[i], expected[i], 1e-15);
  }
}

TEST(AttitudeTest, EulerAnglesRoundTripInsideThePitchRange) {
  for (const auto& rpy : kAttitudes) {
    double wxyz[4];
    EulerZyxToWxyz(Eigen::Vector3d(rpy[0], rpy[1], rpy[2]), wxyz);
    const Eigen::Vector3d back = EulerZyxFromQuaternion(wxyz);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], rpy[i], 1e-12);
    // Body z against world z: the third column of R, whose z is cp cr.
    EXPECT_NEAR(TiltAngle(wxyz), std::acos(std::cos(rpy[0]) * std::cos(rpy[1])),
                1e-7);
  }
}

TEST(AttitudeTest, PitchOfNinetyDegreesStaysFinite) {
  double wxyz[4];
  EulerZyxToWxyz(Eigen::Vector3d(0.0, M_PI / 2, 0.0), wxyz);
  const Eigen::Vector3d back = EulerZyxFromQuaternion(wxyz);
  EXPECT_TRUE(back.allFinite());
  EXPECT_NEAR(back[1], M_PI / 2, 1e-7);
}

}  // namespace
}  // namespace hbird
