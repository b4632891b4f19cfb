// MuJoCo warns and resets the state instead of stopping on a bad number:
// a trial in which it warned is diverged, with the warning's name and time,
// never scored as a flight.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "hbird/plant/plant.h"
#include "hbird/scenario/scenario_file.h"
#include "hbird/trial/trial_runner.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

constexpr int kSamples = 50;

Scenario ShortScenario() {
  return ParseScenario(std::string("plant: {model_file: ") + HBIRD_SOURCE_DIR +
                           "/models/hummingbird_stand.xml}\ntrials: 1\n"
                           "timing: {trial_length_s: 0.5}\n",
                       "/tmp/warning.yaml", testing::BuiltinLaws());
}

TEST(MujocoWarningTest, AHugeInitialRateIsDivergenceWithMujocosWarning) {
  const Scenario scenario = ShortScenario();
  const Plant plant = Plant::Load(scenario.plant);
  TrialSettings settings = TrialSettingsOf(scenario, kSamples);
  // Finite, so the state check passes; MuJoCo finds qvel "huge" (> 1e10),
  // warns mjWARN_BADQVEL and resets the stand to level and rest.
  settings.initial_rate_std_radps = {1e300, 1e300, 1e300};
  TrialRunner runner(plant, settings);
  const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(kSamples, 3);
  const TrialRecord record = runner.Run(1, zero, zero);
  EXPECT_TRUE(record.diverged);
  EXPECT_EQ(record.mujoco_warning, "mjWARN_BADQVEL");
  EXPECT_EQ(record.mujoco_warning_time_s, 0.0);  // the first step
  EXPECT_THAT(record.divergence_reason,
              HasSubstr("MuJoCo warned mjWARN_BADQVEL"))
      << record.divergence_reason;
  EXPECT_THAT(record.divergence_reason, Not(HasSubstr("\n")));
  // Nothing after the warning is taken for a flight.
  EXPECT_TRUE(std::isnan(record.output_rad(1, 0)));
  EXPECT_TRUE(std::isnan(record.output_rad(kSamples - 1, 2)));
}

TEST(MujocoWarningTest, ANonFiniteInputIsDivergenceAtTheSampleItIsApplied) {
  const Scenario scenario = ShortScenario();
  const Plant plant = Plant::Load(scenario.plant);
  const TrialSettings settings = TrialSettingsOf(scenario, kSamples);
  TrialRunner runner(plant, settings);
  const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(kSamples, 3);
  Eigen::MatrixXd input = zero;
  input(20, 1) = std::numeric_limits<double>::quiet_NaN();
  const TrialRecord record = runner.Run(1, input, zero);
  EXPECT_TRUE(record.diverged) << "MuJoCo's warning was not noticed";
  // MuJoCo warns about the control, then about the acceleration it causes,
  // and the reset after the second clears the first one's counter.
  EXPECT_TRUE(record.mujoco_warning == "mjWARN_BADCTRL" ||
              record.mujoco_warning == "mjWARN_BADQACC")
      << record.divergence_reason;
  // Raised by a physics step of sample 20, not before it.
  EXPECT_GE(record.mujoco_warning_time_s, 20 * settings.sample_period_s);
  EXPECT_LT(record.mujoco_warning_time_s, 21 * settings.sample_period_s);
  // The samples before it are a flight and were kept.
  EXPECT_FALSE(std::isnan(record.output_rad(20, 0)));
  EXPECT_TRUE(std::isnan(record.output_rad(21, 0)));
}

TEST(MujocoWarningTest, AQuietTrialHasNoWarning) {
  const Scenario scenario = ShortScenario();
  const Plant plant = Plant::Load(scenario.plant);
  TrialRunner runner(plant, TrialSettingsOf(scenario, kSamples));
  const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(kSamples, 3);
  const TrialRecord record = runner.Run(1, zero, zero);
  EXPECT_FALSE(record.diverged) << record.divergence_reason;
  EXPECT_TRUE(record.mujoco_warning.empty());
}

}  // namespace
}  // namespace hbird
