// Physics of the shipped model: Table 2 mass and inertia, torque-to-
// acceleration, the mixer's signs (eq. 53) and the gyroscopic coupling.
#include "hbird/plant/plant.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "hbird/plant/attitude.h"
#include "hbird/trial/trial_runner.h"
#include "tests/support/hummingbird_values.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

using testing::kArm;
using testing::kIxx;
using testing::kIyy;
using testing::kIzz;
using testing::kMass;
using testing::kThrust;
// RotorS k_m * k_f, N m/(rad/s)^2
constexpr double kRotorDrag = testing::kMomentConstant * kThrust;

TEST(PlantTest, CompiledMassAndInertiaAreTable2) {
  const Plant plant = Plant::Load(testing::IdealPlantSettings());
  const mjModel* m = plant.model();
  const int body = plant.body_id();
  EXPECT_NEAR(m->body_mass[body], kMass, 1e-12);
  // The moving assembly is one body: nothing else carries mass.
  EXPECT_NEAR(m->body_subtreemass[body], kMass, 1e-12);
  EXPECT_NEAR(m->body_inertia[3 * body + 0], kIxx, 1e-12);
  EXPECT_NEAR(m->body_inertia[3 * body + 1], kIyy, 1e-12);
  EXPECT_NEAR(m->body_inertia[3 * body + 2], kIzz, 1e-12);
  // Principal axes are the body axes and the CoM is at the pivot.
  EXPECT_NEAR(m->body_iquat[4 * body], 1.0, 1e-12);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(m->body_ipos[3 * body + i], 0.0);
}

TEST(PlantTest, AllocationIsEquation53WithAlternatingYawRow) {
  const Plant plant = Plant::Load(testing::IdealPlantSettings());
  Eigen::Matrix4d expected;
  expected << kThrust, kThrust, kThrust, kThrust,  //
      0, kArm * kThrust, 0, -kArm * kThrust,       //
      kArm * kThrust, 0, -kArm * kThrust, 0,       //
      kRotorDrag, -kRotorDrag, kRotorDrag, -kRotorDrag;
  EXPECT_LT((plant.rotors().allocation() - expected).cwiseAbs().maxCoeff(),
            1e-6 * kRotorDrag);
  EXPECT_DOUBLE_EQ(plant.rotors().omega_max_rad_s(), 838.0);     // RotorS
  EXPECT_DOUBLE_EQ(plant.rotors().rotor_inertia_kgm2(), 47e-6);  // Table 2
}

// Angular acceleration (body axes) of the body at rest at level attitude
// with rotor controls `w` and an extra body torque `torque_nm`.
Eigen::Vector3d BodyAcceleration(const Plant& plant, const Eigen::Vector4d& w,
                                 const Eigen::Vector3d& torque_nm) {
  UniqueMjData data = MakeData(plant.model());
  plant.ResetToInitialState(data.get());
  for (int i = 0; i < 4; ++i) data->ctrl[plant.actuator_ids()[i]] = w[i];
  for (int i = 0; i < 3; ++i) {
    data->qfrc_applied[plant.dof_address() + i] = torque_nm[i];
  }
  mj_forward(plant.model(), data.get());
  return Eigen::Map<const Eigen::Vector3d>(data->qacc + plant.dof_address());
}

TEST(PlantTest, PureBodyTorqueGivesTorqueOverInertia) {
  const Plant plant = Plant::Load(testing::IdealPlantSettings());
  const Eigen::Vector4d trim = plant.TrimControl();
  const double inertia[3] = {kIxx, kIyy, kIzz};
  for (int axis = 0; axis < 3; ++axis) {
    const double tau = 2e-3;  // N m
    const Eigen::Vector3d acc =
        BodyAcceleration(plant, trim, tau * Eigen::Vector3d::Unit(axis));
    EXPECT_NEAR(acc[axis], tau / inertia[axis], 0.01 * tau / inertia[axis])
        << "axis " << axis;
    for (int other = 0; other < 3; ++other) {
      if (other != axis) EXPECT_NEAR(acc[other], 0.0, 1e-9);
    }
  }
}

