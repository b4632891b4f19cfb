// Every law on a linear plant that is its own model (y = G u): the
// convergence properties the paper proves must show up trial by trial.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>

#include "hbird/ilc/analytic_model.h"
#include "hbird/ilc/lifted_model.h"
#include "hbird/ilc/linear_model.h"
#include "hbird/laws/gradient_law.h"
#include "hbird/laws/law_registry.h"
#include "hbird/laws/norm_optimal_riccati.h"
#include "tests/support/mixed_degree_model.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;

constexpr double kSamplePeriodS = 0.01;

// The stand's three axes with a PD stabiliser, sampled as the simulator runs.
DiscreteLinearModel ClosedLoopStand() {
  PdGains gains;
  gains.kp_nm_per_rad = {0.5, 0.5, 0.8};
  gains.kd_nms_per_rad = {0.05, 0.05, 0.08};
  return AnalyticAttitudeModel(AnalyticStandParameters{}, gains, 0.001,
                               kSamplePeriodS,
                               AnalyticDiscretisation::kZeroOrderHold);
}

// One period of a sine per channel, phase-shifted, 0.1 rad: non-smooth at the
// ends like the paper's reference.
Eigen::VectorXd SineReference(int num_samples, int num_channels) {
  Eigen::VectorXd r(num_samples * num_channels);
  for (int n = 0; n < num_samples; ++n) {
    for (int c = 0; c < num_channels; ++c) {
      r(n * num_channels + c) =
          0.1 * std::sin(2 * std::numbers::pi * n / num_samples + c);
    }
  }
  return r;
}

std::unique_ptr<LearningLaw> MakeLaw(
    const std::string& name,
    const std::map<std::string, std::vector<double>>& settings,
    int num_channels) {
  return LawRegistry::Builtin().Create(name, settings, num_channels);
}

// ||e_k|| for k = 0..trials (e_0 = r: the first trial has u = 0).
std::vector<double> ErrorNorms(LearningLaw* law, const LiftedModel& plant,
                               const Eigen::VectorXd& reference, int trials) {
  std::vector<double> norms;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(plant.input_size());
  for (int k = 0; k <= trials; ++k) {
    const Eigen::VectorXd e = reference - plant.Apply(u);
    norms.push_back(e.norm());
    if (k < trials) u = law->Update(u, e);
  }
  return norms;
}

double SigmaMax(const LiftedModel& g) {
  return Eigen::JacobiSVD<Eigen::MatrixXd>(g.ToDense()).singularValues()(0);
}

class LawsOnStandTest : public ::testing::Test {
 protected:
  static constexpr int kSamples = 150;
  DenseLiftedModel plant_{ClosedLoopStand(), kSamples, {1, 1, 1}};
  Eigen::VectorXd reference_ = SineReference(kSamples, 3);
};

TEST_F(LawsOnStandTest, GradientInsideBoundIsMonotone) {
  const double sigma = SigmaMax(plant_);
  auto law = MakeLaw("gradient", {{"beta", {1.5 / (sigma * sigma)}}}, 3);
  EXPECT_TRUE(law->Reset(plant_).empty());
  const std::vector<double> norms =
      ErrorNorms(law.get(), plant_, reference_, 40);
  for (size_t k = 1; k < norms.size(); ++k) {
    EXPECT_LT(norms[k], norms[k - 1]) << "trial " << k;
  }
  EXPECT_LT(norms.back(), 0.5 * norms.front());
}

TEST_F(LawsOnStandTest, GradientAboveBoundDivergesAndWarns) {
  const double sigma = SigmaMax(plant_);
  const double bound = 2 / (sigma * sigma);
  const double beta = 1.1 * bound;
  auto law = MakeLaw("gradient", {{"beta", {beta}}}, 3);
  const std::vector<std::string> warnings = law->Reset(plant_);
  ASSERT_EQ(warnings.size(), 1u);
  std::ostringstream beta_text, bound_text;
  beta_text << beta;
  bound_text << bound;
  EXPECT_THAT(warnings[0], HasSubstr(beta_text.str())) << warnings[0];
  EXPECT_THAT(warnings[0], HasSubstr(bound_text.str())) << warnings[0];
  const std::vector<double> norms =
      ErrorNorms(law.get(), plant_, reference_, 200);
  EXPECT_GT(norms.back(), 10 * norms.front());
}

