// `tracking:` in a campaign on the MuJoCo stand: the law learns the weighted
// error, the metrics are of it, the full-trajectory norm is kept beside it,
// and a window over the whole trial is the plain campaign to the bit.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "hbird/scenario/scenario_error.h"
#include "hbird/scenario/scenario_file.h"
#include "hbird/trial/campaign.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
using testing::BuiltinLaws;

// A 2 s PD-stabilised campaign with roll and pitch sines.
std::string TrackedCampaignText(const std::string& law, int trials,
                                const std::string& tracking) {
  return "plant: {model_file: " + testing::ShippedModelPath() +
         "}\n"
         "trials: " +
         std::to_string(trials) +
         "\n"
         "timing: {trial_length_s: 2.0}\n"
         "reference:\n"
         "  roll: {type: sine, amplitude_rad: 0.05, start_s: 0.2, "
         "period_s: 1.6}\n"
         "  pitch: {type: sine, amplitude_rad: 0.05, start_s: 0.2, "
         "period_s: 1.6}\n"
         "feedback: {enabled: true, kp_nm_per_rad: [0.2, 0.2, 0.2], "
         "kd_nms_per_rad: [0.065, 0.065, 0.085]}\n"
         "law: " +
         law + "\n" + tracking;
}

CampaignResult RunTracked(const std::string& law, int trials,
                          const std::string& tracking) {
  const Scenario scenario = ParseScenario(
      TrackedCampaignText(law, trials, tracking), "c.yaml", BuiltinLaws());
  return RunCampaign(scenario, BuiltinLaws());
}

TEST(CampaignTrackingTest, AWindowOverTheWholeTrialIsThePlainCampaign) {
  const std::string whole =
      "tracking:\n"
      "  roll: {windows: [{from_s: 0, to_s: 2}]}\n"
      "  pitch: {windows: [{from_s: 0, to_s: 2}]}\n"
      "  yaw: {windows: [{from_s: 0, to_s: 2}]}\n";
  for (const char* law :
       {"{name: gradient-optimal}",
        "{name: norm-optimal, settings: {solver: riccati}}",
        "{name: norm-optimal, settings: {solver: dense}}"}) {
    const CampaignResult plain = RunTracked(law, 4, "");
    const CampaignResult tracked = RunTracked(law, 4, whole);
    ASSERT_EQ(plain.trials.size(), 4u);
    ASSERT_EQ(tracked.trials.size(), 4u);
    for (std::size_t k = 0; k < 4; ++k) {
      const TrialMetrics& p = plain.trials[k];
      const TrialMetrics& t = tracked.trials[k];
      EXPECT_FALSE(p.weighted);
      EXPECT_TRUE(t.weighted);
      EXPECT_EQ(t.error_2norm, p.error_2norm) << law << " trial " << k + 1;
      EXPECT_EQ(t.full_error_2norm, p.error_2norm) << law;
      EXPECT_EQ(t.input_2norm, p.input_2norm) << law << " trial " << k + 1;
    }
    // And learning happened (the comparison is not between two idle runs).
    EXPECT_LT(plain.trials[3].error_2norm[0],
              0.2 * plain.trials[0].error_2norm[0]);
  }
}

TEST(CampaignTrackingTest, PointErrorsVanishOnTheStandWhileTheRestIsFree) {
  // Four instants per tilt channel, targets off the reference; yaw free.
  const std::string points =
      "tracking:\n"
      "  roll:\n"
      "    points: [{t_s: 0.5, target_rad: 0.04}, {t_s: 1.0},\n"
      "             {t_s: 1.5, target_rad: -0.03}, {t_s: 1.9}]\n"
      "  pitch:\n"
      "    points: [{t_s: 0.6, target_rad: 0.02}, {t_s: 1.2, weight: 3}]\n";
  const CampaignResult result = RunTracked(
      "{name: norm-optimal, settings: {solver: riccati, r: 1.0e-9}}", 5,
      points);
  ASSERT_EQ(result.trials.size(), 5u);
  for (int c = 0; c < 2; ++c) {
    const double first = result.trials[0].error_2norm[c];
    EXPECT_GT(first, 1e-3);
    EXPECT_LT(result.trials[4].error_2norm[c], 1e-6 * first) << c;
    for (std::size_t k = 1; k < 5; ++k) {
      EXPECT_LE(result.trials[k].error_2norm[c],
                result.trials[k - 1].error_2norm[c])
          << "channel " << c << " trial " << k + 1;
    }
    // Between the points the attitude is free: the whole-trial error stays.
    EXPECT_GT(result.trials[4].full_error_2norm[c],
              1e3 * result.trials[4].error_2norm[c]);
  }
  EXPECT_EQ(result.trials[4].error_2norm[2], 0.0);  // yaw: nothing tracked
  EXPECT_EQ(result.trials[4].error_rms_rad[2], 0.0);
  // The weighted RMS is sqrt(sum w e^2 / sum w): roll's four unit weights.
  EXPECT_DOUBLE_EQ(result.trials[0].error_rms_rad[0],
                   result.trials[0].error_2norm[0] / 2.0);
}

TEST(CampaignTrackingTest, AnInstantBeforeTheOutputAnswersIsRefusedAtItsKey) {
  const Scenario scenario = ParseScenario(
      TrackedCampaignText("{name: gradient-optimal}", 2,
                          "tracking:\n  roll:\n    points: [{t_s: 0}]\n"),
      "c.yaml", BuiltinLaws());
  try {
    CheckCampaign(scenario, BuiltinLaws());
    FAIL() << "an instant at 0 s was accepted";
  } catch (const ScenarioError& error) {
    EXPECT_THAT(std::string(error.what()),
                HasSubstr("c.yaml:11:20: tracking.roll.points[0].t_s: "
                          "expected a time the roll output can reach, from "
                          "0.01 s"));
  }
}

}  // namespace
}  // namespace hbird