TEST(PlantTest, EachTorqueThroughTheMixerTurnsOnlyItsOwnAxisWithItsSign) {
  const Plant plant = Plant::Load(testing::IdealPlantSettings());
  const double inertia[3] = {kIxx, kIyy, kIzz};
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {1.0, -1.0}) {
      const double tau = sign * 1e-3;  // N m, u2 / u3 / u4
      const Eigen::Vector4d w = plant.rotors().Mix(
          plant.collective_thrust_n(), tau * Eigen::Vector3d::Unit(axis));
      for (int i = 0; i < 4; ++i) {
        ASSERT_GE(w[i], 0.0);
        ASSERT_LE(w[i], plant.rotors().max_control());
      }
      const Eigen::Vector3d acc =
          BodyAcceleration(plant, w, Eigen::Vector3d::Zero());
      EXPECT_NEAR(acc[axis], tau / inertia[axis],
                  0.01 * std::abs(tau) / inertia[axis]);
      for (int other = 0; other < 3; ++other) {
        if (other != axis)
          EXPECT_NEAR(acc[other], 0.0, 1e-6 * std::abs(acc[axis]));
      }
    }
  }
}

TEST(PlantTest, RollTorqueRaisesLeftRotorAndYawTorqueTheClockwisePair) {
  // Eq. 53 read off the mixer: +u2 speeds rotor 2 (left, +y) and slows 4;
  // +u3 speeds rotor 1 (aft) and slows 3; +u4 speeds 1 and 3.
  const Plant plant = Plant::Load(testing::IdealPlantSettings());
  const Eigen::Vector4d trim = plant.TrimControl();
  const double t = plant.collective_thrust_n();
  const Eigen::Vector4d roll = plant.rotors().Mix(t, {1e-3, 0, 0}) - trim;
  const Eigen::Vector4d pitch = plant.rotors().Mix(t, {0, 1e-3, 0}) - trim;
  const Eigen::Vector4d yaw = plant.rotors().Mix(t, {0, 0, 1e-4}) - trim;
  EXPECT_GT(roll[1], 0);
  EXPECT_LT(roll[3], 0);
  EXPECT_NEAR(roll[0], 0, 1e-6);
  EXPECT_GT(pitch[0], 0);
  EXPECT_LT(pitch[2], 0);
  EXPECT_NEAR(pitch[1], 0, 1e-6);
  EXPECT_GT(yaw[0], 0);
  EXPECT_GT(yaw[2], 0);
  EXPECT_LT(yaw[1], 0);
  EXPECT_LT(yaw[3], 0);
}

TEST(PlantTest, GyroscopicCouplingHasTheSignOfTheStateEquations) {
  // The paper's state equations (section 3.3): roll gets +q a2 Omega_bar,
  // pitch gets -p a4 Omega_bar, with Omega_bar = Omega1 - Omega2 + Omega3 -
  // Omega4 (eq. 54's sign; eq. 55 as printed has the pitch sign flipped,
  // which no cross product -omega x h can give).
  const Plant plant = Plant::Load(testing::IdealPlantSettings());
  const RotorSet& rotors = plant.rotors();
  const Eigen::Vector4d w(150.0 * 150.0, 120.0 * 120.0, 150.0 * 150.0,
                          120.0 * 120.0);
  const double omega_bar = 150.0 - 120.0 + 150.0 - 120.0;  // rad/s
  const double jp = 47e-6;
  const double p = 0.3, q = -0.2, r = 0.1;  // rad/s
  const Eigen::Vector3d tau = rotors.GyroscopicTorque({p, q, r}, w);
  EXPECT_NEAR(tau.x(), q * jp * omega_bar, 1e-15);
  EXPECT_NEAR(tau.y(), -p * jp * omega_bar, 1e-15);
  EXPECT_NEAR(tau.z(), 0.0, 1e-15);
}

