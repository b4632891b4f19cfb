// A law update that overflows is divergence, reported where it happens.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "hbird/scenario/scenario_file.h"
#include "hbird/trial/campaign.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

TEST(CampaignSafetyTest, AnInputWhoseNormOverflowsIsDivergence) {
  // kp = 1e307 on errors of ~0.05 rad: every input sample is finite
  // (~5e305 N m) but ||u||^2 overflows, so ||u|| is infinite.
  const Scenario scenario = ParseScenario(
      std::string("plant: {model_file: ") + HBIRD_SOURCE_DIR +
          "/models/hummingbird_stand.xml}\ntrials: 3\n"
          "timing: {trial_length_s: 0.5}\n"
          "reference: {roll: {type: sine, amplitude_rad: 0.05, period_s: "
          "0.5}}\n"
          "law: {name: p-type, settings: {kp: 1.0e+307}}\n",
      "/tmp/overflow.yaml", testing::BuiltinLaws());
  const CampaignResult result = RunCampaign(scenario, testing::BuiltinLaws());
  EXPECT_TRUE(result.diverged);
  ASSERT_EQ(result.trials.size(), 1u);  // stopped before flying it
  // Named as what it is: finite samples, an overflowing norm.
  EXPECT_THAT(result.divergence_message, HasSubstr("2-norm overflows"));
  EXPECT_THAT(result.divergence_message, Not(HasSubstr("non-finite")));
}

}  // namespace
}  // namespace hbird
