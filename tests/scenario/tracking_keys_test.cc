// The `tracking:` keys: read, written back unchanged, set by --set and by
// events, listed by the schema; bad values refused in one line at the key.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "hbird/scenario/scenario_emitter.h"
#include "hbird/scenario/scenario_error.h"
#include "hbird/scenario/scenario_events.h"
#include "hbird/scenario/scenario_file.h"
#include "hbird/scenario/scenario_keys.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using ::testing::Not;

using testing::BuiltinLaws;
using ::testing::HasSubstr;

std::string TrackingScenarioText(const std::string& tracking) {
  return "plant: {model_file: " + testing::ShippedModelPath() +
         "}\n"
         "trials: 4\n"
         "timing: {sample_period_s: 0.01, trial_length_s: 10.0}\n"
         "reference:\n"
         "  roll: {type: sine, amplitude_rad: 0.1, period_s: 10}\n" +
         tracking;
}

const char kTwoPoints[] =
    "tracking:\n"
    "  roll:\n"
    "    points:\n"
    "      - {t_s: 2, target_rad: 0.05}\n"
    "      - {t_s: 4, weight: 2}\n"
    "  yaw:\n"
    "    windows:\n"
    "      - {from_s: 6, to_s: 6.5, weight: 0.5}\n";

Scenario ParseTracking(const std::string& tracking,
                       const std::vector<std::string>& overrides = {}) {
  return ParseScenario(TrackingScenarioText(tracking), "t.yaml", BuiltinLaws(),
                       overrides);
}

std::string TrackingError(const std::string& tracking,
                          const std::vector<std::string>& overrides = {}) {
  try {
    ParseTracking(tracking, overrides);
  } catch (const ScenarioError& error) {
    return error.what();
  }
  return "";
}

TEST(TrackingKeysTest, ReadsPointsAndWindowsWithTheirDefaults) {
  const Scenario s = ParseTracking(kTwoPoints);
  ASSERT_TRUE(s.tracking.Active());
  const ChannelTracking& roll = s.tracking.channels[0];
  ASSERT_EQ(roll.points.size(), 2u);
  EXPECT_EQ(roll.points[0].t_s, 2.0);
  EXPECT_EQ(roll.points[0].target_rad, 0.05);
  EXPECT_EQ(roll.points[0].weight, 1.0);
  EXPECT_FALSE(roll.points[1].target_rad.has_value());  // r(t_s)
  EXPECT_EQ(roll.points[1].weight, 2.0);
  EXPECT_TRUE(s.tracking.channels[1].points.empty());
  const TrackingWindow& window = s.tracking.channels[2].windows.at(0);
  EXPECT_EQ(window.from_s, 6.0);
  EXPECT_EQ(window.to_s, 6.5);
  EXPECT_EQ(window.weight, 0.5);
}

TEST(TrackingKeysTest, TheResolvedScenarioReadsBackTheSame) {
  const Scenario s = ParseTracking(kTwoPoints);
  const std::string text = EmitResolved(s);
  EXPECT_THAT(text, HasSubstr("target_rad: reference"));
  const Scenario again = ParseScenario(text, "t.yaml", BuiltinLaws());
  EXPECT_EQ(again.tracking, s.tracking);
  EXPECT_EQ(EmitResolved(again), text);
}

TEST(TrackingKeysTest, WithoutTrackingTheResolvedScenarioHasNoSuchKey) {
  // Runs shared before tracking existed keep their scenario_sha256.
  const Scenario s = ParseTracking("");
  EXPECT_FALSE(s.tracking.Active());
  EXPECT_THAT(EmitResolved(s), ::testing::Not(HasSubstr("\ntracking:")));
}

