// The stand's imperfections against hand calculations: the CoM off the
// pivot (pendulum period below, growth rate above), the joint's dry
// friction in both models (breakaway, the smooth model's creep, the
// constraint model's stick), and the seeded initial-state scatter.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "hbird/plant/attitude.h"
#include "hbird/plant/plant.h"
#include "hbird/trial/trial_runner.h"
#include "tests/support/hummingbird_values.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using testing::kGravity;
using testing::kIxx;
using testing::kMass;

// Roll angle every `sample_steps` physics steps after release from rest at
// roll `roll0`, no input beyond the hover trim.
std::vector<double> FreeRoll(const Plant& plant, double roll0, int samples,
                             int sample_steps) {
  UniqueMjData data = MakeData(plant.model());
  plant.ResetToInitialState(data.get());
  double* q = data->qpos + plant.qpos_address();
  q[0] = std::cos(roll0 / 2), q[1] = std::sin(roll0 / 2);
  std::vector<double> roll;
  for (int n = 0; n < samples; ++n) {
    roll.push_back(EulerZyxFromQuaternion(q)[0]);
    for (int s = 0; s < sample_steps; ++s) mj_step(plant.model(), data.get());
  }
  return roll;
}

TEST(StandImperfectionsTest, ComBelowThePivotSwingsAtThePendulumFrequency) {
  constexpr double kHeight = 0.02;  // m below the pivot
  PlantSettings settings = testing::IdealPlantSettings(Integrator::kRk4);
  settings.com_offset_m = {0, 0, -kHeight};
  const Plant plant = Plant::Load(settings);
  const double omega = std::sqrt(kMass * kGravity * kHeight /
                                 (kIxx + kMass * kHeight * kHeight));
  const double period = 2 * M_PI / omega;  // 2.004 s
  const double dt = 0.001;                 // one physics step per sample
  const std::vector<double> roll = FreeRoll(plant, 0.01, 6500, 1);
  // Downward zero crossings, linearly interpolated.
  std::vector<double> crossings;
  for (std::size_t n = 1; n < roll.size(); ++n) {
    if (roll[n - 1] > 0 && roll[n] <= 0) {
      crossings.push_back((n - 1 + roll[n - 1] / (roll[n - 1] - roll[n])) * dt);
    }
  }
  ASSERT_GE(crossings.size(), 3u);
  const double measured =
      (crossings.back() - crossings.front()) / (crossings.size() - 1);
  EXPECT_NEAR(measured, period, 0.002 * period);
}

TEST(StandImperfectionsTest, ComAboveThePivotGrowsLikeAnInvertedPendulum) {
  constexpr double kHeight = 0.02, kRoll0 = 1e-4;
  PlantSettings settings = testing::IdealPlantSettings(Integrator::kRk4);
  settings.com_offset_m = {0, 0, kHeight};
  const Plant plant = Plant::Load(settings);
  const double rate = std::sqrt(kMass * kGravity * kHeight /
                                (kIxx + kMass * kHeight * kHeight));
  const std::vector<double> roll = FreeRoll(plant, kRoll0, 101, 10);
  // theta(t) = theta0 cosh(lambda t) while the angle stays small.
  EXPECT_NEAR(roll[100], kRoll0 * std::cosh(rate * 1.0),
              0.005 * kRoll0 * std::cosh(rate * 1.0));
}

// Roll angle (rad) of a trial with a constant roll torque from rest.
Eigen::VectorXd RollUnderTorque(FrictionModel model, double friction_nm,
                                double torque_nm, int rows) {
  PlantSettings settings = testing::IdealPlantSettings();
  settings.joint_frictionloss_nm = friction_nm;
  settings.friction_model = model;
  const Plant plant = Plant::Load(settings);
  TrialRunner runner(plant, {0.01, rows, {}});
  Eigen::MatrixXd torque = Eigen::MatrixXd::Zero(rows, 3);
  torque.col(0).setConstant(torque_nm);
  const TrialRecord record =
      runner.Run(1, torque, Eigen::MatrixXd::Zero(rows, 3));
  EXPECT_FALSE(record.diverged);
  return record.output_rad.col(0);
}

constexpr double kFriction = 2e-4;  // N m, the realistic preset