TEST_F(LawsOnStandTest, GradientDefaultStepIsHalfTheBound) {
  auto law = MakeLaw("gradient", {}, 3);
  EXPECT_TRUE(law->Reset(plant_).empty());
  const double sigma = SigmaMax(plant_);
  EXPECT_NEAR(law->last_gain(), 1 / (sigma * sigma), 1e-8 / (sigma * sigma));
  const auto* gradient = dynamic_cast<const GradientLaw*>(law.get());
  ASSERT_NE(gradient, nullptr);
  EXPECT_NEAR(gradient->convergence_bound(), 2 / (sigma * sigma),
              1e-8 / (sigma * sigma));
}

// beta_relative is the step for G normalised to sigma_max = 1: against an
// SVD of G, independent of the law's power iteration; 2.1 is past the bound.
TEST_F(LawsOnStandTest, GradientRelativeStepIsScaledBySigmaMaxSquared) {
  const double sigma = SigmaMax(plant_);
  auto law = MakeLaw("gradient", {{"beta_relative", {0.1}}}, 3);
  EXPECT_TRUE(law->Reset(plant_).empty());
  EXPECT_NEAR(law->last_gain(), 0.1 / (sigma * sigma), 1e-8 / (sigma * sigma));
  auto beyond = MakeLaw("gradient", {{"beta_relative", {2.1}}}, 3);
  EXPECT_EQ(beyond->Reset(plant_).size(), 1u);
  EXPECT_THROW(
      MakeLaw("gradient", {{"beta_relative", {0.1}}, {"beta", {1.0}}}, 3),
      ConfigError);
}

// Assumption IV: the first update takes the fixed normalised step, later
// ones eq. 35 (computed here from the dense G).
TEST_F(LawsOnStandTest, GradientOptimalFirstStepIsTheFixedOne) {
  const double sigma = SigmaMax(plant_);
  auto law = MakeLaw("gradient-optimal", {{"first_beta_relative", {0.1}}}, 3);
  law->Reset(plant_);
  const Eigen::MatrixXd& g = plant_.matrix();
  Eigen::VectorXd u = Eigen::VectorXd::Zero(plant_.input_size());
  u = law->Update(u, reference_);
  EXPECT_NEAR(law->last_gain(), 0.1 / (sigma * sigma), 1e-8 / (sigma * sigma));
  const Eigen::VectorXd e = reference_ - g * u;
  const Eigen::VectorXd w = g.transpose() * e;
  const double eq35 = w.squaredNorm() / ((g * w).squaredNorm() + 1e-8);
  law->Update(u, e);
  EXPECT_NEAR(law->last_gain(), eq35, 1e-9 * eq35);
}

TEST_F(LawsOnStandTest, GradientOptimalSatisfiesEq43EveryTrial) {
  const Eigen::MatrixXd g = plant_.matrix();
  // zeta large enough that its term in eq. 43 is visible (~10% at trial 1).
  const double zeta = 0.1 * (g * g.transpose() * reference_).squaredNorm();
  auto law = MakeLaw("gradient-optimal", {{"zeta", {zeta}}}, 3);
  law->Reset(plant_);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(plant_.input_size());
  Eigen::VectorXd e = reference_;
  for (int k = 0; k < 30; ++k) {
    const Eigen::VectorXd g_gt_e = g * (g.transpose() * e);
    const double expected_beta =
        (g.transpose() * e).squaredNorm() / (g_gt_e.squaredNorm() + zeta);
    u = law->Update(u, e);
    EXPECT_NEAR(law->last_gain(), expected_beta, 1e-12 * expected_beta);
    const Eigen::VectorXd next = reference_ - g * u;
    const double change = next.squaredNorm() - e.squaredNorm();
    const double predicted =
        -expected_beta * expected_beta * (2 * zeta + g_gt_e.squaredNorm());
    EXPECT_NEAR(change, predicted, 1e-10 * std::abs(predicted))
        << "trial " << k;
    EXPECT_LT(next.norm(), e.norm()) << "trial " << k;
    e = next;
  }
}

