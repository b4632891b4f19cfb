// The uncertainty set of `hbird robust` (scenario `uncertainty:`): intervals
// read as written, and each mistake one line naming the file, the key and
// what was expected.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "hbird/scenario/scenario_file.h"
#include "tests/scenario/scenario_file_fixture.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using testing::ScenarioFileTest;

// The uncertainty set (hbird robust): intervals read as written, and each
// mistake one line naming the file, the key and what was expected.
class UncertaintyKeysTest : public ScenarioFileTest {};

TEST_F(UncertaintyKeysTest, IntervalsAreReadAndAbsentKeysAreEmpty) {
  const std::string path =
      Write("scenarios/u.yaml",
            "uncertainty:\n  inertia_scale_roll_pitch: [0.5, 2]\n"
            "  motor_time_constant_s: [0, 0.05]\n  points: 5\n");
  const Scenario s = LoadScenarioFile(path, testing::BuiltinLaws());
  EXPECT_EQ(s.uncertainty.inertia_scale_roll_pitch,
            (std::vector<double>{0.5, 2}));
  EXPECT_EQ(s.uncertainty.motor_time_constant_s,
            (std::vector<double>{0, 0.05}));
  EXPECT_TRUE(s.uncertainty.mass_scale.empty());
  EXPECT_EQ(s.uncertainty.points, 5);
  EXPECT_TRUE(s.uncertainty.declared());
  EXPECT_FALSE(LoadScenarioFile(Write("scenarios/none.yaml", "trials: 2\n"),
                                testing::BuiltinLaws())
                   .uncertainty.declared());
}

TEST_F(UncertaintyKeysTest, MistakesAreOneLineNamingTheKey) {
  const std::pair<std::string, std::string> cases[] = {
      {"uncertainty: {mass_scale: [0.9]}",
       "uncertainty.mass_scale: expected an interval [low, high] (or [] for "
       "perturbation's value), got 1 numbers"},
      {"uncertainty: {mass_scale: [1.2, 0.8]}",
       "uncertainty.mass_scale: expected low <= high, got [1.2, 0.8]"},
      {"uncertainty: {inertia_scale_roll: [0, 2]}",
       "uncertainty.inertia_scale_roll[0]: expected a scale factor in "
       "[0.001, 1000], got 0"},
      {"uncertainty: {motor_time_constant_s: [-1, 0.1]}",
       "uncertainty.motor_time_constant_s[0]: expected a number in [0, 10] "
       "s, got -1"},
      {"uncertainty: {com_offset_z_m: .nan}",
       "uncertainty.com_offset_z_m: expected a list of numbers"},
      {"uncertainty: {inertia_scale_roll_pitch: [0.5, 2], "
       "inertia_scale_roll: [0.5, 2]}",
       "uncertainty.inertia_scale_roll_pitch: expected either "
       "inertia_scale_roll_pitch or inertia_scale_roll / "
       "inertia_scale_pitch, got both"},
      {"uncertainty: {points: 1}",
       "uncertainty.points: expected an integer in [2, 1025], got 1"},
      {"uncertainty: {points: 100, mass_scale: [0.5, 2], "
       "inertia_scale_yaw: [0.5, 2]}",
       "uncertainty.points: expected at most 4096 grid points"},
  };
  for (const auto& [yaml, expected] : cases) {
    const std::string path = Write("scenarios/bad.yaml", yaml + "\n");
    const std::string message = ErrorOf(path);
    EXPECT_THAT(message, HasSubstr(path + ":")) << message;
    EXPECT_THAT(message, HasSubstr(expected)) << yaml << "\n  " << message;
    EXPECT_THAT(message, Not(HasSubstr(std::string(1, '\n')))) << message;
  }
}

}  // namespace
}  // namespace hbird