TEST(StandImperfectionsTest, AboveBreakawayBothModelsAccelerateByTheExcess) {
  // tau = 4 F_c: once sliding, alpha = (tau - F_c) / I.
  const double alpha = 3 * kFriction / kIxx;
  for (FrictionModel model :
       {FrictionModel::kSmooth, FrictionModel::kConstraint}) {
    const Eigen::VectorXd roll =
        RollUnderTorque(model, kFriction, 4 * kFriction, 101);
    // Second difference over 0.5 .. 1 s.
    const double measured =
        (roll[100] - 2 * roll[75] + roll[50]) / (0.25 * 0.25);
    EXPECT_NEAR(measured, alpha, 0.02 * alpha)
        << (model == FrictionModel::kSmooth ? "smooth" : "constraint");
  }
}

TEST(StandImperfectionsTest, BelowBreakawaySmoothCreepsConstraintSticks) {
  // tau = F_c / 2. Smooth: terminal creep at omega_s atanh(tau / F_c),
  // reached with time constant I omega_s / F_c = 0.27 s.
  const double omega_s = PlantSettings{}.friction_smoothing_radps;
  const double creep = omega_s * std::atanh(0.5);  // 2.7e-3 rad/s
  const Eigen::VectorXd smooth =
      RollUnderTorque(FrictionModel::kSmooth, kFriction, kFriction / 2, 301);
  EXPECT_NEAR(smooth[300] - smooth[200], creep * 1.0, 0.02 * creep);
  // Without friction the same torque would have turned it by
  // tau t^2 / (2 I) = 0.042 rad in 3 s.
  const Eigen::VectorXd stuck = RollUnderTorque(FrictionModel::kConstraint,
                                                kFriction, kFriction / 2, 301);
  EXPECT_LT(std::abs(stuck[300] - stuck[200]), 0.1 * creep);
}

TEST(StandImperfectionsTest, InitialScatterIsSeededPerTrialWithItsStd) {
  const Plant plant = Plant::Load(testing::IdealPlantSettings());
  TrialSettings settings{0.01, 11, {}};
  settings.initial_angle_std_rad = {0.01, 0.02, 0.005};
  settings.initial_rate_std_radps = {0.03, 0.0, 0.01};
  settings.seed = 42;
  const TrialRunner runner(plant, settings);
  UniqueMjData data = MakeData(plant.model());
  constexpr int kTrials = 4000;
  Eigen::Matrix<double, 6, 1> sum = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> squares = sum;
  for (int k = 1; k <= kTrials; ++k) {
    plant.ResetToInitialState(data.get());
    const Eigen::Matrix<double, 6, 1> drawn =
        runner.ScatterInitialState(k, data.get());
    // The state holds what was drawn: ZYX angles and body rates.
    const Eigen::Vector3d angles =
        EulerZyxFromQuaternion(data->qpos + plant.qpos_address());
    ASSERT_NEAR((angles - drawn.head<3>()).norm(), 0.0, 1e-12);
    ASSERT_EQ(data->qvel[plant.dof_address()], drawn[3]);
    sum += drawn;
    squares += drawn.cwiseAbs2();
  }
  const double stds[6] = {0.01, 0.02, 0.005, 0.03, 0.0, 0.01};
  for (int i = 0; i < 6; ++i) {
    const double mean = sum[i] / kTrials;
    const double std = std::sqrt(squares[i] / kTrials - mean * mean);
    // 4 standard errors of the mean; the std within 5% (its standard error
    // is 1 / sqrt(2 n) = 1.1%).
    EXPECT_NEAR(mean, 0.0, 4 * stds[i] / std::sqrt(kTrials)) << i;
    EXPECT_NEAR(std, stds[i], 0.05 * stds[i]) << i;
  }

  // Reproducible: another runner with the same seed draws the same state
  // for the same trial; another trial or seed does not.
  const TrialRunner again(plant, settings);
  TrialSettings other_seed = settings;
  other_seed.seed = 43;
  const TrialRunner other(plant, other_seed);
  const auto draw = [&](const TrialRunner& r, int trial) {
    plant.ResetToInitialState(data.get());
    return r.ScatterInitialState(trial, data.get());
  };
  EXPECT_EQ(draw(runner, 7), draw(again, 7));
  EXPECT_NE(draw(runner, 7), draw(runner, 8));
  EXPECT_NE(draw(runner, 7), draw(other, 7));
  // A trial starts where it was drawn.
  Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(11, 3);
  TrialRunner flying(plant, settings);
  const TrialRecord record = flying.Run(7, zero, zero);
  EXPECT_NEAR(
      (record.output_rad.row(0).transpose() - draw(runner, 7).head<3>()).norm(),
      0.0, 1e-12);
}

}  // namespace
}  // namespace hbird