TEST_F(LawsOnStandTest, NormOptimalErrorMapIsEq48) {
  const Eigen::Vector3d q(1.0, 2.0, 0.5);
  const Eigen::Vector3d r(1e-3, 2e-3, 5e-4);
  auto law = MakeLaw("norm-optimal",
                     {{"q", {q(0), q(1), q(2)}}, {"r", {r(0), r(1), r(2)}}}, 3);
  law->Reset(plant_);
  const Eigen::VectorXd u1 =
      law->Update(Eigen::VectorXd::Zero(plant_.input_size()), reference_);
  const Eigen::VectorXd e1 = reference_ - plant_.Apply(u1);
  // (I + G R^-1 G^T Q)^-1 e0, by an LU solve of the unsymmetric form.
  const Eigen::MatrixXd& g = plant_.matrix();
  const Eigen::VectorXd q_lifted = q.replicate(kSamples, 1);
  const Eigen::VectorXd r_inverse = r.cwiseInverse().replicate(kSamples, 1);
  const Eigen::MatrixXd error_map =
      Eigen::MatrixXd::Identity(g.rows(), g.rows()) +
      g * r_inverse.asDiagonal() * g.transpose() * q_lifted.asDiagonal();
  const Eigen::VectorXd expected = error_map.partialPivLu().solve(reference_);
  EXPECT_LT((e1 - expected).norm(), 1e-9 * expected.norm());
  EXPECT_LT(e1.norm(), 0.5 * reference_.norm());  // it learned something
}

// What a law declares about its form (LearningLaw::form) must be true, since
// predictions rely on it. kFixedLinear: over a campaign every update is
// u_k + L e_k with one linear L, the step a fresh law makes from u = 0.
// kVaryingGain: some trial's step differs from that (so kFixedLinear would
// be false) or the step is not linear in e, and the frozen law is
// kFixedLinear.
TEST_F(LawsOnStandTest, DeclaredFormsAreTrue) {
  struct Case {
    std::string name;
    std::map<std::string, std::vector<double>> settings;
    LawForm form;
  };
  const std::vector<Case> cases = {
      {"p-type", {}, LawForm::kFixedLinear},
      {"d-type", {}, LawForm::kFixedLinear},
      {"pd-type", {}, LawForm::kFixedLinear},
      {"gradient", {}, LawForm::kFixedLinear},
      {"gradient", {{"beta_relative", {0.5}}}, LawForm::kFixedLinear},
      {"norm-optimal", {}, LawForm::kFixedLinear},
      {"norm-optimal", {{"q_growth", {1.0}}}, LawForm::kFixedLinear},
      {"gradient-optimal", {}, LawForm::kVaryingGain},
      {"norm-optimal",
       {{"q_growth", {2.0}}, {"q_growth_trials", {3}}},
       LawForm::kVaryingGain},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    auto law = MakeLaw(c.name, c.settings, 3);
    auto fresh = MakeLaw(c.name, c.settings, 3);
    ASSERT_EQ(law->form(), c.form);
    law->Reset(plant_);
    fresh->Reset(plant_);
    const auto step_from_zero = [&](const Eigen::VectorXd& e) {
      auto probe = MakeLaw(c.name, c.settings, 3);
      probe->Reset(plant_);
      return probe->Update(Eigen::VectorXd::Zero(plant_.input_size()), e);
    };
    double worst = 0.0;  // largest relative gap from u + L e over 4 trials
    Eigen::VectorXd u = Eigen::VectorXd::Zero(plant_.input_size());
    for (int k = 0; k < 4; ++k) {
      const Eigen::VectorXd e = reference_ - plant_.Apply(u);
      const Eigen::VectorXd next = law->Update(u, e);
      const Eigen::VectorXd fixed_step = step_from_zero(e);
      worst =
          std::max(worst, (next - u - fixed_step).norm() / fixed_step.norm());
      u = next;
    }
    // and whether L is linear: L(a + 2 b) = L a + 2 L b.
    const Eigen::VectorXd a = reference_;
    const Eigen::VectorXd b = plant_.Apply(reference_).reverse();
    const Eigen::VectorXd sum = step_from_zero(a + 2.0 * b);
    const double nonlinearity =
        (sum - step_from_zero(a) - 2.0 * step_from_zero(b)).norm() / sum.norm();
    if (c.form == LawForm::kFixedLinear) {
      EXPECT_LT(worst, 1e-9);
      EXPECT_LT(nonlinearity, 1e-9);
    } else {
      EXPECT_GT(std::max(worst, nonlinearity), 1e-3);
      auto frozen = law->FrozenAtLastGain();
      ASSERT_NE(frozen, nullptr);
      EXPECT_EQ(frozen->form(), LawForm::kFixedLinear);
    }
  }
}

