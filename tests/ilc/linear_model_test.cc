// Discretisation, composition, Markov parameters and relative degrees, and
// the paper's analytic attitude model built from them.
#include "hbird/ilc/linear_model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <stdexcept>

#include "hbird/ilc/analytic_model.h"
#include "tests/support/relative_error.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;

constexpr double kInertiaKgm2 = 10.7e-3;
constexpr double kSamplePeriodS = 0.01;

// angle'' = torque / I: states (angle, rate).
struct DoubleIntegrator {
  Eigen::MatrixXd a = (Eigen::MatrixXd(2, 2) << 0, 1, 0, 0).finished();
  Eigen::MatrixXd b = (Eigen::MatrixXd(2, 1) << 0, 1 / kInertiaKgm2).finished();
  Eigen::MatrixXd c = (Eigen::MatrixXd(1, 2) << 1, 0).finished();
};

using testing::RelativeError;

TEST(LinearModelTest, ZeroOrderHoldOfDoubleIntegratorIsExact) {
  const DoubleIntegrator plant;
  const DiscreteLinearModel model =
      DiscretiseZeroOrderHold(plant.a, plant.b, plant.c, kSamplePeriodS);
  const double ts = kSamplePeriodS;
  const Eigen::Matrix2d expected_a =
      (Eigen::Matrix2d() << 1, ts, 0, 1).finished();
  const Eigen::Vector2d expected_b(ts * ts / (2 * kInertiaKgm2),
                                   ts / kInertiaKgm2);
  EXPECT_LT(RelativeError(model.a, expected_a), 1e-14);
  EXPECT_LT(RelativeError(model.b, expected_b), 1e-13);
  EXPECT_NEAR(model.b(0, 0), ts * ts / (2 * kInertiaKgm2), 1e-15);
  EXPECT_EQ(model.sample_period_s, ts);
}

TEST(LinearModelTest, EulerHasRelativeDegreeTwoZeroOrderHoldOne) {
  const DoubleIntegrator plant;
  const DiscreteLinearModel euler =
      DiscretiseEuler(plant.a, plant.b, plant.c, kSamplePeriodS);
  const DiscreteLinearModel zoh =
      DiscretiseZeroOrderHold(plant.a, plant.b, plant.c, kSamplePeriodS);
  EXPECT_EQ(RelativeDegrees(euler), std::vector<int>{2});
  EXPECT_EQ(RelativeDegrees(zoh), std::vector<int>{1});
  // Euler's first non-zero parameter is C A B = Ts^2 / I, twice ZOH's C B.
  EXPECT_DOUBLE_EQ(MarkovParameter(euler, 0)(0, 0), 0.0);
  EXPECT_NEAR(MarkovParameter(euler, 1)(0, 0),
              kSamplePeriodS * kSamplePeriodS / kInertiaKgm2, 1e-15);
}

TEST(LinearModelTest, ComposingHeldStepsEqualsOneLongStep) {
  // A damped, sprung, coupled system so that A^k and sum A^i B are not trivial.
  Eigen::MatrixXd a(3, 3);
  a << 0, 1, 0, -4, -0.3, 0.5, 0.2, 0, -1.5;
  Eigen::MatrixXd b(3, 2);
  b << 0, 0.1, 2, 0, 0.3, -1;
  const Eigen::MatrixXd c = Eigen::MatrixXd::Identity(3, 3);
  const double step_s = 0.001;
  const int steps = 10;
  const DiscreteLinearModel composed =
      ComposeHeldInput(DiscretiseZeroOrderHold(a, b, c, step_s), steps);
  const DiscreteLinearModel direct =
      DiscretiseZeroOrderHold(a, b, c, steps * step_s);
  EXPECT_LT(RelativeError(composed.a, direct.a), 1e-12);
  EXPECT_LT(RelativeError(composed.b, direct.b), 1e-12);
  EXPECT_NEAR(composed.sample_period_s, steps * step_s, 1e-15);
}

