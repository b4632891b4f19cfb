// law.settings.rate_limit_nm_per_s of the constrained law, as a scenario
// writes it: read into the settings, settable by --set and by events, and
// refused at its position with the key when it is not a positive finite
// number per input channel.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hbird/scenario/scenario_events.h"
#include "hbird/scenario/scenario_file.h"
#include "tests/scenario/scenario_file_fixture.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
using testing::ScenarioFileTest;

constexpr const char* kRateLawHead =
    "trials: 4\nlaw:\n  name: constrained-norm-optimal\n  settings:\n";

TEST_F(ScenarioFileTest, RateLimitIsReadAndSetByOverridesAndEvents) {
  const std::string path = Write(
      "scenarios/s.yaml", std::string(kRateLawHead) +
                              "    rate_limit_nm_per_s: [1.5, 1.5, 0.25]\n"
                              "events:\n  - {from_trial: 3, set: "
                              "{law.settings.rate_limit_nm_per_s: "
                              "0.5}}\n");
  const Scenario scenario = LoadScenarioFile(path, testing::BuiltinLaws());
  EXPECT_EQ(scenario.law.settings.at("rate_limit_nm_per_s"),
            (std::vector<double>{1.5, 1.5, 0.25}));
  const Scenario third =
      ApplyEvents(scenario, ActiveEvents(scenario, 3), testing::BuiltinLaws());
  EXPECT_EQ(third.law.settings.at("rate_limit_nm_per_s"),
            std::vector<double>{0.5});
  const Scenario set = LoadScenarioFile(path, testing::BuiltinLaws(),
                                        {"law.settings.rate_limit_nm_per_s=2"});
  EXPECT_EQ(set.law.settings.at("rate_limit_nm_per_s"), std::vector<double>{2});
}

TEST_F(ScenarioFileTest, BadRateLimitIsRefusedAtItsValueWithTheKey) {
  for (const std::string value : {"-1", "0", ".nan", ".inf", "[1, 2]"}) {
    const std::string path = Write(
        "scenarios/s.yaml",
        std::string(kRateLawHead) + "    rate_limit_nm_per_s: " + value + "\n");
    const std::string error = ErrorOf(path);
    EXPECT_EQ(error.rfind(path + ":5:", 0), 0u) << value << ": " << error;
    EXPECT_THAT(error, HasSubstr("law.settings.rate_limit_nm_per_s")) << value;
  }
  const std::string path = Write(
      "scenarios/s.yaml", std::string(kRateLawHead) +
                              "    r: 1.0e-4\nevents:\n  - {from_trial: 2, "
                              "set: {law.settings.rate_limit_nm_per_s: -3}}\n");
  const std::string error = ErrorOf(path);
  EXPECT_EQ(error.rfind(path + ":", 0), 0u) << error;
  EXPECT_THAT(error, HasSubstr("rate_limit_nm_per_s")) << error;
}

}  // namespace
}  // namespace hbird