TEST(NormOptimalLawTest, ErrorMapIsEq48ForAnArbitraryMatrix) {
  // Not block-Toeplitz, so the law takes its general G^T Q G path.
  std::mt19937 generator(3);
  std::normal_distribution<double> normal;
  const int samples = 30;
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(samples * 2, samples * 2);
  for (int i = 0; i < g.rows(); ++i) {
    for (int j = 0; j <= i; ++j) g(i, j) = normal(generator);
  }
  const DenseLiftedModel plant(g, 2, 2, {1, 1});
  auto law = MakeLaw("norm-optimal", {{"q", {1.0, 4.0}}, {"r", {0.5, 0.1}}}, 2);
  law->Reset(plant);
  const Eigen::VectorXd e0 = SineReference(samples, 2);
  const Eigen::VectorXd e1 =
      e0 - g * law->Update(Eigen::VectorXd::Zero(samples * 2), e0);
  const Eigen::VectorXd q = Eigen::Vector2d(1.0, 4.0).replicate(samples, 1);
  const Eigen::VectorXd r = Eigen::Vector2d(0.5, 0.1).replicate(samples, 1);
  const Eigen::MatrixXd error_map =
      Eigen::MatrixXd::Identity(g.rows(), g.rows()) +
      g * r.cwiseInverse().asDiagonal() * g.transpose() * q.asDiagonal();
  const Eigen::VectorXd expected = error_map.partialPivLu().solve(e0);
  EXPECT_LT((e1 - expected).norm(), 1e-10 * expected.norm());
}

TEST_F(LawsOnStandTest, NormOptimalIsMonotoneInTheQNorm) {
  const Eigen::Vector3d q(1.0, 2.0, 0.5);
  auto law =
      MakeLaw("norm-optimal", {{"q", {q(0), q(1), q(2)}}, {"r", {1e-3}}}, 3);
  law->Reset(plant_);
  const Eigen::VectorXd q_lifted = q.replicate(kSamples, 1);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(plant_.input_size());
  double previous = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 15; ++k) {
    const Eigen::VectorXd e = reference_ - plant_.Apply(u);
    const double q_norm = std::sqrt(e.dot(q_lifted.cwiseProduct(e)));
    EXPECT_LT(q_norm, previous) << "trial " << k;
    previous = q_norm;
    u = law->Update(u, e);
  }
}

