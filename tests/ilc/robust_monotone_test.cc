// The robust monotone-convergence conditions against their closed forms on
// a scalar plant: the lifted ||I - G_true L||_2 for gradient ILC under a
// pure gain error (notes: converges iff 0 < gamma < 2 / (beta ||G||^2)),
// the frequency-domain circle condition of a first-order plant, and the
// lifted norm approaching the frequency-domain one on long trials.
#include "hbird/ilc/robust_monotone.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "hbird/ilc/lifted_model.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;

// y(n+1) = a y(n) + b u(n): first Markov parameter b, relative degree 1.
DiscreteLinearModel ScalarFirstOrder(double a, double b) {
  DiscreteLinearModel m;
  m.a = Eigen::MatrixXd::Constant(1, 1, a);
  m.b = Eigen::MatrixXd::Constant(1, 1, b);
  m.c = Eigen::MatrixXd::Constant(1, 1, 1.0);
  m.sample_period_s = 0.01;
  return m;
}

Eigen::MatrixXd LiftedScalar(double a, double b, int n) {
  return DenseLiftedModel(ScalarFirstOrder(a, b), n, {1}).matrix();
}

TEST(RobustMonotoneTest, OneSampleIsTheScalarContraction) {
  // N = 1: G = [b], L = [l]: ||1 - gamma b l||.
  const Eigen::MatrixXd g = Eigen::MatrixXd::Constant(1, 1, 0.5);
  const Eigen::MatrixXd l = Eigen::MatrixXd::Constant(1, 1, 3.0);
  EXPECT_NEAR(MonotoneNorm(1.2 * g, l), std::abs(1.0 - 1.2 * 0.5 * 3.0), 1e-15);
  EXPECT_TRUE(CertifiedMonotone(MonotoneNorm(1.2 * g, l)));   // 0.8
  EXPECT_FALSE(CertifiedMonotone(MonotoneNorm(1.4 * g, l)));  // 1.1
}

TEST(RobustMonotoneTest, GradientUnderGainErrorMatchesTheClosedForm) {
  const int n = 40;
  const Eigen::MatrixXd g = LiftedScalar(0.9, 0.2, n);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(g);
  const double s_max = svd.singularValues()(0);
  const double s_min = svd.singularValues()(n - 1);
  const double beta = 1.0 / (s_max * s_max);
  const Eigen::MatrixXd learning = beta * g.transpose();
  // I - gamma beta G G^T has eigenvalues 1 - gamma beta s_i^2.
  for (double gamma : {0.3, 1.0, 1.7, 1.99, 2.01, 2.5}) {
    const double expected =
        std::max(std::abs(1.0 - gamma * beta * s_max * s_max),
                 std::abs(1.0 - gamma * beta * s_min * s_min));
    const double norm = MonotoneNorm(gamma * g, learning);
    EXPECT_NEAR(norm, expected, 1e-12) << gamma;
    // Certified exactly below gamma = 2 / (beta ||G||^2) = 2.
    EXPECT_EQ(CertifiedMonotone(norm), gamma < 2.0) << gamma;
  }
}

TEST(RobustMonotoneTest, FrequencyConditionOfAFirstOrderPlant) {
  // |G(e^jw)|^2 = b^2 / |e^jw - a|^2, largest at w = 0 (a > 0), smallest at
  // w = pi; with G_true = gamma G the symbol 1 - beta gamma |G|^2 is real.
  const double a = 0.8, b = 0.1, beta = 3.0;
  const DiscreteLinearModel nominal = ScalarFirstOrder(a, b);
  for (double gamma : {0.5, 1.0, 1.5, 2.0}) {
    const DiscreteLinearModel truth = ScalarFirstOrder(a, gamma * b);
    const FrequencyCondition f =
        GradientFrequencyCondition(nominal, truth, 0, beta, 201);
    ASSERT_TRUE(f.evaluated);
    const double c = beta * gamma * b * b;
    const double expected = std::max(std::abs(1.0 - c / ((1 - a) * (1 - a))),
                                     std::abs(1.0 - c / ((1 + a) * (1 + a))));
    EXPECT_NEAR(f.worst, expected, 1e-12) << gamma;
    EXPECT_NEAR(f.margin, 1.0 - expected, 1e-12);
    // The circle condition: beta gamma b^2 / (1 - a)^2 < 2.
    EXPECT_EQ(f.holds, c / ((1 - a) * (1 - a)) < 2.0) << gamma;
  }
}

TEST(RobustMonotoneTest,
     LiftedNormApproachesTheFrequencyConditionOnLongTrials) {
  // For a long trial the lifted error map's norm tends to the symbol's
  // supremum (Toeplitz operators); here gamma puts the worst case at w = 0.
  const double a = 0.5, b = 0.1, gamma = 1.0;
  const double beta = 2.5 * (1 - a) * (1 - a) / (b * b);  // sup |.| = 1.5
  const FrequencyCondition f = GradientFrequencyCondition(
      ScalarFirstOrder(a, b), ScalarFirstOrder(a, gamma * b), 0, beta, 513);
  ASSERT_NEAR(f.worst, 1.5, 1e-12);
  EXPECT_NEAR(f.worst_omega_rad_per_sample, 0.0, 1e-12);
  const Eigen::MatrixXd g = LiftedScalar(a, b, 400);
  const double lifted = MonotoneNorm(gamma * g, beta * g.transpose());
  EXPECT_NEAR(lifted, f.worst, 0.01);
  EXPECT_LE(lifted, f.worst + 1e-9);
}

TEST(RobustMonotoneTest, DelayEntersAsAPhaseAndBreaksTheCondition) {
  // A one-sample delay on a plant whose gradient step is near the bound
  // turns the real symbol complex: the worst value grows past 1.
  const double a = 0.5, b = 0.1;
  const double beta = 1.5 * (1 - a) * (1 - a) / (b * b);
  const DiscreteLinearModel m = ScalarFirstOrder(a, b);
  const FrequencyCondition none =
      GradientFrequencyCondition(m, m, 0, beta, 257);
  const FrequencyCondition delayed =
      GradientFrequencyCondition(m, m, 1, beta, 257);
  EXPECT_TRUE(none.holds);
  EXPECT_GT(delayed.worst, none.worst);
  // |1 - c e^{-jw}/|e^jw - a|^2| at w = pi is 1 + c / (1 + a)^2.
  EXPECT_GE(delayed.worst, 1.0 + beta * b * b / ((1 + a) * (1 + a)) - 1e-12);
}

TEST(RobustMonotoneTest, UnstableModelIsNotEvaluated) {
  const FrequencyCondition f = GradientFrequencyCondition(
      ScalarFirstOrder(0.5, 0.1), ScalarFirstOrder(1.0, 0.1), 0, 1.0, 16);
  EXPECT_FALSE(f.evaluated);
  EXPECT_FALSE(f.holds);
  EXPECT_THAT(f.not_evaluated, HasSubstr("true model is not Schur stable"))
      << f.not_evaluated;
}

}  // namespace
}  // namespace hbird
