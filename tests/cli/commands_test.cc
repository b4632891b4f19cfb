#include "hbird/cli/commands.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

#include "hbird/plant/mujoco_messages.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

namespace fs = std::filesystem;

// Runs RunCommand against a fake campaign, so the command's own behaviour
// (exit codes, outputs written as trials finish, messages) is what is tested.
class RunCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(root_ / "scenarios");
    fs::create_directories(root_ / "models");
    std::ofstream(root_ / "models/hummingbird_stand.xml") << "<mujoco/>\n";
    scenario_ = (root_ / "scenarios/fake.yaml").string();
    std::ofstream(scenario_) << "trials: 4\n";
    options_.scenario_file = scenario_;
    options_.output_directory = (root_ / "out").string();
  }

  // Reports `trials` trials; the last one diverges if asked.
  static CampaignRunner Fake(int trials, bool diverge_last) {
    return [=](const Scenario& scenario, const LawRegistry&,
               const TrialObserver& observer) {
      CampaignResult result;
      for (int k = 1; k <= trials; ++k) {
        TrialRecord record;
        record.trial = k;
        record.time_s = Eigen::VectorXd::LinSpaced(3, 0.0, 0.02);
        record.reference_rad = Eigen::MatrixXd::Zero(3, 3);
        record.output_rad = Eigen::MatrixXd::Constant(3, 3, 0.1 / k);
        record.requested_torque_nm = Eigen::MatrixXd::Zero(3, 3);
        record.applied_torque_nm = Eigen::MatrixXd::Zero(3, 3);
        TrialMetrics metrics;
        metrics.trial = k;
        metrics.error_2norm = {0.1 / k, 0.0, 0.0};
        metrics.diverged = diverge_last && k == trials;
        record.diverged = metrics.diverged;
        result.trials.push_back(metrics);
        if (observer) observer(record, metrics);
      }
      result.diverged = diverge_last;
      result.divergence_message =
          diverge_last ? "trial " + std::to_string(trials) + " diverged" : "";
      EXPECT_EQ(scenario.trials, 4);
      return result;
    };
  }

  nlohmann::json Summary() const {
    std::ifstream in(root_ / "out/summary.json");
    return nlohmann::json::parse(in);
  }

  testing::TemporaryDirectory temp_dir_{"hbird_command_"};
  const fs::path root_ = temp_dir_.path();
  std::string scenario_;
  RunOptions options_;
  std::ostringstream out_;
  std::ostringstream err_;
};

TEST(PrintLawsTest, ShowsAliasesAndTheWordsOfAChoice) {
  std::ostringstream out;
  PrintLaws(testing::BuiltinLaws(), out);
  const std::string text = out.str();
  EXPECT_THAT(text, HasSubstr("monotone  (also: G-ILC)\n")) << text;
  EXPECT_THAT(text, HasSubstr("(also: NO-ILC)")) << text;
  EXPECT_THAT(text, HasSubstr("solver               default dense ")) << text;
  EXPECT_THAT(text, HasSubstr("(one of dense | riccati)")) << text;
}

TEST_F(RunCommandTest, SuccessfulRunPrintsProgressAndResultsPath) {
  EXPECT_EQ(
      RunCommand(options_, testing::BuiltinLaws(), out_, err_, Fake(4, false)),
      kExitOk);
  EXPECT_EQ(out_.str(),
            "results: " + (root_ / "out/summary.json").string() + "\n" +
                "report: " + (root_ / "out/report.html").string() + "\n");
  EXPECT_THAT(
      err_.str(),
      HasSubstr("trial 1/4  error 2-norm roll 1.000e-01 pitch 0.000e+00 "
                "yaw 0.000e+00 rad  ("))
      << err_.str();
  EXPECT_THAT(err_.str(), HasSubstr("trial 4/4  error 2-norm roll 2.500e-02"));
  EXPECT_EQ(Summary()["trials"].size(), 4u);
  EXPECT_TRUE(fs::exists(root_ / "out/trial_004.csv"));
}

TEST_F(RunCommandTest, QuietSuppressesProgress) {
  options_.quiet = true;
  EXPECT_EQ(
      RunCommand(options_, testing::BuiltinLaws(), out_, err_, Fake(4, false)),
      kExitOk);
  // No progress line (the fixture's stand-in model still gets its one
  // warning: it has no geometry for the replay).
  EXPECT_THAT(err_.str(), Not(HasSubstr("trial "))) << err_.str();
}

TEST_F(RunCommandTest, DivergenceExitsThreeWithOutputsWritten) {
  EXPECT_EQ(
      RunCommand(options_, testing::BuiltinLaws(), out_, err_, Fake(2, true)),
      kExitDiverged);
  const nlohmann::json summary = Summary();
  ASSERT_EQ(summary["trials"].size(), 2u);
  EXPECT_EQ(summary["trials"][1]["diverged"], true);
  EXPECT_EQ(summary["diverged"], true);
  EXPECT_THAT(err_.str(), HasSubstr("hbird: error: trial 2 diverged\n"));
  EXPECT_THAT(out_.str(), HasSubstr("results: "));
}

