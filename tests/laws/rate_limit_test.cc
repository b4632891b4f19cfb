// The rate limit of the constrained norm-optimal law, on a plant that is its
// own model: the LQ solve with the difference penalty equals its dense
// formula; each update equals the box-and-rate QP solved by a dense
// interior-point method written here (certified by the KKT conditions); no
// sample leaves the box or the rate limit; the cost never grows; and with
// the rate wide open the law is the box-only law to the bit.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "hbird/ilc/analytic_model.h"
#include "hbird/ilc/lifted_model.h"
#include "hbird/laws/constrained_norm_optimal_law.h"
#include "hbird/laws/difference_penalty_riccati.h"
#include "hbird/laws/law_registry.h"

namespace hbird {
namespace {

constexpr int kRateSamples = 25;
constexpr double kRateR = 1e-4;
constexpr double kRatePeriodS = 0.02;

DiscreteLinearModel RateStand() {
  PdGains gains;
  gains.kp_nm_per_rad = {0.5, 0.5, 0.8};
  gains.kd_nms_per_rad = {0.05, 0.05, 0.08};
  return AnalyticAttitudeModel(AnalyticStandParameters{}, gains, 0.001,
                               kRatePeriodS,
                               AnalyticDiscretisation::kZeroOrderHold);
}

Eigen::VectorXd RateReference() {
  Eigen::VectorXd r(kRateSamples * 3);
  for (int n = 0; n < kRateSamples; ++n) {
    for (int c = 0; c < 3; ++c) {
      r(n * 3 + c) = 0.2 * (c + 1) *
                     std::sin(2 * std::numbers::pi * (n + 1) / kRateSamples);
    }
  }
  return r;
}

// (D u)(t) = u(t) - u(t-1) per channel, u(-1) = 0, as a dense matrix.
Eigen::MatrixXd DenseDifference(int samples, int channels) {
  const int size = samples * channels;
  Eigen::MatrixXd d = Eigen::MatrixXd::Identity(size, size);
  for (int i = channels; i < size; ++i) d(i, i - channels) = -1.0;
  return d;
}

// Dense reference solver, for this test only: a primal-dual interior-point
// method (path following with slacks, dense Newton steps) on
// min 1/2 x^T H x - b^T x s.t. A x <= c; the answer is accepted only if the
// KKT conditions hold (strictly convex: the one KKT point is the optimum).
Eigen::VectorXd DenseInequalityQp(const Eigen::MatrixXd& h,
                                  const Eigen::VectorXd& b,
                                  const Eigen::MatrixXd& a,
                                  const Eigen::VectorXd& c) {
  const int n = static_cast<int>(b.size());
  const int k = static_cast<int>(c.size());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd s = (c - a * x).cwiseMax(1e-2);
  Eigen::VectorXd lambda = Eigen::VectorXd::Ones(k);
  for (int iteration = 0; iteration < 200; ++iteration) {
    const Eigen::VectorXd r_dual = h * x - b + a.transpose() * lambda;
    const Eigen::VectorXd r_primal = a * x + s - c;
    const double mu = s.dot(lambda) / k;
    if (r_dual.norm() < 1e-13 * (1 + b.norm()) &&
        r_primal.norm() < 1e-13 * (1 + c.norm()) && mu < 1e-15) {
      break;
    }
    const Eigen::VectorXd r_comp = s.cwiseProduct(lambda).array() - 0.1 * mu;
    const Eigen::VectorXd ratio = lambda.cwiseQuotient(s);
    const Eigen::MatrixXd system = h + a.transpose() * ratio.asDiagonal() * a;
    const Eigen::VectorXd rhs =
        -r_dual - a.transpose() *
                      (ratio.cwiseProduct(r_primal) - r_comp.cwiseQuotient(s));
    const Eigen::VectorXd dx = system.ldlt().solve(rhs);
    const Eigen::VectorXd dlambda =
        ratio.cwiseProduct(a * dx + r_primal) - r_comp.cwiseQuotient(s);
    const Eigen::VectorXd ds =
        -(r_comp + s.cwiseProduct(dlambda)).cwiseQuotient(lambda);
    double step = 1.0;
    for (int i = 0; i < k; ++i) {
      if (ds(i) < 0) step = std::min(step, -0.99 * s(i) / ds(i));
      if (dlambda(i) < 0) step = std::min(step, -0.99 * lambda(i) / dlambda(i));
    }
    x += step * dx;
    s += step * ds;
    lambda += step * dlambda;
  }
  // KKT: feasible, multipliers >= 0, stationary, complementary.
  const Eigen::VectorXd slack = c - a * x;
  EXPECT_GE(slack.minCoeff(), -1e-10);
  EXPECT_GE(lambda.minCoeff(), 0.0);
  EXPECT_LT((h * x - b + a.transpose() * lambda).norm(), 1e-9 * b.norm());
  EXPECT_LT(slack.cwiseMax(0.0).dot(lambda), 1e-10 * b.norm());
  return x;
}

std::unique_ptr<LearningLaw> RateLaw(double limit_nm, double rate_nm_per_s) {
  return LawRegistry::Builtin().Create(
      "constrained-norm-optimal",
      {{"r", {kRateR}},
       {"limit_nm", {limit_nm}},
       {"rate_limit_nm_per_s", {rate_nm_per_s}}},
      3);
}

class RateLimit : public ::testing::Test {
 protected:
  StateSpaceLiftedModel plant_{RateStand(), kRateSamples, {1, 1, 1}};
  Eigen::VectorXd reference_ = RateReference();
  Eigen::MatrixXd g_ = plant_.ToDense();
  Eigen::MatrixXd d_ = DenseDifference(kRateSamples, 3);
  // The unconstrained first step's largest input and largest change per
  // sample.
  Eigen::VectorXd FirstStep() const {
    auto law = LawRegistry::Builtin().Create(
        "norm-optimal", {{"r", {kRateR}}, {"solver", {1.0}}}, 3);
    law->Reset(plant_);
    return law->Update(Eigen::VectorXd::Zero(plant_.input_size()), reference_);
  }
  double Limit() const { return 0.8 * FirstStep().cwiseAbs().maxCoeff(); }
  double RatePerSample() const {
    return 0.4 * (d_ * FirstStep()).cwiseAbs().maxCoeff();
  }
};

TEST_F(RateLimit, DifferencePenaltySolveEqualsItsDenseFormula) {
  const double sigma = 0.37;
  const DifferencePenaltyRiccati solver(
      RateStand(), kRateSamples, {1, 1, 1}, Eigen::Vector3d(1.0, 2.0, 0.5),
      Eigen::Vector3d(1e-3, 2e-3, 5e-4), sigma);
  const int size = plant_.input_size();
  Eigen::VectorXd a(size), b(size);
  for (int i = 0; i < size; ++i) {
    a(i) = std::cos(0.3 * i);
    b(i) = 0.1 * std::sin(0.7 * i);
  }
  Eigen::VectorXd q(plant_.output_size()), r(size);
  for (int i = 0; i < q.size(); ++i)
    q(i) = Eigen::Vector3d(1.0, 2.0, 0.5)(i % 3);
  for (int i = 0; i < size; ++i)
    r(i) = Eigen::Vector3d(1e-3, 2e-3, 5e-4)(i % 3);
  Eigen::MatrixXd h = g_.transpose() * q.asDiagonal() * g_;
  h += Eigen::MatrixXd(r.asDiagonal());
  h.diagonal().array() += sigma;
  h += sigma * d_.transpose() * d_;
  const Eigen::VectorXd dense =
      h.ldlt().solve(g_.transpose() * q.asDiagonal() * reference_ + sigma * a +
                     sigma * d_.transpose() * b);
  EXPECT_LT((solver.Solve(reference_, a, b) - dense).norm(),
            1e-9 * dense.norm());
}

TEST_F(RateLimit, UpdateIsTheBoxAndRateQpSolution) {
  const double limit = Limit();
  const double rate = RatePerSample();
  auto law = RateLaw(limit, rate / kRatePeriodS);
  law->Reset(plant_);
  Eigen::MatrixXd h = g_.transpose() * g_;
  h.diagonal().array() += kRateR;
  const int size = plant_.input_size();
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(size, size);
  Eigen::MatrixXd a(4 * size, size);
  a << identity, -identity, d_, -d_;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(size);
  const auto& typed = dynamic_cast<const ConstrainedNormOptimalLaw&>(*law);
  for (int k = 0; k < 4; ++k) {
    const Eigen::VectorXd e = reference_ - plant_.Apply(u);
    const Eigen::VectorXd next = law->Update(u, e);
    const Eigen::VectorXd du_u = d_ * u;
    Eigen::VectorXd c(4 * size);
    c << Eigen::VectorXd::Constant(size, limit) - u,
        Eigen::VectorXd::Constant(size, limit) + u,
        Eigen::VectorXd::Constant(size, rate) - du_u,
        Eigen::VectorXd::Constant(size, rate) + du_u;
    const Eigen::VectorXd du = DenseInequalityQp(h, g_.transpose() * e, a, c);
    EXPECT_LT((next - (u + du)).norm(), 1e-6 * (u + du).norm())
        << "trial " << k;
    if (k == 0) EXPECT_GT(typed.last_rate_iterations(), 0);  // it binds
    u = next;
  }
}

TEST_F(RateLimit, NeverLeavesTheLimitsAndTheCostNeverGrows) {
  const double limit = Limit();
  const double rate = RatePerSample();
  auto law = RateLaw(limit, rate / kRatePeriodS);
  law->Reset(plant_);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(plant_.input_size());
  double last_cost = reference_.squaredNorm();
  for (int k = 0; k < 10; ++k) {
    const Eigen::VectorXd e = reference_ - plant_.Apply(u);
    EXPECT_LE(e.squaredNorm(), last_cost * (1 + 1e-12)) << "trial " << k;
    last_cost = e.squaredNorm();
    u = law->Update(u, e);
    // Exactly inside, up to one rounding of the difference (1e-15 N m).
    EXPECT_LE(u.cwiseAbs().maxCoeff(), limit) << "trial " << k;
    EXPECT_LE((d_ * u).cwiseAbs().maxCoeff(), rate * (1 + 1e-12))
        << "trial " << k;
  }
  EXPECT_LT(last_cost, 0.5 * reference_.squaredNorm());
}

TEST_F(RateLimit, FromAnInputOutsideTheRateItSolvesTheQpBackInside) {
  // u_k jumps by 3x the rate limit every sample (as after an event that
  // tightened it): no feasible segment from u_k, ADMM's answer stands.
  const double limit = Limit();
  const double rate = RatePerSample();
  auto law = RateLaw(limit, rate / kRatePeriodS);
  law->Reset(plant_);
  const int size = plant_.input_size();
  Eigen::VectorXd u(size);
  for (int i = 0; i < size; ++i) u(i) = ((i / 3) % 2 == 0 ? 1.5 : -1.5) * rate;
  ASSERT_LT(u.cwiseAbs().maxCoeff(), limit);
  const Eigen::VectorXd e = reference_ - plant_.Apply(u);
  const Eigen::VectorXd next = law->Update(u, e);
  EXPECT_LE(next.cwiseAbs().maxCoeff(), limit);
  EXPECT_LE((d_ * next).cwiseAbs().maxCoeff(), rate * (1 + 1e-6));
  Eigen::MatrixXd h = g_.transpose() * g_;
  h.diagonal().array() += kRateR;
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(size, size);
  Eigen::MatrixXd a(4 * size, size);
  a << identity, -identity, d_, -d_;
  Eigen::VectorXd c(4 * size);
  c << Eigen::VectorXd::Constant(size, limit) - u,
      Eigen::VectorXd::Constant(size, limit) + u,
      Eigen::VectorXd::Constant(size, rate) - d_ * u,
      Eigen::VectorXd::Constant(size, rate) + d_ * u;
  const Eigen::VectorXd du = DenseInequalityQp(h, g_.transpose() * e, a, c);
  EXPECT_LT((next - (u + du)).norm(), 1e-6 * (u + du).norm());
}

TEST_F(RateLimit, WideOpenRateGivesTheBoxLawBitForBit) {
  const double limit = Limit();
  auto open = RateLaw(limit, 1e9);
  auto box = LawRegistry::Builtin().Create(
      "constrained-norm-optimal", {{"r", {kRateR}}, {"limit_nm", {limit}}}, 3);
  open->Reset(plant_);
  box->Reset(plant_);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(plant_.input_size());
  for (int k = 0; k < 4; ++k) {
    const Eigen::VectorXd e = reference_ - plant_.Apply(u);
    const Eigen::VectorXd a = open->Update(u, e);
    ASSERT_TRUE(a == box->Update(u, e)) << "trial " << k;
    u = a;
  }
}

TEST_F(RateLimit, NeedsTheSamplePeriod) {
  DiscreteLinearModel model = RateStand();
  model.sample_period_s = 0.0;
  const StateSpaceLiftedModel no_period(model, 5, {1, 1, 1});
  EXPECT_THROW(RateLaw(0.1, 1.0)->Reset(no_period), std::invalid_argument);
}

}  // namespace
}  // namespace hbird