TEST(NormOptimalRiccatiTest, MatchesDenseSolveOnStand) {
  const int samples = 200;
  const DiscreteLinearModel model = ClosedLoopStand();
  const StateSpaceLiftedModel plant(model, samples, {1, 1, 1});
  const std::map<std::string, std::vector<double>> weights = {
      {"q", {1.0, 3.0, 0.7}}, {"r", {1e-3, 1e-4, 2e-3}}};
  auto dense = MakeLaw("norm-optimal", weights, 3);
  auto with_solver = weights;
  with_solver["solver"] = {1};
  auto riccati = MakeLaw("norm-optimal", with_solver, 3);
  dense->Reset(plant);
  riccati->Reset(plant);
  const Eigen::VectorXd e = SineReference(samples, 3);
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(plant.input_size());
  const Eigen::VectorXd dense_u = dense->Update(u, e);
  EXPECT_LT((riccati->Update(u, e) - dense_u).norm(), 1e-10 * dense_u.norm());
}

// Q_k = Q * growth^(k-1) (the paper's assumption IV): each update is eq. 48
// with that trial's weight, by an LU solve of the unsymmetric form, and the
// Riccati and dense solvers agree at every trial.
TEST(NormOptimalVaryingWeightTest, EachUpdateIsEq48WithQkOnBothSolvers) {
  const int samples = 80;
  const StateSpaceLiftedModel plant(ClosedLoopStand(), samples, {1, 1, 1});
  const Eigen::Vector3d q(1.0, 2.0, 0.5);
  const Eigen::Vector3d r(1e-2, 2e-2, 5e-3);
  const double growth = 3.0;
  std::map<std::string, std::vector<double>> settings = {
      {"q", {q(0), q(1), q(2)}},
      {"r", {r(0), r(1), r(2)}},
      {"q_growth", {growth}},
      {"q_growth_trials", {2}}};
  auto dense = MakeLaw("norm-optimal", settings, 3);
  settings["solver"] = {1};
  auto riccati = MakeLaw("norm-optimal", settings, 3);
  dense->Reset(plant);
  riccati->Reset(plant);
  EXPECT_EQ(dense->form(), LawForm::kVaryingGain);
  const Eigen::MatrixXd g = plant.ToDense();
  const Eigen::VectorXd reference = SineReference(samples, 3);
  const Eigen::VectorXd r_inverse = r.cwiseInverse().replicate(samples, 1);
  Eigen::VectorXd u_dense = Eigen::VectorXd::Zero(plant.input_size());
  Eigen::VectorXd u_riccati = u_dense;
  const std::vector<double> expected_scale = {1.0, 3.0, 9.0, 9.0};
  for (int k = 0; k < 4; ++k) {
    const Eigen::VectorXd e = reference - g * u_dense;
    u_dense = dense->Update(u_dense, e);
    u_riccati = riccati->Update(u_riccati, reference - g * u_riccati);
    EXPECT_DOUBLE_EQ(dense->last_gain(), expected_scale[k]);
    EXPECT_LT((u_riccati - u_dense).norm(), 1e-9 * u_dense.norm())
        << "update " << k + 1;
    const Eigen::VectorXd q_k = (expected_scale[k] * q).replicate(samples, 1);
    const Eigen::MatrixXd error_map =
        Eigen::MatrixXd::Identity(g.rows(), g.rows()) +
        g * r_inverse.asDiagonal() * g.transpose() * q_k.asDiagonal();
    const Eigen::VectorXd expected = error_map.partialPivLu().solve(e);
    const Eigen::VectorXd next = reference - g * u_dense;
    EXPECT_LT((next - expected).norm(), 1e-9 * expected.norm())
        << "update " << k + 1;
  }
  // Frozen at the last weight: the same step as one more update at Q * 9.
  auto frozen = dense->FrozenAtLastGain();
  frozen->Reset(plant);
  const Eigen::VectorXd e = reference - g * u_dense;
  EXPECT_LT((frozen->Update(u_dense, e) - dense->Update(u_dense, e)).norm(),
            1e-9 * u_dense.norm());
}

