// The constrained norm-optimal law on a plant that is its own model: every
// learnt sample inside the limits, the cost never growing, each update the
// solution of the box-constrained QP (checked against a dense active-set
// solver written here, certified by the KKT conditions), and with the limits
// wide open the plain Riccati law to the bit.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "hbird/ilc/analytic_model.h"
#include "hbird/ilc/lifted_model.h"
#include "hbird/ilc/task_lifted_model.h"
#include "hbird/laws/constrained_norm_optimal_law.h"
#include "hbird/laws/law_registry.h"

namespace hbird {
namespace {

constexpr int kBoxSamples = 25;
constexpr double kBoxR = 1e-4;

DiscreteLinearModel BoxStand() {
  PdGains gains;
  gains.kp_nm_per_rad = {0.5, 0.5, 0.8};
  gains.kd_nms_per_rad = {0.05, 0.05, 0.08};
  return AnalyticAttitudeModel(AnalyticStandParameters{}, gains, 0.001, 0.02,
                               AnalyticDiscretisation::kZeroOrderHold);
}

Eigen::VectorXd BoxReference() {
  Eigen::VectorXd r(kBoxSamples * 3);
  for (int n = 0; n < kBoxSamples; ++n) {
    for (int c = 0; c < 3; ++c) {
      r(n * 3 + c) = 0.2 * (c + 1) *
                     std::sin(2 * std::numbers::pi * (n + 1) / kBoxSamples);
    }
  }
  return r;
}

// Dense reference solver, for this test only: primal-dual active set
// (Hintermueller, Ito & Kunisch 2002) on min 1/2 x^T H x - b^T x, lower <= x
// <= upper, with dense Cholesky solves; returns the point only after the KKT
// conditions hold (a strictly convex QP has one KKT point: the optimum).
Eigen::VectorXd DenseBoxQp(const Eigen::MatrixXd& h, const Eigen::VectorXd& b,
                           const Eigen::VectorXd& lower,
                           const Eigen::VectorXd& upper) {
  const int size = static_cast<int>(b.size());
  Eigen::VectorXd x = h.ldlt().solve(b).cwiseMax(lower).cwiseMin(upper);
  Eigen::VectorXd grad = h * x - b;
  const double c = 1.0 / h.diagonal().maxCoeff();
  std::vector<int> state(size, 2), previous;  // 0 lower, 1 upper, 2 free
  for (int iteration = 0; iteration < 200; ++iteration) {
    for (int i = 0; i < size; ++i) {
      const double trial = x(i) - c * grad(i);
      state[i] = trial < lower(i) ? 0 : trial > upper(i) ? 1 : 2;
    }
    if (state == previous) break;
    previous = state;
    std::vector<int> free;
    for (int i = 0; i < size; ++i) {
      if (state[i] == 0) x(i) = lower(i);
      if (state[i] == 1) x(i) = upper(i);
      if (state[i] == 2) free.push_back(i);
    }
    if (!free.empty()) {
      Eigen::VectorXd rhs = b(free) - h(free, Eigen::all) * x;
      rhs += h(free, free) * x(free);
      const Eigen::MatrixXd block = h(free, free);
      const Eigen::VectorXd solved = block.ldlt().solve(rhs);
      x(free) = solved;
    }
    grad = h * x - b;
  }
  const double scale = b.norm();
  for (int i = 0; i < size; ++i) {
    EXPECT_GE(x(i), lower(i) - 1e-12);
    EXPECT_LE(x(i), upper(i) + 1e-12);
    const bool on_lower = x(i) <= lower(i) + 1e-12;
    const bool on_upper = x(i) >= upper(i) - 1e-12;
    if (!on_lower && !on_upper) EXPECT_NEAR(grad(i), 0.0, 1e-9 * scale);
    if (on_lower) EXPECT_GE(grad(i), -1e-9 * scale);
    if (on_upper) EXPECT_LE(grad(i), 1e-9 * scale);
  }
  return x;
}

std::unique_ptr<LearningLaw> BoxLaw(double limit) {
  return LawRegistry::Builtin().Create(
      "constrained-norm-optimal", {{"r", {kBoxR}}, {"limit_nm", {limit}}}, 3);
}

class ConstrainedLaw : public ::testing::Test {
 protected:
  StateSpaceLiftedModel plant_{BoxStand(), kBoxSamples, {1, 1, 1}};
  Eigen::VectorXd reference_ = BoxReference();
  // 80% of the largest input the unconstrained first step asks for.
  double Limit() const {
    auto law = LawRegistry::Builtin().Create(
        "norm-optimal", {{"r", {kBoxR}}, {"solver", {1.0}}}, 3);
    law->Reset(plant_);
    return 0.8 *
           law->Update(Eigen::VectorXd::Zero(plant_.input_size()), reference_)
               .cwiseAbs()
               .maxCoeff();
  }
};

TEST_F(ConstrainedLaw, UpdateIsTheBoxConstrainedQpSolution) {
  const double limit = Limit();
  auto law = BoxLaw(limit);
  law->Reset(plant_);
  const Eigen::MatrixXd g = plant_.ToDense();
  Eigen::MatrixXd h = g.transpose() * g;
  h.diagonal().array() += kBoxR;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(plant_.input_size());
  const Eigen::VectorXd bound =
      Eigen::VectorXd::Constant(plant_.input_size(), limit);
  for (int k = 0; k < 4; ++k) {
    const Eigen::VectorXd e = reference_ - plant_.Apply(u);
    const Eigen::VectorXd next = law->Update(u, e);
    const Eigen::VectorXd du =
        DenseBoxQp(h, g.transpose() * e, -bound - u, bound - u);
    EXPECT_LT((next - (u + du)).norm(), 1e-6 * (u + du).norm())
        << "trial " << k;
    // Clipping the unconstrained step is a different, worse point.
    const Eigen::VectorXd unconstrained = h.ldlt().solve(g.transpose() * e);
    const Eigen::VectorXd clipped =
        (u + unconstrained).cwiseMax(-bound).cwiseMin(bound) - u;
    auto cost = [&](const Eigen::VectorXd& d) {
      return (e - g * d).squaredNorm() + kBoxR * d.squaredNorm();
    };
    if (k == 0) {
      EXPECT_LT(cost(next - u), cost(clipped) * (1 - 1e-3));
      EXPECT_GT(
          dynamic_cast<ConstrainedNormOptimalLaw&>(*law).last_active_samples(),
          0);
    }
    u = next;
  }
}

TEST_F(ConstrainedLaw, NeverLeavesTheLimitsAndTheCostNeverGrows) {
  const double limit = Limit();
  auto law = BoxLaw(limit);
  law->Reset(plant_);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(plant_.input_size());
  double last_cost = reference_.squaredNorm();
  for (int k = 0; k < 15; ++k) {
    const Eigen::VectorXd e = reference_ - plant_.Apply(u);
    EXPECT_LE(e.squaredNorm(), last_cost * (1 + 1e-12)) << "trial " << k;
    last_cost = e.squaredNorm();
    u = law->Update(u, e);
    EXPECT_LE(u.cwiseAbs().maxCoeff(), limit) << "trial " << k;
  }
  // It still learns: the error falls well below the first trial's.
  EXPECT_LT(last_cost, 0.5 * reference_.squaredNorm());
}

TEST_F(ConstrainedLaw, PointToPointInsideTheLimitsMatchesTheDenseQp) {
  Eigen::VectorXd w = Eigen::VectorXd::Zero(plant_.output_size());
  for (int n : {6, 12, 18, 24}) w.segment(n * 3, 3).setOnes();
  const double limit = 0.02;
  const TaskLiftedModel task(plant_, w, Eigen::Vector3d::Constant(-limit),
                             Eigen::Vector3d::Constant(limit));
  auto law = LawRegistry::Builtin().Create("constrained-norm-optimal",
                                           {{"r", {kBoxR}}}, 3);
  law->Reset(task);  // the limits come from the task
  const Eigen::MatrixXd g = plant_.ToDense();
  Eigen::MatrixXd h = g.transpose() * w.asDiagonal() * g;
  h.diagonal().array() += kBoxR;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(plant_.input_size());
  const Eigen::VectorXd bound =
      Eigen::VectorXd::Constant(plant_.input_size(), limit);
  for (int k = 0; k < 3; ++k) {
    const Eigen::VectorXd e = reference_ - plant_.Apply(u);
    const Eigen::VectorXd next = law->Update(u, task.Weighted(e));
    const Eigen::VectorXd du = DenseBoxQp(h, g.transpose() * w.asDiagonal() * e,
                                          -bound - u, bound - u);
    EXPECT_LT((next - (u + du)).norm(), 1e-6 * (u + du).norm())
        << "trial " << k;
    EXPECT_LE(next.cwiseAbs().maxCoeff(), limit);
    u = next;
  }
}

TEST_F(ConstrainedLaw, WideOpenLimitsGiveTheRiccatiLawBitForBit) {
  auto open = BoxLaw(1e9);
  auto plain = LawRegistry::Builtin().Create(
      "norm-optimal", {{"r", {kBoxR}}, {"solver", {1.0}}}, 3);
  open->Reset(plant_);
  plain->Reset(plant_);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(plant_.input_size());
  for (int k = 0; k < 4; ++k) {
    const Eigen::VectorXd e = reference_ - plant_.Apply(u);
    const Eigen::VectorXd a = open->Update(u, e);
    ASSERT_TRUE(a == plain->Update(u, e)) << "trial " << k;
    u = a;
  }
}

TEST_F(ConstrainedLaw, NeedsLimits) {
  auto law = LawRegistry::Builtin().Create("constrained-norm-optimal", {}, 3);
  EXPECT_THROW(law->Reset(plant_), std::invalid_argument);
  const DenseLiftedModel dense(BoxStand(), 5, {1, 1, 1});
  EXPECT_THROW(BoxLaw(0.1)->Reset(dense), std::invalid_argument);
}

}  // namespace
}  // namespace hbird