TEST(LinearModelTest, ComposeHeldInputRejectsZeroSteps) {
  const DoubleIntegrator plant;
  const DiscreteLinearModel model =
      DiscretiseEuler(plant.a, plant.b, plant.c, kSamplePeriodS);
  EXPECT_THROW(ComposeHeldInput(model, 0), std::invalid_argument);
}

TEST(LinearModelTest, MarkovParameterIsCAPowerB) {
  Eigen::MatrixXd a(2, 2);
  a << 0.5, 1, 0, 2;
  const DiscreteLinearModel model{a, Eigen::MatrixXd::Identity(2, 2),
                                  Eigen::MatrixXd::Identity(2, 2), 1.0};
  // A^3 by hand: [[0.125, 5.25], [0, 8]].
  Eigen::MatrixXd expected(2, 2);
  expected << 0.125, 5.25, 0, 8;
  EXPECT_LT(RelativeError(MarkovParameter(model, 3), expected), 1e-15);
  EXPECT_THROW(MarkovParameter(model, -1), std::invalid_argument);
}

TEST(LinearModelTest, RelativeDegreesIgnoreNoiseBelowTolerance) {
  const DoubleIntegrator plant;
  DiscreteLinearModel model =
      DiscretiseEuler(plant.a, plant.b, plant.c, kSamplePeriodS);
  // Finite-difference-like noise on C B: 1e-11 of the first real parameter.
  model.b(0, 0) = 1e-11 * MarkovParameter(model, 1)(0, 0);
  ASSERT_NE(MarkovParameter(model, 0)(0, 0), 0.0);
  EXPECT_EQ(RelativeDegrees(model, 1e-6), std::vector<int>{2});
  // A tolerance below the noise sees it as a real parameter.
  EXPECT_EQ(RelativeDegrees(model, 1e-13), std::vector<int>{1});
}

TEST(LinearModelTest, RelativeDegreesArePerChannel) {
  // Chain x0 <- x1 <- x2 <- u: reading x2, x1, x0 gives degrees 1, 2, 3.
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(3, 3);
  a(0, 1) = 1;
  a(1, 2) = 1;
  const Eigen::MatrixXd b = Eigen::Vector3d(0, 0, 1);
  Eigen::MatrixXd c(3, 3);
  c << 0, 0, 1, 0, 1, 0, 1, 0, 0;
  const DiscreteLinearModel model{a, b, c, 1.0};
  EXPECT_EQ(RelativeDegrees(model), (std::vector<int>{1, 2, 3}));
  // A channel that never responds has no relative degree.
  DiscreteLinearModel deaf = model;
  deaf.c.row(1).setZero();
  EXPECT_THROW(RelativeDegrees(deaf), std::runtime_error);
}

TEST(LinearModelTest, CheckDimensionsNamesTheMismatch) {
  DiscreteLinearModel model{Eigen::MatrixXd::Identity(3, 3),
                            Eigen::MatrixXd::Zero(2, 1),
                            Eigen::MatrixXd::Zero(1, 3), 1.0};
  try {
    CheckDimensions(model);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_THAT(std::string(error.what()), HasSubstr("2x1")) << error.what();
  }
  model.b = Eigen::MatrixXd::Zero(3, 1);
  EXPECT_NO_THROW(CheckDimensions(model));
  model.c = Eigen::MatrixXd::Zero(1, 2);
  EXPECT_THROW(CheckDimensions(model), std::invalid_argument);
}