// log ||e_k|| is convex for a fixed weight (the per-trial ratio never falls:
// a fixed symmetric contraction), and a growing Q_k breaks that: the ratio
// of trial 3 to 2 is below that of trial 2 to 1.
TEST_F(LawsOnStandTest, GrowingWeightBreaksLogConvexity) {
  // r = 10 sigma_max^2: the first update is gentle (the top direction
  // contracts by 1 / 1.1), as with the paper's small Q.
  const double sigma = SigmaMax(plant_);
  const double r = 10 * sigma * sigma;
  auto fixed = MakeLaw("norm-optimal", {{"r", {r}}}, 3);
  auto growing = MakeLaw("norm-optimal", {{"r", {r}}, {"q_growth", {4.0}}}, 3);
  fixed->Reset(plant_);
  growing->Reset(plant_);
  const std::vector<double> fixed_norms =
      ErrorNorms(fixed.get(), plant_, reference_, 6);
  const std::vector<double> growing_norms =
      ErrorNorms(growing.get(), plant_, reference_, 6);
  for (int k = 1; k + 1 < static_cast<int>(fixed_norms.size()); ++k) {
    const double before = fixed_norms[k] / fixed_norms[k - 1];
    const double after = fixed_norms[k + 1] / fixed_norms[k];
    EXPECT_GE(after, before * (1 - 1e-12)) << "fixed weight, trial " << k;
  }
  ASSERT_LT(fixed_norms[1], 0.99 * fixed_norms[0]);  // it learns at all
  const double first = growing_norms[1] / growing_norms[0];
  const double second = growing_norms[2] / growing_norms[1];
  EXPECT_LT(second, 0.9 * first);
}

TEST(NormOptimalVaryingWeightTest, RejectsAFractionalTrialCount) {
  try {
    MakeLaw("norm-optimal", {{"q_growth_trials", {2.5}}}, 3);
    FAIL() << "accepted 2.5 trials";
  } catch (const ConfigError& error) {
    EXPECT_THAT(std::string(error.what()), HasSubstr("q_growth_trials"));
  }
}

// Riccati solver and the law's dense path against the normal equations
// solved independently, for the true degrees and for over-estimated ones
// (which put non-zero blocks above the block diagonal of G).
class NormOptimalMimoTest : public ::testing::TestWithParam<std::vector<int>> {
};

TEST_P(NormOptimalMimoTest, RiccatiAndDenseMatchNormalEquations) {
  const DiscreteLinearModel model = testing::MixedDegreeModel();
  ASSERT_EQ(RelativeDegrees(model), (std::vector<int>{1, 2, 3}));
  const std::vector<int> degrees = GetParam();
  const int samples = 60;
  const StateSpaceLiftedModel lifted(model, samples, degrees);
  const Eigen::MatrixXd g = lifted.ToDense();
  const bool above_diagonal = degrees != std::vector<int>{1, 2, 3};
  EXPECT_EQ(g.block(0, 3, 3, 3).norm() > 0.1, above_diagonal);
  const Eigen::Vector3d q(1.0, 0.5, 2.0);
  // r against sigma_max(G)^2 ~ 1e6 keeps the normal matrix's condition
  // number near 1e5, so every solve is accurate to ~1e-11.
  const Eigen::Vector3d r(10.0, 20.0, 5.0);
  std::mt19937 generator(7);
  std::normal_distribution<double> normal;
  Eigen::VectorXd e(samples * 3);
  for (int i = 0; i < e.size(); ++i) e(i) = normal(generator);
  const Eigen::VectorXd q_lifted = q.replicate(samples, 1);
  Eigen::MatrixXd normal_matrix = g.transpose() * q_lifted.asDiagonal() * g;
  normal_matrix.diagonal() += r.replicate(samples, 1);
  const Eigen::VectorXd rhs = g.transpose() * q_lifted.cwiseProduct(e);
  const Eigen::VectorXd expected = normal_matrix.ldlt().solve(rhs);

  const NormOptimalRiccatiSolver solver(model, samples, degrees, q, r);
  const Eigen::VectorXd step = solver.Solve(e);
  EXPECT_LT((step - expected).norm(), 1e-10 * expected.norm());
  // Residual of the normal equations: independent of their conditioning.
  EXPECT_LT((normal_matrix * step - rhs).norm(), 1e-12 * rhs.norm());

  auto law = MakeLaw("norm-optimal",
                     {{"q", {q(0), q(1), q(2)}}, {"r", {r(0), r(1), r(2)}}}, 3);
  law->Reset(lifted);
  const Eigen::VectorXd law_step =
      law->Update(Eigen::VectorXd::Zero(samples * 3), e);
  EXPECT_LT((law_step - expected).norm(), 1e-10 * expected.norm());
}

