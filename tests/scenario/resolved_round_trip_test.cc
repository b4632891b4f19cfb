// A run writes its resolved scenario as scenario.yaml; hbird must read that
// file back, and reading it again must change nothing (a fixed point). Tried
// for every shipped scenario under edge values of many keys, and for the
// case that broke it: a file under the read limit whose resolved form (every
// default listed) is over it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "hbird/base/text_file.h"
#include "hbird/scenario/scenario_file.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;

using testing::BuiltinLaws;
using testing::ShippedModelPath;
using testing::ShippedScenarioPath;

std::vector<std::string> ShippedScenarios() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(
           std::string(HBIRD_SOURCE_DIR) + "/scenarios")) {
    if (entry.path().extension() == ".yaml") {
      names.push_back(entry.path().stem().string());
    }
  }
  return names;
}

// Values at the edges of what the reader takes (or just past them: then
// the override is refused, which is fine, but nothing accepted may fail to
// come back).
const std::vector<std::string> kEdgeOverrides = {
    "seed=18446744073709551615",
    "description=\"tab\\there \\\"quoted\\\" back\\\\slash \\x01 \\u00e9 "
    "\\U0001F600 # not a comment: {a: [b]}\"",
    "name=\"n\\u00e9 'q' \\\"dq\\\" & * ! % @ `b`\"",
    "perturbation.mass_scale=1e-300",
    "perturbation.mass_scale=1e300",
    "perturbation.mass_scale=4.9406564584124654e-324",
    "plant.joint_damping_nms_per_rad=0",
    "plant.joint_damping_nms_per_rad=-0.0",
    "plant.joint_damping_nms_per_rad=1e-320",
    "reference.roll.amplitude_rad=-0.0",
    "reference.roll.amplitude_rad=1e-310",
    "reference.roll.end_s=.inf",
    "reference.roll.start_s=0.30000000000000004",
    "timing.sample_period_s=0.01",
    "trials=1",
    "output.directory=\"runs/dir with spaces/\\u00e9\"",
    "plant.integrator=rk4",
};

// Parse -> emit -> parse -> emit: both parses succeed, the texts agree,
// and the emitted text is no larger than hbird's read limit.
void ExpectFixedPoint(const std::string& file,
                      const std::vector<std::string>& overrides) {
  Scenario scenario;
  try {
    scenario = LoadScenarioFile(file, BuiltinLaws(), overrides);
  } catch (const ScenarioError&) {
    return;  // refused with a message: nothing to write back
  }
  const std::string text = EmitResolved(scenario);
  EXPECT_LE(text.size(), kMaxScenarioFileBytes);
  Scenario again;
  try {
    again = ParseScenario(text, scenario.source_file, BuiltinLaws());
  } catch (const ScenarioError& error) {
    ADD_FAILURE() << "the resolved scenario was refused: " << error.what()
                  << "\n--- resolved ---\n"
                  << text;
    return;
  }
  EXPECT_EQ(again, scenario);
  EXPECT_EQ(EmitResolved(again), text);
}

TEST(ResolvedRoundTripTest, EveryShippedScenarioUnderEdgeValuesComesBack) {
  for (const std::string& name : ShippedScenarios()) {
    SCOPED_TRACE(name);
    const std::string file = ShippedScenarioPath(name);
    ExpectFixedPoint(file, {});
    for (const std::string& edge : kEdgeOverrides) {
      SCOPED_TRACE(edge);
      ExpectFixedPoint(file, {edge});
    }
  }
}

TEST(ResolvedRoundTripTest, AFileWhoseResolvedFormIsOverTheReadLimitIsRefused) {
  // Under the limit as written, over it once every default is listed: a
  // run wrote a scenario.yaml that `hbird run DIR/scenario.yaml` refused.
  const std::string head =
      "plant: {model_file: " + ShippedModelPath() + "}\ndescription: ";
  const std::string text =
      head + std::string(kMaxScenarioFileBytes - head.size() - 64, 'd') + "\n";
  ASSERT_LE(text.size(), kMaxScenarioFileBytes);
  try {
    const Scenario scenario = ParseScenario(
        text, HBIRD_SOURCE_DIR "/scenarios/big.yaml", BuiltinLaws());
    FAIL() << "accepted; its resolved form has "
           << EmitResolved(scenario).size() << " bytes, the limit is "
           << kMaxScenarioFileBytes;
  } catch (const ScenarioError& error) {
    const std::string what = error.what();
    EXPECT_TRUE(what.starts_with(HBIRD_SOURCE_DIR
                                 "/scenarios/big.yaml: "
                                 "expected a scenario whose resolved form"))
        << what;
    EXPECT_THAT(what, HasSubstr("at most 16777216 bytes")) << what;
  }
}

}  // namespace
}  // namespace hbird
