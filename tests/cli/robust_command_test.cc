// `hbird robust`: the table, the JSON and CSV agree with each other and
// with the criterion (certified exactly where ||I - G_true L||_2 < 1 - 1e-9,
// the intervals the runs of certified values); validate prints the same
// summary; a scenario without a set is one line and exit 1.
#include "hbird/cli/robust_command.h"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "hbird/base/exit_code.h"
#include "hbird/cli/commands.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using ::testing::Not;

using ::testing::HasSubstr;

const std::vector<std::string> kShortInertia = {"timing.trial_length_s=2",
                                                "uncertainty.points=5"};

std::string Slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(RobustCommandTest, JsonCsvAndTableAgreeWithTheCriterion) {
  testing::TemporaryDirectory dir;
  RobustOptions options;
  options.scenario_file = testing::ShippedScenarioPath("mismatch_inertia");
  options.overrides = kShortInertia;
  options.json_file = (dir.path() / "r.json").string();
  options.csv_file = (dir.path() / "r.csv").string();
  std::ostringstream out, err;
  ASSERT_EQ(RobustCommand(options, testing::BuiltinLaws(), out, err), kExitOk)
      << err.str();
  const nlohmann::json r = nlohmann::json::parse(Slurp(options.json_file));
  EXPECT_EQ(r["law"], "norm-optimal");
  EXPECT_TRUE(r["certifiable"].get<bool>());
  ASSERT_EQ(r["points"].size(), 5u);
  int certified = 0;
  for (const auto& p : r["points"]) {
    const double norm = p["norm_2"].get<double>();
    EXPECT_EQ(p["certified"].get<bool>(), norm < 1.0 - 1e-9) << norm;
    certified += p["certified"].get<bool>();
  }
  EXPECT_EQ(r["certified_points"].get<int>(), certified);
  // The certified intervals are the runs of certified grid values.
  double covered = 0;
  for (const auto& interval : r["certified_intervals"]) {
    for (const auto& p : r["points"]) {
      const double v = p["coordinates"][0].get<double>();
      if (v >= interval[0].get<double>() && v <= interval[1].get<double>()) {
        EXPECT_TRUE(p["certified"].get<bool>()) << v;
        ++covered;
      }
    }
  }
  EXPECT_EQ(covered, certified);
  // One CSV row per point, in order, with the same verdicts.
  std::istringstream csv(Slurp(options.csv_file));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line,
            "inertia_scale_roll_pitch,norm_2,certified,flown_final_ratio,"
            "flown_monotone");
  for (const auto& p : r["points"]) {
    ASSERT_TRUE(std::getline(csv, line));
    EXPECT_THAT(line, HasSubstr(p["certified"].get<bool>() ? ",1," : ",0,"))
        << line;
  }
  EXPECT_THAT(out.str(),
              HasSubstr(fmt::format("certified monotone at {} of 5 grid points",
                                    certified)))
      << out.str();
  EXPECT_THAT(out.str(), HasSubstr("criterion ||I - G_true L||_2 < 1"));
}

TEST(RobustCommandTest, ValidatePrintsTheSameSummary) {
  RobustOptions options;
  options.scenario_file = testing::ShippedScenarioPath("mismatch_inertia");
  options.overrides = kShortInertia;
  std::ostringstream robust_out, robust_err, out, err;
  ASSERT_EQ(
      RobustCommand(options, testing::BuiltinLaws(), robust_out, robust_err),
      kExitOk);
  ASSERT_EQ(ValidateCommand({{options.scenario_file}, kShortInertia},
                            testing::BuiltinLaws(), out, err),
            kExitOk)
      << err.str();
  std::istringstream summary(robust_out.str());
  std::string line;
  int lines = 0;
  while (std::getline(summary, line) && !line.empty()) {
    EXPECT_THAT(out.str(), HasSubstr("  robust: " + line + "\n"))
        << line << "\n"
        << out.str();
    ++lines;
  }
  EXPECT_GE(lines, 4);
}

TEST(RobustCommandTest, GradientOptimalSaysWhatIsNotCertified) {
  RobustOptions options;
  options.scenario_file = testing::ShippedScenarioPath("mismatch_inertia");
  options.overrides = kShortInertia;
  options.overrides.push_back("law.name=gradient-optimal");
  std::ostringstream out, err;
  ASSERT_EQ(RobustCommand(options, testing::BuiltinLaws(), out, err), kExitOk);
  EXPECT_THAT(out.str(),
              HasSubstr("law gradient-optimal (varying gain): not "
                        "certified: the law's gain changes from trial to "
                        "trial"))
      << out.str();
  EXPECT_THAT(out.str(), Not(HasSubstr("||I-G_true L||")));
}

TEST(RobustCommandTest, AScenarioWithoutASetIsOneLine) {
  RobustOptions options;
  options.scenario_file = testing::ShippedScenarioPath("paper_noilc");
  std::ostringstream out, err;
  EXPECT_EQ(RobustCommand(options, testing::BuiltinLaws(), out, err),
            kExitBadInput);
  EXPECT_EQ(err.str(), "hbird: error: " + options.scenario_file +
                           ": uncertainty: expected at least one interval "
                           "(e.g. inertia_scale_roll_pitch: [0.5, 2]), got "
                           "none\n");
  EXPECT_TRUE(out.str().empty());
}

}  // namespace
}  // namespace hbird