TEST(AnalyticModelTest, OpenLoopRollFirstMarkovParameterIsZohValue) {
  const AnalyticStandParameters plant;
  const DiscreteLinearModel model =
      AnalyticAttitudeModel(plant, PdGains{}, 0.001, kSamplePeriodS,
                            AnalyticDiscretisation::kZeroOrderHold);
  ASSERT_EQ(model.num_states(), 6);
  ASSERT_EQ(model.num_inputs(), 3);
  ASSERT_EQ(model.num_outputs(), 3);
  const Eigen::MatrixXd first = MarkovParameter(model, 0);
  const double ts = kSamplePeriodS;
  for (int axis = 0; axis < 3; ++axis) {
    const double expected = ts * ts / (2 * plant.inertia_kgm2[axis]);
    EXPECT_NEAR(first(axis, axis), expected, 1e-10 * expected) << axis;
  }
  // The axes are decoupled about level attitude.
  EXPECT_LT((first - Eigen::MatrixXd(first.diagonal().asDiagonal())).norm(),
            1e-15);
  EXPECT_EQ(RelativeDegrees(model), (std::vector<int>{1, 1, 1}));
}

TEST(AnalyticModelTest, EulerFormHasRelativeDegreeTwo) {
  const AnalyticStandParameters plant;
  const DiscreteLinearModel model = AnalyticAttitudeModel(
      plant, PdGains{}, 0.001, kSamplePeriodS, AnalyticDiscretisation::kEuler);
  EXPECT_EQ(RelativeDegrees(model), (std::vector<int>{2, 2, 2}));
  EXPECT_NEAR(MarkovParameter(model, 1)(2, 2),
              kSamplePeriodS * kSamplePeriodS / plant.inertia_kgm2[2], 1e-15);
}

TEST(AnalyticModelTest, PdClosedLoopIsStableWithDcGainOneOverKp) {
  AnalyticStandParameters plant;
  plant.joint_damping_nms_per_rad = 0.002;
  PdGains gains;
  gains.kp_nm_per_rad = {0.5, 0.6, 0.8};
  gains.kd_nms_per_rad = {0.05, 0.06, 0.09};
  for (const AnalyticDiscretisation method :
       {AnalyticDiscretisation::kZeroOrderHold,
        AnalyticDiscretisation::kEuler}) {
    const DiscreteLinearModel model =
        AnalyticAttitudeModel(plant, gains, 0.001, kSamplePeriodS, method);
    const double spectral_radius = model.a.eigenvalues().cwiseAbs().maxCoeff();
    EXPECT_LT(spectral_radius, 1.0);
    // Steady state of x = A x + B u: y = C (I - A)^{-1} B u = u / kp.
    const Eigen::MatrixXd dc_gain =
        model.c * (Eigen::MatrixXd::Identity(6, 6) - model.a)
                      .partialPivLu()
                      .solve(model.b);
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_NEAR(dc_gain(axis, axis), 1.0 / gains.kp_nm_per_rad[axis], 1e-9);
    }
    EXPECT_LT(
        (dc_gain - Eigen::MatrixXd(dc_gain.diagonal().asDiagonal())).norm(),
        1e-12);
  }
}

TEST(AnalyticModelTest, OpenLoopIsNotStable) {
  // Guards the previous test: without feedback the integrators sit on |z| = 1.
  const DiscreteLinearModel model = AnalyticAttitudeModel(
      AnalyticStandParameters{}, PdGains{}, 0.001, kSamplePeriodS,
      AnalyticDiscretisation::kZeroOrderHold);
  EXPECT_NEAR(model.a.eigenvalues().cwiseAbs().maxCoeff(), 1.0, 1e-12);
}

TEST(AnalyticModelTest, RejectsSamplePeriodNotAWholeNumberOfSteps) {
  EXPECT_THROW(
      AnalyticAttitudeModel(AnalyticStandParameters{}, PdGains{}, 0.001, 0.0105,
                            AnalyticDiscretisation::kZeroOrderHold),
      std::invalid_argument);
  EXPECT_NO_THROW(
      AnalyticAttitudeModel(AnalyticStandParameters{}, PdGains{}, 0.001, 0.003,
                            AnalyticDiscretisation::kZeroOrderHold));
}

}  // namespace
}  // namespace hbird
