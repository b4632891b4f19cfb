// stand.preset: the default of every imperfection key, a key the file gives
// wins, and the resolved YAML names the preset and holds every value.
#include "hbird/scenario/stand_preset.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "hbird/scenario/scenario_file.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

Scenario Parse(const std::string& text) {
  return ParseScenario(text, testing::ShippedModelPath() + ".yaml",
                       testing::BuiltinLaws());
}

TEST(StandPresetTest, WithoutAStandSectionTheStandIsIdeal) {
  const Scenario s = Parse("trials: 2\n");
  EXPECT_EQ(s.stand, StandSettings{});
  EXPECT_EQ(s.stand.preset, StandPreset::kIdeal);
  EXPECT_EQ(s.plant.com_offset_m, (Vec3{0, 0, 0}));
  EXPECT_EQ(s.plant.joint_frictionloss_nm, 0.0);
  EXPECT_EQ(s.measurement.bias_rad, (Vec3{0, 0, 0}));
}

TEST(StandPresetTest, RealisticSetsEveryImperfectionAndFileKeysWin) {
  const StandPresetValues v = StandPresetOf(StandPreset::kRealistic);
  const Scenario s = Parse(
      "stand: {preset: realistic, disturbance_variation: 0.25}\n"
      "plant: {joint_frictionloss_nm: 1.0e-3}\n"
      "measurement: {delay_samples: 1}\n");
  EXPECT_EQ(s.stand.preset, StandPreset::kRealistic);
  EXPECT_EQ(s.plant.com_offset_m, v.com_offset_m);
  EXPECT_GT(s.plant.com_offset_m[2], 0.0);  // above the pivot
  EXPECT_EQ(s.plant.joint_damping_nms_per_rad, v.joint_damping_nms_per_rad);
  EXPECT_EQ(s.plant.joint_frictionloss_nm, 1.0e-3);  // the file's
  EXPECT_EQ(s.measurement.noise_std_rad, v.noise_std_rad);
  EXPECT_EQ(s.measurement.bias_rad, v.bias_rad);
  EXPECT_EQ(s.measurement.delay_samples, 1);
  EXPECT_EQ(s.stand.initial_angle_std_rad, v.initial_angle_std_rad);
  EXPECT_EQ(s.stand.initial_rate_std_radps, v.initial_rate_std_radps);
  EXPECT_EQ(s.stand.disturbance_variation, 0.25);  // the file's

  // The resolved YAML names the preset, holds every value and reads back
  // to the same scenario (and the same text).
  const std::string text = EmitResolved(s);
  EXPECT_THAT(text, HasSubstr("preset: realistic")) << text;
  EXPECT_THAT(text, HasSubstr("bias_rad:")) << text;
  const Scenario again = Parse(text);
  EXPECT_EQ(again, s);
  EXPECT_EQ(EmitResolved(again), text);
}

TEST(StandPresetTest, IdealPresetOverridesNothingTheFileGives) {
  const Scenario s = Parse(
      "stand: {preset: ideal}\n"
      "plant: {com_offset_m: [0, 0, -0.01]}\n");
  EXPECT_EQ(s.plant.com_offset_m, (Vec3{0, 0, -0.01}));
  EXPECT_EQ(s.measurement.noise_std_rad, (Vec3{0, 0, 0}));
}

TEST(StandPresetTest, AnUnknownPresetIsOneLineNamingTheKey) {
  try {
    Parse("stand: {preset: wobbly}\n");
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_THAT(what, HasSubstr("stand.preset")) << what;
    EXPECT_THAT(what, HasSubstr("realistic")) << what;
    EXPECT_THAT(what, Not(HasSubstr("\n")));
  }
}

}  // namespace
}  // namespace hbird