INSTANTIATE_TEST_SUITE_P(Degrees, NormOptimalMimoTest,
                         ::testing::Values(std::vector<int>{1, 2, 3},
                                           std::vector<int>{2, 3, 3}));

TEST(NormOptimalRiccatiTest, LawRejectsRiccatiOnDenseModel) {
  const DenseLiftedModel plant(ClosedLoopStand(), 20, {1, 1, 1});
  auto law = MakeLaw("norm-optimal", {{"solver", {1}}}, 3);
  EXPECT_THROW(law->Reset(plant), std::invalid_argument);
}

// Paper's Euler model of one axis without feedback: relative degree 2.
DiscreteLinearModel EulerDoubleIntegrator() {
  const double inertia = 10.7e-3;
  return DiscretiseEuler((Eigen::MatrixXd(2, 2) << 0, 1, 0, 0).finished(),
                         (Eigen::MatrixXd(2, 1) << 0, 1 / inertia).finished(),
                         (Eigen::MatrixXd(1, 2) << 1, 0).finished(),
                         kSamplePeriodS);
}

TEST(PTypeLawTest, ShiftedPTypeConvergesOnRelativeDegreeTwoPlant) {
  const DiscreteLinearModel model = EulerDoubleIntegrator();
  ASSERT_EQ(RelativeDegrees(model), std::vector<int>{2});
  const int samples = 20;
  const DenseLiftedModel plant(model, samples, {2});
  const double first_markov = MarkovParameter(model, 1)(0, 0);
  for (int n = 0; n < samples; ++n) {
    ASSERT_EQ(plant.matrix()(n, n), first_markov);
  }
  ASSERT_GT(first_markov, 0.0);
  // Small gain: I - kp G has every eigenvalue 0.8. Convergence is asymptotic
  // (the transient grows first, as the paper's P-type analysis allows).
  auto law = MakeLaw("p-type", {{"kp", {0.2 / first_markov}}}, 1);
  EXPECT_TRUE(law->Reset(plant).empty());
  const Eigen::VectorXd reference = SineReference(samples, 1);
  const std::vector<double> norms =
      ErrorNorms(law.get(), plant, reference, 400);
  EXPECT_LT(norms.back(), 1e-9 * norms.front());
}

TEST(PTypeLawTest, WarnsWhenTheShiftIsMissing) {
  // Indexed as if r = 1, the diagonal of G is C B = 0: every eigenvalue of
  // the error map is 1 and no gain can make P-type converge.
  const DenseLiftedModel unshifted(EulerDoubleIntegrator(), 20, {1});
  auto law = MakeLaw("p-type", {{"kp", {20}}}, 1);
  const std::vector<std::string> warnings = law->Reset(unshifted);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_THAT(warnings[0], HasSubstr("spectral radius"));
  const std::vector<double> norms =
      ErrorNorms(law.get(), unshifted, SineReference(20, 1), 50);
  EXPECT_GT(norms.back(), norms.front());
}

