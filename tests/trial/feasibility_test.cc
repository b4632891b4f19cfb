// Feasibility before trial 1: the torque a reference needs (against a hand
// calculation), and the warnings for a reference beyond the rotors'
// authority and a gain beyond the monotone bound, none for the shipped
// paper_gilc.
#include "hbird/trial/feasibility.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "hbird/scenario/scenario_file.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

Feasibility FeasibilityOf(const std::vector<std::string>& overrides) {
  const Scenario scenario =
      LoadScenarioFile(testing::ShippedScenarioPath("paper_gilc"),
                       testing::BuiltinLaws(), overrides);
  const CampaignSetup setup = PrepareCampaign(scenario);
  return CheckFeasibility(scenario, setup, testing::BuiltinLaws());
}

bool AnyWarningHas(const Feasibility& f, const std::string& text) {
  for (const std::string& w : f.warnings) {
    if (w.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(FeasibilityTest, ReferenceTorqueOfASineIsInertiaTimesAcceleration) {
  // roll = A sin(w t) on the ideal stand: tau = -I A w^2 sin(w t), peak
  // I A w^2 = 5.28e-3 N m.
  const Plant plant = Plant::Load(testing::IdealPlantSettings());
  const double a = 0.05, w = M_PI, ts = 0.01, ixx = 10.7e-3;
  Eigen::MatrixXd reference = Eigen::MatrixXd::Zero(201, 3);
  for (int n = 0; n < 201; ++n) reference(n, 0) = a * std::sin(w * n * ts);
  const Eigen::MatrixXd torque = ReferenceTorque(plant, reference, ts);
  for (int n = 1; n < 200; ++n) {
    const double expected = -ixx * a * w * w * std::sin(w * n * ts);
    ASSERT_NEAR(torque(n, 0), expected, 2e-3 * ixx * a * w * w) << n;
    ASSERT_NEAR(torque(n, 1), 0.0, 1e-9);
  }
}

TEST(FeasibilityTest, ShippedGradientOptimalNeedsNoWarning) {
  const Feasibility f = FeasibilityOf({});
  EXPECT_TRUE(f.warnings.empty()) << f.warnings.front();
  for (int c = 0; c < 3; ++c) {
    EXPECT_LT(f.peak_torque_nm[c], kAuthorityMargin * f.authority_nm[c]);
  }
  EXPECT_LT(f.predicted_final_ratio, 0.1);
  EXPECT_FALSE(f.fixed_map);  // eq. 35's gain, frozen for the prediction
  EXPECT_TRUE(f.prediction_skipped.empty());
  EXPECT_GT(f.gain_bound, 0.0);
  // The frozen optimal gain is a gradient step below the bound.
  EXPECT_LT(f.gradient_gain, f.gain_bound);
  EXPECT_EQ(FeasibilityLines(f).size(), 3u);
}

TEST(FeasibilityTest, OneTrialSaysWhyThereIsNoRatioRatherThanNaN) {
  const Feasibility f = FeasibilityOf({"trials=1"});
  EXPECT_TRUE(std::isnan(f.predicted_final_ratio));
  EXPECT_EQ(f.ratio_undefined, "a campaign of one trial learns nothing");
  const std::vector<std::string> lines = FeasibilityLines(f);
  ASSERT_GE(lines.size(), 2u);
  EXPECT_THAT(lines[1], HasSubstr("||e_K|| / ||e_1|| not defined (a "
                                  "campaign of one trial learns nothing)"));
  for (const std::string& line : lines) {
    EXPECT_THAT(line, Not(HasSubstr("nan"))) << line;
  }
  EXPECT_TRUE(FeasibilityOf({}).ratio_undefined.empty());
}

TEST(FeasibilityTest, GainAboveTheMonotoneBoundWarnsWhatToChange) {
  const double bound = FeasibilityOf({}).gain_bound;
  char beta[32];
  std::snprintf(beta, sizeof(beta), "%.17g", 3 * bound);
  const Feasibility f = FeasibilityOf(
      {"law.name=gradient", std::string("law.settings={beta: ") + beta + "}"});
  EXPECT_NEAR(f.gradient_gain, 3 * bound, 1e-6 * bound);
  EXPECT_GT(f.predicted_final_ratio, 1.0);
  EXPECT_TRUE(AnyWarningHas(f, "lower law.settings beta below"))
      << (f.warnings.empty() ? "no warning" : f.warnings.front());
}

// u_{k+1} = 0.9 (u_k + 0.5 e_k), a Q-filtered P-type law that does not
// declare its form (LearningLaw's default): counts its updates.
class UndeclaredLaw final : public LearningLaw {
 public:
  explicit UndeclaredLaw(int* updates) : updates_(updates) {}
  std::vector<std::string> Reset(const LiftedModel&) override { return {}; }
  Eigen::VectorXd Update(const Eigen::VectorXd& u,
                         const Eigen::VectorXd& e) override {
    ++*updates_;
    return 0.9 * (u + 0.5 * e);
  }

 private:
  int* updates_;
};

// A law that does not say it is u + L e is not predicted as one: no ratio,
// no contraction warning, a note instead, and the law is never called.
TEST(FeasibilityTest, LawOfUndeclaredFormIsNotPredicted) {
  int updates = 0;
  LawRegistry registry = LawRegistry::Builtin();
  LawInfo info;
  info.name = "undeclared";
  info.summary = "a Q-filtered P-type law";
  info.create = [&updates](const LawConfig&) {
    return std::unique_ptr<LearningLaw>(
        std::make_unique<UndeclaredLaw>(&updates));
  };
  registry.Register(std::move(info));
  const Scenario scenario =
      LoadScenarioFile(testing::ShippedScenarioPath("paper_gilc"), registry,
                       {"law.name=undeclared", "law.settings={}"});
  const CampaignSetup setup = PrepareCampaign(scenario);
  const Feasibility f = CheckFeasibility(scenario, setup, registry);
  EXPECT_EQ(updates, 0);
  EXPECT_TRUE(std::isnan(f.predicted_final_ratio));
  EXPECT_TRUE(std::isnan(f.spectral_radius));
  EXPECT_TRUE(std::isnan(f.gradient_gain));
  EXPECT_TRUE(f.warnings.empty()) << f.warnings.front();
  EXPECT_EQ(f.prediction_skipped,
            "law 'undeclared' does not declare itself a fixed linear map "
            "u_(k+1) = u_k + L e_k, so it is not predicted as one "
            "(--predict-by-update SECONDS runs its own update on the model)");
  const std::vector<std::string> lines = FeasibilityLines(f);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[1], "no contraction prediction: " + f.prediction_skipped);
}

// Asked for (--predict-by-update), the same law is predicted by its own
// update on the nominal model: the ratio equals the closed form of
// u_{k+1} = 0.9 (u_k + 0.5 e_k) on the dense G, and differs from what the
// old u + L e reading (L e = Update(0, e) = 0.45 e) predicted.
TEST(FeasibilityTest, LawOfFormOtherIsPredictedByItsOwnUpdateWhenAsked) {
  int updates = 0;
  LawRegistry registry = LawRegistry::Builtin();
  LawInfo info;
  info.name = "undeclared";
  info.summary = "a Q-filtered P-type law";
  info.create = [&updates](const LawConfig&) {
    return std::unique_ptr<LearningLaw>(
        std::make_unique<UndeclaredLaw>(&updates));
  };
  registry.Register(std::move(info));
  const Scenario scenario =
      LoadScenarioFile(testing::ShippedScenarioPath("paper_gilc"), registry,
                       {"law.name=undeclared", "law.settings={}",
                        "timing.trial_length_s=3", "trials=8"});
  const CampaignSetup setup = PrepareCampaign(scenario);
  FeasibilityOptions options;
  options.predict_by_update_s = 60;
  const Feasibility f = CheckFeasibility(scenario, setup, registry, options);
  EXPECT_TRUE(f.by_own_update);
  EXPECT_TRUE(f.own_update_complete);
  EXPECT_EQ(f.own_update_trials, 8);
  EXPECT_EQ(updates, 7);
  EXPECT_TRUE(f.prediction_skipped.empty()) << f.prediction_skipped;

  const Eigen::MatrixXd g = setup.lifted->ToDense();
  const Eigen::VectorXd& r = setup.lifted_reference;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(g.cols());
  Eigen::VectorXd plus_le = r;  // e_{k+1} = (I - 0.45 G) e_k
  for (int k = 1; k < 8; ++k) {
    u = 0.9 * (u + 0.5 * (r - g * u));
    plus_le -= 0.45 * (g * plus_le);
  }
  const double truth = (r - g * u).norm() / r.norm();
  const double old_reading = plus_le.norm() / r.norm();
  EXPECT_NEAR(f.predicted_final_ratio, truth, 1e-9 * truth);
  EXPECT_GT(std::abs(old_reading - truth), 0.01 * truth)
      << "the fixture no longer tells the two readings apart";
  const std::vector<std::string> lines = FeasibilityLines(f);
  ASSERT_GE(lines.size(), 2u);
  EXPECT_THAT(lines[1], HasSubstr("by the law's own update (8 of 8 trials)"))
      << lines[1];
}

// A law that throws while it is predicted is no error of the scenario: the
// prediction says it failed (validate and run print this same line).
class ThrowingLaw final : public LearningLaw {
 public:
  std::vector<std::string> Reset(const LiftedModel&) override { return {}; }
  LawForm form() const override { return LawForm::kFixedLinear; }
  Eigen::VectorXd Update(const Eigen::VectorXd&,
                         const Eigen::VectorXd&) override {
    throw std::runtime_error("no update today");
  }
};

TEST(FeasibilityTest, APredictionThatFailsIsANoteNotAnError) {
  LawRegistry registry = LawRegistry::Builtin();
  LawInfo info;
  info.name = "throwing";
  info.summary = "throws in Update";
  info.create = [](const LawConfig&) {
    return std::unique_ptr<LearningLaw>(std::make_unique<ThrowingLaw>());
  };
  registry.Register(std::move(info));
  const Scenario scenario = LoadScenarioFile(
      testing::ShippedScenarioPath("paper_gilc"), registry,
      {"law.name=throwing", "law.settings={}", "timing.trial_length_s=2"});
  const CampaignSetup setup = PrepareCampaign(scenario);
  const Feasibility f = CheckFeasibility(scenario, setup, registry);
  EXPECT_EQ(f.prediction_skipped,
            "the prediction of law 'throwing' failed: no update today");
  EXPECT_TRUE(std::isnan(f.predicted_final_ratio));
  EXPECT_GT(f.peak_torque_nm.norm(), 0.0);  // the torque part is kept
}

TEST(FeasibilityTest, StepBeyondTheAuthorityWarnsItWillSaturate) {
  const Feasibility f = FeasibilityOf(
      {"reference.roll={type: step, amplitude_rad: 0.5, start_s: 1.0}"});
  EXPECT_GT(f.peak_torque_nm[0], f.authority_nm[0]);
  EXPECT_TRUE(AnyWarningHas(f, "the rotors will saturate"));
  EXPECT_TRUE(AnyWarningHas(f, "roll"));
}

}  // namespace
}  // namespace hbird
