// The certified region of `hbird robust` on the shipped mismatch sweeps,
// checked against the laws flown on the same linearised true plants (trial
// by trial, an independent computation from the SVD): sound (no certified
// plant's error ever rises), not vacuous (norm-optimal and fixed-beta
// gradient are certified on at least 80% of the inertia range where the
// error falls every trial), and the frequency condition beside it.
#include "hbird/trial/robust_region.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hbird/ilc/lifted_model.h"
#include "hbird/laws/predicted_convergence.h"
#include "hbird/plant/plant_linearisation.h"
#include "hbird/scenario/scenario_error.h"
#include "hbird/scenario/scenario_file.h"
#include "hbird/trial/campaign_setup.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using ::testing::Not;

using ::testing::HasSubstr;

// Short trials keep the dense SVDs small (3N = 300); the shipped sweeps'
// references start at 0.5 s (1 s for the CoM file).
Scenario RobustScenario(const std::string& name,
                        std::vector<std::string> overrides) {
  overrides.insert(overrides.begin(), "timing.trial_length_s=2");
  return LoadScenarioFile(testing::ShippedScenarioPath(name),
                          testing::BuiltinLaws(), overrides);
}

// The law flown for the scenario's trials on the linearised true plant at
// `point` (e_1 = r, the plant repeating from rest): does ||e_k|| fall every
// trial?
bool FlownMonotone(const Scenario& scenario, const RobustRegion& region,
                   const RobustPoint& point) {
  const CampaignSetup setup = PrepareCampaign(scenario);
  const Plant truth = Plant::Perturbed(
      setup.nominal,
      PerturbationAt(scenario.perturbation, region.axes, point.coordinates));
  const DenseLiftedModel g_true(
      LinearisePlant(truth, scenario.feedback, scenario.timing.sample_period_s),
      setup.num_samples, setup.relative_degrees);
  auto law = testing::BuiltinLaws().Create(scenario.law.name,
                                           scenario.law.settings, 3);
  law->Reset(*setup.lifted);
  const Eigen::VectorXd& r = setup.lifted_reference;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(g_true.input_size());
  Eigen::VectorXd norms(scenario.trials);
  norms[0] = r.norm();
  for (int k = 1; k < scenario.trials; ++k) {
    u = law->Update(u, r - g_true.Apply(u));
    norms[k] = (r - g_true.Apply(u)).norm();
  }
  // The sweep's own verdict (with its rounding slack).
  return MeasureContraction(norms).monotone;
}

struct Tally {
  int certified = 0;
  int monotone = 0;
  int both = 0;
};

Tally CheckSound(const Scenario& scenario, const RobustRegion& region) {
  Tally tally;
  for (const RobustPoint& point : region.points) {
    const bool monotone = FlownMonotone(scenario, region, point);
    tally.certified += point.certified;
    tally.monotone += monotone;
    tally.both += point.certified && monotone;
    EXPECT_TRUE(!point.certified || monotone)
        << scenario.name << " " << region.law << " at " << point.coordinates[0]
        << ": certified (||E|| = " << point.norm_2 << ") but the error rose";
  }
  return tally;
}

TEST(RobustRegionTest, SoundOnTheInertiaSweep) {
  for (const char* law : {"norm-optimal", "gradient"}) {
    const Scenario scenario = RobustScenario(
        "mismatch_inertia",
        {std::string("law.name=") + law, "uncertainty.points=9"});
    const RobustRegion region =
        ComputeRobustRegion(scenario, testing::BuiltinLaws());
    ASSERT_TRUE(region.certifiable) << law;
    const Tally t = CheckSound(scenario, region);
    EXPECT_GT(t.certified, 0) << law;
  }
}