TEST(TrialRunnerTest, GyroscopicTorqueCouplesPitchRateIntoRoll) {
  // +u4 speeds up the CW pair (Omega_bar > 0) and +u3 pitches the body up at
  // q = alpha t; the runner's gyroscopic torque then rolls it at
  // q Jp Omega_bar / Ixx, i.e. roll(t) = Jp Omega_bar alpha t^3 / (6 Ixx).
  // Everything else (Euler's q r (Iyy - Izz) term) is the same with the
  // effect on and off, so the difference isolates it.
  const int rows = 101;  // 1 s
  Eigen::MatrixXd torque = Eigen::MatrixXd::Zero(rows, 3);
  const double pitch_torque = 1e-3, yaw_torque = 1e-3;  // N m
  torque.col(1).setConstant(pitch_torque);
  torque.col(2).setConstant(yaw_torque);
  double roll_at_end[2];
  Eigen::Vector4d w;
  for (bool gyroscopic : {false, true}) {
    PlantSettings settings = testing::IdealPlantSettings(Integrator::kRk4);
    settings.gyroscopic = gyroscopic;
    const Plant plant = Plant::Load(settings);
    w = plant.rotors().Mix(plant.collective_thrust_n(),
                           {0, pitch_torque, yaw_torque});
    TrialRunner runner(plant, {0.01, rows, {}});
    const TrialRecord record =
        runner.Run(1, torque, Eigen::MatrixXd::Zero(rows, 3));
    ASSERT_FALSE(record.diverged);
    roll_at_end[gyroscopic] = record.output_rad(rows - 1, 0);
  }
  const double omega_bar =
      std::sqrt(w[0]) - std::sqrt(w[1]) + std::sqrt(w[2]) - std::sqrt(w[3]);
  ASSERT_GT(omega_bar, 0.0);
  const double alpha = pitch_torque / kIyy;
  const double expected = 47e-6 * omega_bar * alpha / (6.0 * kIxx);
  EXPECT_GT(roll_at_end[1] - roll_at_end[0], 0.0);
  EXPECT_NEAR(roll_at_end[1] - roll_at_end[0], expected, 0.05 * expected);
}

TEST(PlantTest, EulerAnglesOfKnownRotations) {
  // 0.3 rad about x, then compose yaw 0.2 and pitch -0.1 (ZYX).
  double quat[4];
  const double roll = 0.3, pitch = -0.1, yaw = 0.2;
  const Eigen::Quaterniond q =
      Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
      Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
      Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
  quat[0] = q.w(), quat[1] = q.x(), quat[2] = q.y(), quat[3] = q.z();
  const Eigen::Vector3d angles = EulerZyxFromQuaternion(quat);
  EXPECT_NEAR(angles[0], roll, 1e-12);
  EXPECT_NEAR(angles[1], pitch, 1e-12);
  EXPECT_NEAR(angles[2], yaw, 1e-12);
  EXPECT_NEAR(TiltAngle(quat), std::acos(std::cos(roll) * std::cos(pitch)),
              1e-12);
}

TEST(PlantTest, MissingModelFileIsAOneLineError) {
  PlantSettings settings = testing::IdealPlantSettings();
  settings.model_file = "/nonexistent/stand.xml";
  try {
    Plant::Load(settings);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_THAT(what, HasSubstr("/nonexistent/stand.xml"));
    EXPECT_THAT(what, HasSubstr("plant.model_file"));
    EXPECT_THAT(what, Not(HasSubstr("\n")));
  }
}

TEST(TrialRunnerTest, RollTorqueHeldForOneSecondGivesHalfAlphaTSquared) {
  const Plant plant =
      Plant::Load(testing::IdealPlantSettings(Integrator::kRk4));
  const int rows = 101;  // 1 s at 10 ms
  TrialRunner runner(plant, {0.01, rows, {}});
  Eigen::MatrixXd torque = Eigen::MatrixXd::Zero(rows, 3);
  torque.col(0).setConstant(1e-3);  // N m
  const TrialRecord record =
      runner.Run(1, torque, Eigen::MatrixXd::Zero(rows, 3));
  ASSERT_FALSE(record.diverged);
  const double expected = 0.5 * (1e-3 / kIxx) * 1.0 * 1.0;  // rad at t = 1 s
  EXPECT_NEAR(record.output_rad(rows - 1, 0), expected, 0.01 * expected);
  EXPECT_NEAR(record.output_rad(rows - 1, 1), 0.0, 1e-9);
  EXPECT_NEAR(record.applied_torque_nm(0, 0), 1e-3, 1e-12);
  EXPECT_EQ(record.saturated_samples, 0);
}

