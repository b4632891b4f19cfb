// The constrained law in a campaign: its limits default to the rotors'
// torque authority about hover, and on a reference that needs more than
// that the rotors never clip what it learns, where today's law is clipped.
#include <gtest/gtest.h>

#include <string>

#include "hbird/scenario/scenario_file.h"
#include "hbird/trial/campaign.h"
#include "hbird/trial/campaign_setup.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using testing::BuiltinLaws;

struct ConstrainedRun {
  CampaignResult result;
  double largest_input_nm[3] = {0, 0, 0};  // over every trial's learnt input
  Eigen::Vector3d authority_nm;
};

ConstrainedRun RunAuthorityScenario(const std::string& law) {
  const Scenario scenario = LoadScenarioFile(
      testing::ShippedScenarioPath("authority_120_constrained"),
      BuiltinLaws(), {"law.name=" + law});
  ConstrainedRun run;
  run.authority_nm = PrepareCampaign(scenario).nominal.TorqueAuthority();
  run.result = RunCampaign(
      scenario, BuiltinLaws(), [&](const TrialRecord& record,
                                   const TrialMetrics&) {
        for (int c = 0; c < 3; ++c) {
          run.largest_input_nm[c] =
              std::max(run.largest_input_nm[c],
                       record.requested_torque_nm.col(c).cwiseAbs().maxCoeff());
        }
      });
  return run;
}

TEST(CampaignConstrainedTest, LearnsInsideTheAuthorityWhereTheClippedLawSaturates) {
  const ConstrainedRun clipped = RunAuthorityScenario("norm-optimal");
  const ConstrainedRun inside =
      RunAuthorityScenario("constrained-norm-optimal");
  ASSERT_FALSE(clipped.result.diverged);
  ASSERT_FALSE(inside.result.diverged);
  // The scenario asks for more yaw torque than the rotors have ...
  int clipped_samples = 0;
  for (const TrialMetrics& m : clipped.result.trials) {
    clipped_samples += m.saturated_samples;
  }
  EXPECT_GT(clipped_samples, 0);
  EXPECT_GT(clipped.largest_input_nm[2], 1.1 * clipped.authority_nm[2]);
  // ... and the constrained law never asks for it: no clipped sample in any
  // trial, every learnt sample within +-authority.
  for (const TrialMetrics& m : inside.result.trials) {
    EXPECT_EQ(m.saturated_samples, 0) << "trial " << m.trial;
  }
  for (int c = 0; c < 3; ++c) {
    EXPECT_LE(inside.largest_input_nm[c], inside.authority_nm[c]) << c;
  }
  // It is at the limit (the limit binds) and it still learnt.
  EXPECT_GT(inside.largest_input_nm[2], 0.999 * inside.authority_nm[2]);
  EXPECT_LT(inside.result.trials.back().error_2norm[2],
            0.01 * inside.result.trials.front().error_2norm[2]);
  // Clipping breaks the clipped law's convergence (its error grows again
  // once the rotors clip it); the constrained one keeps falling.
  EXPECT_LT(inside.result.trials.back().error_2norm[2],
            0.5 * clipped.result.trials.back().error_2norm[2]);
}

}  // namespace
}  // namespace hbird