TEST(RobustRegionTest, SoundOnTheMotorLagSweep) {
  const Scenario scenario =
      RobustScenario("mismatch_motor_lag", {"uncertainty.points=6"});
  const RobustRegion region =
      ComputeRobustRegion(scenario, testing::BuiltinLaws());
  ASSERT_TRUE(region.certifiable);
  const Tally t = CheckSound(scenario, region);
  EXPECT_GT(t.certified, 0);
}

TEST(RobustRegionTest, SoundOnTheComOffsetSweepOpenAndStabilised) {
  for (const char* feedback : {"true", "false"}) {
    const Scenario scenario = RobustScenario(
        "mismatch_com_offset",
        {std::string("feedback.enabled=") + feedback, "uncertainty.points=5"});
    const RobustRegion region =
        ComputeRobustRegion(scenario, testing::BuiltinLaws());
    ASSERT_TRUE(region.certifiable);
    CheckSound(scenario, region);
  }
}

TEST(RobustRegionTest, NotVacuousOnTheInertiaSweep) {
  // On the sweep's 17 log-spaced values the certified set covers at least
  // 80% of the values where the flown error falls every trial.
  for (const char* law : {"norm-optimal", "gradient"}) {
    const Scenario scenario =
        RobustScenario("mismatch_inertia", {std::string("law.name=") + law});
    const RobustRegion region =
        ComputeRobustRegion(scenario, testing::BuiltinLaws());
    ASSERT_EQ(region.points.size(), 17u);
    const Tally t = CheckSound(scenario, region);
    ASSERT_GT(t.monotone, 0) << law;
    EXPECT_GE(t.both, 0.8 * t.monotone)
        << law << ": certified " << t.both << " of " << t.monotone
        << " monotone values";
  }
}

TEST(RobustRegionTest, GradientCarriesTheFrequencyConditionWithItsMargin) {
  const Scenario scenario = RobustScenario(
      "mismatch_inertia", {"law.name=gradient", "uncertainty.points=3"});
  const RobustRegion region =
      ComputeRobustRegion(scenario, testing::BuiltinLaws());
  ASSERT_TRUE(region.gradient);
  // The default step is half the monotone bound: beta = 1 / sigma_max(G)^2.
  const double sigma = LargestSingularValue(*PrepareCampaign(scenario).lifted);
  EXPECT_NEAR(region.beta * sigma * sigma, 1.0, 1e-6);
  for (const RobustPoint& p : region.points) {
    ASSERT_TRUE(p.frequency.evaluated) << p.frequency.not_evaluated;
    EXPECT_EQ(p.frequency.points, 256);
    EXPECT_NEAR(p.frequency.margin, 1.0 - p.frequency.worst, 1e-15);
  }
}

TEST(RobustRegionTest, LawsThatAreNoFixedMapAreNotCertified) {
  for (const std::string law :
       {"law.name=gradient-optimal",
        "law={name: constrained-norm-optimal, settings: {limit_nm: 0.1}}"}) {
    const Scenario scenario =
        RobustScenario("mismatch_inertia", {law, "uncertainty.points=2"});
    const RobustRegion region =
        ComputeRobustRegion(scenario, testing::BuiltinLaws());
    EXPECT_FALSE(region.certifiable) << law;
    EXPECT_EQ(region.certified_points, 0) << law;
    EXPECT_FALSE(region.not_certified.empty()) << law;
    for (const RobustPoint& p : region.points) EXPECT_FALSE(p.certified);
  }
}

TEST(RobustRegionTest, AScenarioWithoutASetIsOneLineNamingTheKey) {
  const Scenario scenario =
      LoadScenarioFile(testing::ShippedScenarioPath("paper_noilc"),
                       testing::BuiltinLaws(), {"timing.trial_length_s=1"});
  try {
    ComputeRobustRegion(scenario, testing::BuiltinLaws());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_THAT(message,
                HasSubstr("paper_noilc.yaml: uncertainty: expected at least "
                          "one interval"))
        << message;
    EXPECT_THAT(message, Not(HasSubstr("\n")));
  }
}

}  // namespace
}  // namespace hbird