TEST_F(RunCommandTest, CampaignFailureExitsTwoWithOneLineError) {
  const CampaignRunner failing = [](const Scenario&, const LawRegistry&,
                                    const TrialObserver&) -> CampaignResult {
    throw std::runtime_error("model: bad MJCF");
  };
  EXPECT_EQ(RunCommand(options_, testing::BuiltinLaws(), out_, err_, failing),
            kExitRuntimeFailure);
  EXPECT_EQ(err_.str(), "hbird: error: model: bad MJCF\n");
}

// summary.json always says why the trials end where they do.
TEST_F(RunCommandTest, SummarySaysWhyTheCampaignStopped) {
  ASSERT_EQ(
      RunCommand(options_, testing::BuiltinLaws(), out_, err_, Fake(4, false)),
      kExitOk);
  EXPECT_EQ(Summary()["stopped"]["reason"], "finished");
  EXPECT_EQ(Summary()["stopped"]["message"], "");
  ASSERT_EQ(
      RunCommand(options_, testing::BuiltinLaws(), out_, err_, Fake(2, true)),
      kExitDiverged);
  EXPECT_EQ(Summary()["stopped"]["reason"], "diverged");
  EXPECT_EQ(Summary()["stopped"]["message"], "trial 2 diverged");
}

// A law (or MuJoCo) that throws after some trials: the trials flown stay,
// and summary.json carries the error's own line, not an empty message.
TEST_F(RunCommandTest, AnErrorAfterTheFirstTrialIsTheSummarysStopReason) {
  const CampaignRunner two_then_error = [](const Scenario& scenario,
                                           const LawRegistry& laws,
                                           const TrialObserver& observer) {
    Fake(2, false)(scenario, laws, observer);
    throw MujocoError("MuJoCo: Stack overflow");
    return CampaignResult{};
  };
  EXPECT_EQ(
      RunCommand(options_, testing::BuiltinLaws(), out_, err_, two_then_error),
      kExitRuntimeFailure);
  const nlohmann::json summary = Summary();
  EXPECT_EQ(summary["trials"].size(), 2u);
  EXPECT_EQ(summary["finished"], false);
  EXPECT_EQ(summary["stopped"]["reason"], "error");
  EXPECT_EQ(summary["stopped"]["message"], "MuJoCo: Stack overflow");
  EXPECT_THAT(err_.str(), HasSubstr("hbird: error: MuJoCo: Stack overflow\n"))
      << err_.str();
  EXPECT_THAT(out_.str(), HasSubstr("partial results: "));
}

TEST_F(RunCommandTest, BadScenarioExitsOneBeforeRunning) {
  options_.overrides = {"trials=0"};
  bool ran = false;
  const CampaignRunner spy = [&](const Scenario&, const LawRegistry&,
                                 const TrialObserver&) {
    ran = true;
    return CampaignResult{};
  };
  EXPECT_EQ(RunCommand(options_, testing::BuiltinLaws(), out_, err_, spy),
            kExitBadInput);
  EXPECT_FALSE(ran);
  EXPECT_EQ(err_.str(),
            "hbird: error: --set trials=0: expected an integer in [1, 10000], "
            "got 0\n");
  EXPECT_FALSE(fs::exists(root_ / "out"));
}

TEST_F(RunCommandTest, OutFlagOverridesScenarioDirectory) {
  options_.overrides = {"output.directory=" + (root_ / "ignored").string()};
  EXPECT_EQ(
      RunCommand(options_, testing::BuiltinLaws(), out_, err_, Fake(1, false)),
      kExitOk);
  EXPECT_TRUE(fs::exists(root_ / "out/summary.json"));
  EXPECT_FALSE(fs::exists(root_ / "ignored"));
}

TEST_F(RunCommandTest, ValidateCompilesTheModel) {
  // The placeholder <mujoco/> has no stand: run would fail at set-up.
  EXPECT_EQ(
      ValidateCommand({{scenario_}, {}}, testing::BuiltinLaws(), out_, err_),
      kExitBadInput);
  EXPECT_THAT(err_.str(), HasSubstr("no body named 'hummingbird'"))
      << err_.str();
  EXPECT_EQ(out_.str(), "");
}

TEST_F(RunCommandTest, ValidateReportsOkAndErrors) {
  // validate compiles the model: the shipped one, not the placeholder.
  const std::string good = (root_ / "scenarios/good.yaml").string();
  std::ofstream(good) << "trials: 4\ntiming: {trial_length_s: 1}\n"
                      << "plant: {model_file: " << HBIRD_SOURCE_DIR
                      << "/models/hummingbird_stand.xml}\n";
  const std::string bad = (root_ / "scenarios/bad.yaml").string();
  std::ofstream(bad) << "trials: 2\nseeed: 1\n";
  EXPECT_EQ(
      ValidateCommand({{good, bad}, {}}, testing::BuiltinLaws(), out_, err_),
      kExitBadInput);
  EXPECT_EQ(out_.str().rfind(good + ": ok (law norm-optimal, 4 trials", 0), 0u)
      << out_.str();
  EXPECT_EQ(err_.str(), "hbird: error: " + bad +
                            ":2:1: seeed: unknown key 'seeed' (did you mean "
                            "'seed'?)\n");
}

}  // namespace
}  // namespace hbird