TEST(PTypeLawTest, RejectsNonSquarePlant) {
  const DiscreteLinearModel model{Eigen::MatrixXd::Identity(2, 2),
                                  Eigen::MatrixXd::Identity(2, 2),
                                  Eigen::MatrixXd::Identity(1, 2), 0.01};
  const DenseLiftedModel plant(model, 5, {1});
  auto law = MakeLaw("p-type", {}, 2);
  EXPECT_THROW(law->Reset(plant), std::invalid_argument);
}

// A one-state plant y(n+1) = u(n): G = I, so updates can be checked by hand.
DenseLiftedModel IdentityPlant(int samples, int channels) {
  return DenseLiftedModel(
      Eigen::MatrixXd::Identity(samples * channels, samples * channels),
      channels, channels, std::vector<int>(channels, 1));
}

TEST(ErrorFeedbackLawTest, DTypeUsesBackwardDifferenceWithZeroBefore) {
  const DenseLiftedModel plant = IdentityPlant(3, 2);
  auto law = MakeLaw("d-type", {{"kd", {2.0, 3.0}}}, 2);
  law->Reset(plant);
  Eigen::VectorXd u(6), e(6);
  u << 1, 1, 1, 1, 1, 1;
  e << 0.5, 1.0, 1.5, 0.0, 1.0, 4.0;  // (ch0, ch1) per sample
  Eigen::VectorXd expected(6);
  // ch0: 2 * (0.5 - 0), 2 * (1.5 - 0.5), 2 * (1.0 - 1.5)
  // ch1: 3 * (1.0 - 0), 3 * (0.0 - 1.0), 3 * (4.0 - 0.0)
  expected << 1 + 1.0, 1 + 3.0, 1 + 2.0, 1 - 3.0, 1 - 1.0, 1 + 12.0;
  EXPECT_LT((law->Update(u, e) - expected).norm(), 1e-15);
}

TEST(ErrorFeedbackLawTest, PdTypeAddsBothTerms) {
  const DenseLiftedModel plant = IdentityPlant(3, 1);
  auto law = MakeLaw("pd-type", {{"kp", {0.5}}, {"kd", {2.0}}}, 1);
  law->Reset(plant);
  const Eigen::Vector3d e(1.0, 3.0, 2.0);
  // 0.5 e(n) + 2 (e(n) - e(n-1)): 0.5 + 2, 1.5 + 4, 1 - 2.
  const Eigen::Vector3d expected(2.5, 5.5, -1.0);
  EXPECT_LT((law->Update(Eigen::Vector3d::Zero(), e) - expected).norm(), 1e-15);
  EXPECT_TRUE(std::isnan(law->last_gain()));
}

TEST(LawRegistryTest, BuiltinListsEveryLawOnce) {
  const LawRegistry registry = LawRegistry::Builtin();
  std::vector<std::string> names;
  for (const LawInfo& info : registry.laws()) names.push_back(info.name);
  EXPECT_EQ(names,
            (std::vector<std::string>{"p-type", "d-type", "pd-type", "gradient",
                                      "gradient-optimal", "norm-optimal",
                                      "constrained-norm-optimal"}));
  LawRegistry copy = registry;
  EXPECT_THROW(copy.Register(LawInfoOf<GradientLaw>()), std::invalid_argument);
  EXPECT_EQ(registry.Find("no-such-law"), nullptr);
}

TEST(LawRegistryTest, UnknownLawSuggestsTheNearestName) {
  try {
    LawRegistry::Builtin().Create("norm-optimel", {}, 3);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& error) {
    EXPECT_STREQ(error.what(),
                 "law.name: unknown law 'norm-optimel' (did you mean "
                 "'norm-optimal'?); known: p-type, d-type, pd-type, gradient, "
                 "gradient-optimal, norm-optimal, constrained-norm-optimal");
  }
}

}  // namespace
}  // namespace hbird
