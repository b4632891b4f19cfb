// The two structured solvers that share riccati_recursion.h against the
// normal equations solved densely and independently: on outputs of mixed
// relative degree, with a point-to-point output scale that frees some
// samples (s = 0) and weights others, the unconstrained Riccati step and the
// box solver with limits it never reaches give the dense solution; and with
// a box that binds, the box solver's step meets the KKT conditions of the
// dense QP.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "hbird/ilc/lifted_model.h"
#include "hbird/laws/box_constrained_riccati.h"
#include "hbird/laws/norm_optimal_riccati.h"
#include "tests/support/mixed_degree_model.h"

namespace hbird {
namespace {

constexpr int kRecursionSamples = 40;

struct DenseProblem {
  Eigen::MatrixXd hessian;  // (S G)^T Q (S G) + R
  Eigen::VectorXd rhs;      // (S G)^T Q e
};

DenseProblem DenseNormalEquations(const Eigen::VectorXd& q,
                                  const Eigen::VectorXd& r,
                                  const Eigen::VectorXd& scale,
                                  const Eigen::VectorXd& error) {
  const StateSpaceLiftedModel lifted(testing::MixedDegreeModel(),
                                     kRecursionSamples, {1, 2, 3});
  const Eigen::MatrixXd g = scale.asDiagonal() * lifted.ToDense();
  const Eigen::VectorXd q_lifted = q.replicate(kRecursionSamples, 1);
  DenseProblem problem;
  problem.hessian = g.transpose() * q_lifted.asDiagonal() * g;
  problem.hessian.diagonal() += r.replicate(kRecursionSamples, 1);
  problem.rhs = g.transpose() * q_lifted.cwiseProduct(error);
  return problem;
}

class RiccatiRecursionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::mt19937 generator(11);
    std::normal_distribution<double> normal;
    error_.resize(kRecursionSamples * 3);
    for (int i = 0; i < error_.size(); ++i) error_(i) = normal(generator);
    // Every fourth sample free, the others weighted 0.5 .. 2.
    scale_.resize(kRecursionSamples * 3);
    for (int i = 0; i < scale_.size(); ++i) {
      scale_(i) = (i / 3) % 4 == 3 ? 0.0 : 0.5 + 0.5 * (i % 4);
    }
    error_ = scale_.cwiseProduct(error_);  // the weighted error
  }

  const Eigen::Vector3d q_{1.0, 0.5, 2.0};
  const Eigen::Vector3d r_{10.0, 20.0, 5.0};
  Eigen::VectorXd error_;
  Eigen::VectorXd scale_;
};

TEST_F(RiccatiRecursionTest, BothSolversGiveTheDenseStepWithAnOutputScale) {
  const DenseProblem dense = DenseNormalEquations(q_, r_, scale_, error_);
  const Eigen::VectorXd expected = dense.hessian.ldlt().solve(dense.rhs);
  ASSERT_GT(expected.norm(), 0.0);

  const NormOptimalRiccatiSolver unconstrained(testing::MixedDegreeModel(),
                                               kRecursionSamples, {1, 2, 3}, q_,
                                               r_, scale_);
  const Eigen::VectorXd step = unconstrained.Solve(error_);
  EXPECT_LT((step - expected).norm(), 1e-10 * expected.norm());

  BoxConstrainedRiccatiSolver box(testing::MixedDegreeModel(),
                                  kRecursionSamples, {1, 2, 3}, q_, r_, scale_);
  const double wide = 1e3 * expected.cwiseAbs().maxCoeff();
  const Eigen::VectorXd lower =
      Eigen::VectorXd::Constant(expected.size(), -wide);
  const Eigen::VectorXd boxed =
      box.Solve(error_, lower, -lower, Eigen::VectorXd::Zero(expected.size()));
  EXPECT_LT((boxed - expected).norm(), 1e-10 * expected.norm());
}

TEST_F(RiccatiRecursionTest, BoxSolverMeetsTheDenseKktConditionsWhenItBinds) {
  const DenseProblem dense = DenseNormalEquations(q_, r_, scale_, error_);
  const Eigen::VectorXd free_step = dense.hessian.ldlt().solve(dense.rhs);
  const double bound = 0.4 * free_step.cwiseAbs().maxCoeff();
  const Eigen::VectorXd upper =
      Eigen::VectorXd::Constant(free_step.size(), bound);
  BoxConstrainedRiccatiSolver box(testing::MixedDegreeModel(),
                                  kRecursionSamples, {1, 2, 3}, q_, r_, scale_);
  const Eigen::VectorXd x =
      box.Solve(error_, -upper, upper, Eigen::VectorXd::Zero(upper.size()));
  // Half the gradient H x - b, from the dense matrices: zero where x is
  // free, pointing out of the box where it sits on a bound.
  const Eigen::VectorXd gradient = dense.hessian * x - dense.rhs;
  const double tolerance = 1e-9 * dense.rhs.norm();
  int on_bound = 0;
  for (int i = 0; i < x.size(); ++i) {
    ASSERT_LE(std::abs(x(i)), bound * (1 + 1e-12)) << i;
    if (x(i) >= bound * (1 - 1e-12)) {
      ++on_bound;
      EXPECT_LE(gradient(i), tolerance) << i;
    } else if (x(i) <= -bound * (1 - 1e-12)) {
      ++on_bound;
      EXPECT_GE(gradient(i), -tolerance) << i;
    } else {
      EXPECT_LT(std::abs(gradient(i)), tolerance) << i;
    }
  }
  EXPECT_GT(on_bound, 0);  // the box binds somewhere
}

}  // namespace
}  // namespace hbird
