// The joint identifiability analysis on Jacobians whose answers are known
// by hand: two parameters that trade off exactly, and the linearised
// interval of one parameter against sigma / |J|.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "hbird/fit/fit_identifiability.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;

TEST(JointIdentifiabilityTest,
     TwoColumnsThatCancelLeaveTheirProductUndetermined) {
  // Residuals that depend on ln a - ln b only: J = [g, -g].
  Eigen::MatrixXd jacobian(3, 2);
  jacobian << 0.5, -0.5, 1.0, -1.0, -0.3, 0.3;
  const JointIdentifiability joint = AnalyseJacobian(
      jacobian, {"ln(a)", "ln(b)"}, {}, Eigen::VectorXd::Zero(3), 0.01);
  ASSERT_EQ(joint.singular_values.size(), 2u);
  EXPECT_NEAR(joint.singular_values[0],
              std::sqrt(2.0) * std::sqrt(0.25 + 1.0 + 0.09), 1e-12);
  EXPECT_NEAR(joint.singular_values[1], 0.0, 1e-12);
  EXPECT_TRUE(std::isinf(joint.condition_number) ||
              joint.condition_number > 1e12);
  ASSERT_EQ(joint.undetermined.size(), 1u);
  // Moving ln a and ln b together changes nothing: a * b is not determined.
  EXPECT_NEAR(joint.undetermined[0].exponents[0], 1.0, 1e-9);
  EXPECT_NEAR(joint.undetermined[0].exponents[1], 1.0, 1e-9);
  EXPECT_THAT(joint.undetermined[0].text, HasSubstr("ln(a)^1"));
}

TEST(JointIdentifiabilityTest, MoreParametersThanResidualsHaveANullSpace) {
  Eigen::MatrixXd jacobian(1, 2);
  jacobian << 1.0, 2.0;
  const JointIdentifiability joint =
      AnalyseJacobian(jacobian, {"a", "b"}, {}, Eigen::VectorXd::Zero(1), 0.01);
  ASSERT_EQ(joint.singular_values.size(), 2u);
  EXPECT_EQ(joint.singular_values[1], 0.0);
  ASSERT_EQ(joint.undetermined.size(), 1u);
  // The null direction is orthogonal to (1, 2): (1, -0.5) scaled.
  EXPECT_NEAR(
      joint.undetermined[0].exponents[1] / joint.undetermined[0].exponents[0],
      -0.5, 1e-9);
}

TEST(JointIdentifiabilityTest,
     LinearisedSigmaIsResidualSigmaOverTheColumnNorm) {
  // One parameter, independent residuals of sigma 0.02 each (u_0 = 0):
  // sigma_c = sigma / |J|.
  Eigen::MatrixXd jacobian(2, 1);
  jacobian << 3.0, 4.0;
  const Eigen::MatrixXd c = LogRatioCovariance({0.0, 0.02, 0.02});
  const JointIdentifiability joint =
      AnalyseJacobian(jacobian, {"ln(a)"}, c, Eigen::Vector2d(0.01, 0.0), 0.01);
  ASSERT_EQ(joint.coordinate_sigma.size(), 1u);
  EXPECT_NEAR(joint.coordinate_sigma[0], 0.02 / 5.0, 1e-12);
  // Residuals the uncertainty explains (chi^2 = 0.25 over 1 dof) leave the
  // interval as it is (never narrowed); residuals of chi^2 = 5 widen it by
  // sqrt(5): the model, not the data, limits the fit.
  EXPECT_NEAR(joint.chi_square, 0.25, 1e-12);
  EXPECT_NEAR(joint.reduced_chi_square, 0.25, 1e-12);
  const JointIdentifiability large = AnalyseJacobian(
      jacobian, {"ln(a)"}, c, Eigen::Vector2d(0.04, 0.02), 0.01);
  EXPECT_NEAR(large.reduced_chi_square, 5.0, 1e-12);
  EXPECT_NEAR(large.coordinate_sigma[0], std::sqrt(5.0) * 0.02 / 5.0, 1e-12);
  // The shared reference trial correlates the residuals: C = u_k^2 I + u_0^2.
  const Eigen::MatrixXd shared = LogRatioCovariance({0.1, 0.2, 0.3});
  EXPECT_NEAR(shared(0, 0), 0.01 + 0.04, 1e-15);
  EXPECT_NEAR(shared(0, 1), 0.01, 1e-15);
  EXPECT_NEAR(shared(1, 1), 0.01 + 0.09, 1e-15);
  // An undetermined direction makes both parameters' intervals unbounded.
  Eigen::MatrixXd flat(2, 2);
  flat << 1.0, -1.0, 2.0, -2.0;
  const JointIdentifiability none =
      AnalyseJacobian(flat, {"a", "b"}, LogRatioCovariance({0.01, 0.01, 0.01}),
                      Eigen::VectorXd::Zero(2), 0.01);
  EXPECT_TRUE(std::isinf(none.coordinate_sigma[0]));
  EXPECT_TRUE(std::isinf(none.coordinate_sigma[1]));
}

}  // namespace
}  // namespace hbird
