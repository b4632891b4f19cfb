// Robust convergence under model mismatch on linear plants (ilc-notes.md,
// "Robust convergence"): the theory's bounds on both sides, and the
// predicted contraction equal to what running the law measures.
#include "hbird/laws/predicted_convergence.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hbird/ilc/analytic_model.h"
#include "hbird/ilc/lifted_model.h"
#include "hbird/laws/gradient_law.h"
#include "hbird/laws/law_registry.h"
#include "tests/support/random_normal.h"

namespace hbird {
namespace {

constexpr int kSamples = 40;  // small: every dense map stays cheap

DiscreteLinearModel Stand(double inertia_scale) {
  AnalyticStandParameters parameters;
  for (double& inertia : parameters.inertia_kgm2) inertia *= inertia_scale;
  PdGains gains;
  gains.kp_nm_per_rad = {0.2, 0.2, 0.2};
  gains.kd_nms_per_rad = {0.065, 0.065, 0.085};
  return AnalyticAttitudeModel(parameters, gains, 0.001, 0.01,
                               AnalyticDiscretisation::kZeroOrderHold);
}

DenseLiftedModel Lifted(const DiscreteLinearModel& model) {
  return DenseLiftedModel(model, kSamples, RelativeDegrees(model));
}

// ||e_1||..||e_K|| of `law` (Reset on its nominal model) flown on `plant`.
Eigen::VectorXd FlyOnPlant(LearningLaw& law, const LiftedModel& plant,
                           const Eigen::VectorXd& reference, int trials) {
  Eigen::VectorXd norms(trials);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(plant.input_size());
  for (int k = 0; k < trials; ++k) {
    const Eigen::VectorXd e = reference - plant.Apply(u);
    norms[k] = e.norm();
    if (k + 1 < trials) u = law.Update(u, e);
  }
  return norms;
}

std::unique_ptr<LearningLaw> Make(
    const std::string& name,
    const std::map<std::string, std::vector<double>>& settings) {
  return LawRegistry::Builtin().Create(name, settings, 3);
}

TEST(PredictedConvergence, GradientGainMismatchBoundHoldsOnBothSides) {
  const DenseLiftedModel nominal = Lifted(Stand(1.0));
  const double sigma = LargestSingularValue(nominal, 400, 1e-12);
  const double beta = 0.5 / (sigma * sigma);
  // gamma < 2 / (beta ||G||^2) = 4 converges, above it diverges.
  const double bound = 2.0 / (beta * sigma * sigma);
  ASSERT_NEAR(bound, 4.0, 1e-9);
  const Eigen::VectorXd r =
      testing::RandomNormalVector(nominal.output_size(), 7);
  for (const double gamma : {0.5, 0.95 * bound, 1.05 * bound, 1.5 * bound}) {
    SCOPED_TRACE(gamma);
    const DenseLiftedModel plant(gamma * nominal.matrix(), 3, 3,
                                 nominal.relative_degrees());
    auto law = Make("gradient", {{"beta", {beta}}});
    law->Reset(nominal);
    const Eigen::VectorXd norms = FlyOnPlant(*law, plant, r, 300);
    const MeasuredContraction measured = MeasureContraction(norms);
    const ContractionPrediction predicted =
        PredictContraction(*law, plant, r, 300, /*with_spectrum=*/true);
    if (gamma < bound) {
      EXPECT_TRUE(measured.monotone);
      EXPECT_LT(measured.final_ratio, 1.0);
      EXPECT_LT(predicted.spectral_radius, 1.0);
      EXPECT_LT(predicted.norm_2, 1.0);
    } else {
      EXPECT_FALSE(measured.monotone);
      EXPECT_GT(measured.final_ratio, 1.0);
      EXPECT_GT(predicted.spectral_radius, 1.0);
      // The growing mode is the top singular one: 1 - gamma beta sigma^2.
      EXPECT_NEAR(predicted.spectral_radius, gamma * beta * sigma * sigma - 1.0,
                  1e-6);
    }
  }
}

TEST(PredictedConvergence, NormOptimalConvergesForEveryGainUpToTwo) {
  const DenseLiftedModel nominal = Lifted(Stand(1.0));
  const Eigen::VectorXd r =
      testing::RandomNormalVector(nominal.output_size(), 7);
  for (const double gamma : {0.05, 0.5, 1.0, 1.5, 2.0}) {
    SCOPED_TRACE(gamma);
    const DenseLiftedModel plant(gamma * nominal.matrix(), 3, 3,
                                 nominal.relative_degrees());
    auto law = Make("norm-optimal", {{"r", {1e-6}}});
    law->Reset(nominal);
    const MeasuredContraction measured =
        MeasureContraction(FlyOnPlant(*law, plant, r, 40));
    EXPECT_TRUE(measured.monotone);
    EXPECT_LT(measured.final_ratio, 1.0);
    const ContractionPrediction predicted =
        PredictContraction(*law, plant, r, 40, /*with_spectrum=*/true);
    EXPECT_LE(predicted.norm_2, 1.0 + 1e-9);
  }
  // Beyond 2 it fails: the well-learnt directions overshoot by 1 - gamma.
  const DenseLiftedModel plant(2.5 * nominal.matrix(), 3, 3,
                               nominal.relative_degrees());
  auto law = Make("norm-optimal", {{"r", {1e-6}}});
  law->Reset(nominal);
  EXPECT_GT(MeasureContraction(FlyOnPlant(*law, plant, r, 40)).final_ratio,
            1.0);
}

TEST(PredictedConvergence, PredictionEqualsMeasurementOnLinearPlants) {
  const DenseLiftedModel nominal = Lifted(Stand(1.0));
  // A structured mismatch: 1.6x inertia, and a one-sample input delay.
  const DenseLiftedModel heavier = Lifted(Stand(1.6));
  const DelayedLiftedModel plant(heavier, 1);
  const Eigen::VectorXd r =
      testing::RandomNormalVector(nominal.output_size(), 7);
  const std::vector<
      std::pair<std::string, std::map<std::string, std::vector<double>>>>
      laws = {{"gradient", {}},
              {"norm-optimal", {{"r", {1e-4}}}},
              {"p-type", {{"kp", {2.0}}}},
              {"pd-type", {{"kp", {1.0}}, {"kd", {2.0}}}}};
  constexpr int kTrials = 12;
  for (const auto& [name, settings] : laws) {
    SCOPED_TRACE(name);
    auto flown = Make(name, settings);
    flown->Reset(nominal);
    const MeasuredContraction measured =
        MeasureContraction(FlyOnPlant(*flown, plant, r, kTrials));
    auto law = Make(name, settings);
    law->Reset(nominal);
    const ContractionPrediction predicted =
        PredictContraction(*law, plant, r, kTrials, /*with_spectrum=*/true);
    EXPECT_NEAR(predicted.rate, measured.rate, 1e-6 * measured.rate);
    EXPECT_NEAR(predicted.final_ratio, measured.final_ratio,
                1e-6 * measured.final_ratio);
    EXPECT_EQ(predicted.monotone, measured.monotone);
    // The dense map agrees with the operator form it was built from.
    const Eigen::MatrixXd map =
        ErrorMap(plant.ToDense(),
                 LearningMatrix(*law, plant.input_size(), plant.output_size()));
    Eigen::VectorXd e = r;
    for (int k = 1; k < kTrials; ++k) e = map * e;
    EXPECT_NEAR(e.norm() / r.norm(), measured.final_ratio,
                1e-6 * measured.final_ratio);
  }
}

TEST(PredictedConvergence, DelayShiftsTheOutputAndItsAdjointMatches) {
  const DenseLiftedModel nominal = Lifted(Stand(1.0));
  const DelayedLiftedModel delayed(nominal, 2);
  const Eigen::MatrixXd dense = delayed.ToDense();
  EXPECT_TRUE(dense.topRows(6).isZero());
  const Eigen::VectorXd u =
      testing::RandomNormalVector(nominal.input_size(), 7);
  const Eigen::VectorXd e =
      testing::RandomNormalVector(nominal.output_size(), 7).reverse();
  EXPECT_LT((delayed.Apply(u) - dense * u).norm(), 1e-12 * u.norm());
  EXPECT_LT((delayed.Adjoint(e) - dense.transpose() * e).norm(),
            1e-12 * e.norm());
}

TEST(MeasureContraction, TrialsToTenAndOnePercent) {
  Eigen::VectorXd norms(5);
  norms << 1.0, 0.5, 0.09, 0.01, 0.02;
  const MeasuredContraction m = MeasureContraction(norms);
  EXPECT_EQ(m.trials_to_10_percent, 3);
  EXPECT_EQ(m.trials_to_1_percent, 4);
  EXPECT_FALSE(m.monotone);
  EXPECT_DOUBLE_EQ(m.final_ratio, 0.02);
  EXPECT_DOUBLE_EQ(m.last_ratio, 2.0);
}

}  // namespace
}  // namespace hbird