TEST(TrackingKeysTest, SetChangesAPointAndEventsMayToo) {
  const Scenario set = ParseTracking(
      kTwoPoints, {"tracking.roll.points[1].t_s=3.5",
                   "tracking.roll.points[0].target_rad=reference"});
  EXPECT_EQ(set.tracking.channels[0].points[1].t_s, 3.5);
  EXPECT_FALSE(set.tracking.channels[0].points[0].target_rad.has_value());

  const Scenario with_event =
      ParseTracking(std::string(kTwoPoints) +
                    "events:\n"
                    "  - from_trial: 3\n"
                    "    set: {'tracking.roll.points[0].target_rad': 0.07}\n");
  const Scenario later = ApplyEvents(with_event, {0}, BuiltinLaws());
  EXPECT_EQ(later.tracking.channels[0].points[0].target_rad, 0.07);
  EXPECT_EQ(with_event.tracking.channels[0].points[0].target_rad, 0.05);
}

TEST(TrackingKeysTest, BadValuesAreRefusedAtTheirKeyInOneLine) {
  struct Case {
    std::string tracking;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"tracking:\n  roll:\n    points:\n      - {t_s: 2.005}\n",
       "t.yaml:9:15: tracking.roll.points[0].t_s: expected a time on the "
       "sample grid (a multiple of timing.sample_period_s = 0.01 s), got "
       "2.005 s"},
      {"tracking:\n  roll:\n    points:\n      - {t_s: 12}\n",
       "t.yaml:9:15: tracking.roll.points[0].t_s: expected a time in [0, "
       "timing.trial_length_s = 10] s, got 12"},
      {"tracking:\n  roll:\n    points:\n      - {t_s: .nan}\n",
       "t.yaml:9:15: tracking.roll.points[0].t_s: expected a finite number"},
      {"tracking:\n  roll:\n    points:\n      - {t_s: 2, weight: -1}\n",
       "t.yaml:9:26: tracking.roll.points[0].weight: expected a number >= 0, "
       "got -1"},
      {"tracking:\n  roll:\n    points:\n      - {t_s: 2, target_rad: up}\n",
       "tracking.roll.points[0].target_rad: expected a number (rad) or "
       "reference, got up"},
      {"tracking:\n  roll:\n    points:\n      - {target_rad: 0.1}\n",
       "t.yaml:9:9: tracking.roll.points[0]: missing key 't_s'"},
      {"tracking:\n  pitch:\n    windows:\n      - {from_s: 5, to_s: 4}\n",
       "tracking.pitch.windows[0].to_s: expected to_s >= from_s = 5 s, got "
       "4 s"},
      {"tracking:\n  pitch:\n    windows:\n      - {from_s: 5}\n",
       "tracking.pitch.windows[0]: missing key 'to_s'"},
      {"tracking:\n  rol:\n    points: []\n",
       "tracking.rol: unknown key 'rol' (did you mean 'roll'?)"},
      {"tracking:\n  roll:\n    points: {t_s: 1}\n",
       "tracking.roll.points: expected a list of maps with t_s, target_rad, "
       "weight, got a map"},
  };
  for (const Case& c : cases) {
    const std::string message = TrackingError(c.tracking);
    EXPECT_THAT(message, HasSubstr(c.expected)) << c.tracking;
    EXPECT_THAT(message, Not(HasSubstr(std::string(1, '\n')))) << message;
  }
  EXPECT_THAT(TrackingError(kTwoPoints, {"tracking.roll.points[0].t_s=-2"}),
              HasSubstr("--set tracking.roll.points[0].t_s=-2: expected a "
                        "number >= 0"));
}

TEST(TrackingKeysTest, TheSchemaListsEveryTrackingKey) {
  std::vector<std::string> paths;
  for (const SchemaKey& key : ScenarioSchemaKeys()) paths.push_back(key.path);
  for (const char* path :
       {"tracking", "tracking.roll.points", "tracking.roll.points[].t_s",
        "tracking.roll.points[].target_rad", "tracking.roll.points[].weight",
        "tracking.yaw.windows[].from_s", "tracking.yaw.windows[].to_s",
        "tracking.pitch.windows[].weight"}) {
    EXPECT_NE(std::find(paths.begin(), paths.end(), path), paths.end()) << path;
  }
}

}  // namespace
}  // namespace hbird