TEST(TrialRunnerTest, TorqueBeyondRotorAuthorityIsClippedAndCounted) {
  const Plant plant = Plant::Load(testing::IdealPlantSettings());
  const int rows = 21;
  TrialRunner runner(plant, {0.01, rows, {}});
  // About hover each rotor has W_h = m g / (4 b); 1 N m of roll asks rotor 4
  // for W_h - 1 / (2 l b) < 0 (clipped to 0) and rotor 2 for
  // W_h + 1 / (2 l b) (below Omega_max^2), so the roll torque made is
  // l b (W_h + 1 / (2 l b)) = l m g / 4 + 0.5 N m.
  Eigen::MatrixXd torque = Eigen::MatrixXd::Zero(rows, 3);
  torque.block(0, 0, 10, 1).setConstant(1.0);
  const TrialRecord record =
      runner.Run(1, torque, Eigen::MatrixXd::Zero(rows, 3));
  EXPECT_EQ(record.saturated_samples, 10);
  const double applied = kArm * kMass * 9.81 / 4.0 + 0.5;
  EXPECT_NEAR(record.applied_torque_nm(0, 0), applied, 1e-9);
}

TEST(TrialRunnerTest, DivergingTrialIsFlaggedNotCrashed) {
  const Plant plant = Plant::Load(testing::IdealPlantSettings());
  const int rows = 201;
  TrialRunner runner(plant, {0.01, rows, {}});
  Eigen::MatrixXd torque = Eigen::MatrixXd::Zero(rows, 3);
  torque.col(1).setConstant(
      0.05);  // ~4.7 rad/s^2: past the tilt limit in 0.6 s
  const TrialRecord record =
      runner.Run(1, torque, Eigen::MatrixXd::Zero(rows, 3));
  EXPECT_TRUE(record.diverged);
  EXPECT_THAT(record.divergence_reason, HasSubstr("tilt"));
}

}  // namespace
}  // namespace hbird

namespace hbird {
namespace {

// Roll acceleration of the body released at roll `tilt` from rest.
double RollAccelerationAtTilt(const Plant& plant, double tilt) {
  UniqueMjData data = MakeData(plant.model());
  plant.ResetToInitialState(data.get());
  double* q = data->qpos + plant.qpos_address();
  q[0] = std::cos(tilt / 2), q[1] = std::sin(tilt / 2), q[2] = 0, q[3] = 0;
  mj_forward(plant.model(), data.get());
  return data->qacc[plant.dof_address()];
}

TEST(PlantTest, ComAboveThePivotMakesAnInvertedPendulum) {
  // m g h sin(phi) / (Ixx + m h^2): away from level above the pivot, back
  // toward it below. Both through the scenario's plant.com_offset_m and
  // through a perturbed copy (MuJoCo's compiled "inertial frame = body
  // frame" shortcut must not hide the edit).
  constexpr double kTilt = 0.1, kHeight = 0.002;
  const double expected = kMass * 9.81 * kHeight * std::sin(kTilt) /
                          (kIxx + kMass * kHeight * kHeight);
  PlantSettings above = testing::IdealPlantSettings();
  above.com_offset_m = {0, 0, kHeight};
  EXPECT_NEAR(RollAccelerationAtTilt(Plant::Load(above), kTilt), expected,
              0.01 * expected);
  PlantSettings below = testing::IdealPlantSettings();
  below.com_offset_m = {0, 0, -kHeight};
  EXPECT_NEAR(RollAccelerationAtTilt(Plant::Load(below), kTilt), -expected,
              0.01 * expected);

  const Plant nominal = Plant::Load(testing::IdealPlantSettings());
  EXPECT_NEAR(RollAccelerationAtTilt(nominal, kTilt), 0.0, 1e-12);
  PerturbationSettings perturbation;
  perturbation.com_offset_m = {0, 0, kHeight};
  const Plant perturbed = Plant::Perturbed(nominal, perturbation);
  EXPECT_NEAR(RollAccelerationAtTilt(perturbed, kTilt), expected,
              0.01 * expected);
  EXPECT_NEAR(RollAccelerationAtTilt(nominal, kTilt), 0.0, 1e-12);  // untouched
}

}  // namespace
}  // namespace hbird
