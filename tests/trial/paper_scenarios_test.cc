// End to end: the shipped paper scenarios learn as the issue demands (and
// better than the paper's Table 3 ratios), reproducibly.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "hbird/scenario/scenario_file.h"
#include "hbird/trial/campaign.h"
#include "tests/support/file_text.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;

// Roll and pitch error decrease every trial and end below `max_ratio` of
// trial 1. Once a trial is below `floor_ratio` of trial 1 (the floor the
// linear model's mismatch with the nonlinear stand sets), the next may rise
// by at most a fifth: on the ideal (frictionless) stand norm-optimal ILC
// reaches 0.06% of trial 1 in trial 2, and trial 3 lands 10% above it.
void ExpectMonotoneConvergence(const CampaignResult& result, double max_ratio,
                               double floor_ratio = 0.0) {
  ASSERT_FALSE(result.diverged) << result.divergence_message;
  ASSERT_EQ(result.trials.size(), 16u);
  for (int c = 0; c < 2; ++c) {
    const double first = result.trials.front().error_2norm[c];
    for (size_t k = 1; k < result.trials.size(); ++k) {
      const double previous = result.trials[k - 1].error_2norm[c];
      const double allowed =
          previous < floor_ratio * first ? 1.2 * previous : previous;
      EXPECT_LT(result.trials[k].error_2norm[c], allowed)
          << "channel " << c << " trial " << k + 1;
    }
    const double ratio = result.trials.back().error_2norm[c] / first;
    EXPECT_LT(ratio, max_ratio) << "channel " << c;
  }
}

TEST(PaperScenariosTest,
     NormOptimalBeatsOnePercentAndDecreasesEveryTrialAboveTheFloor) {
  const CampaignResult result =
      RunCampaign(LoadScenarioFile(testing::ShippedScenarioPath("paper_noilc"),
                                   testing::BuiltinLaws()),
                  testing::BuiltinLaws());
  // The reference amplitude is chosen so that trial 1 equals Table 3's 1.92.
  EXPECT_NEAR(result.trials.front().error_2norm[0], 1.92, 1e-3);
  // paper: 0.121 / 1.92 = 6.3%; floor 0.1% of trial 1.
  ExpectMonotoneConvergence(result, 0.01, 1e-3);
}

TEST(PaperScenariosTest,
     GradientOptimalBeatsFivePercentAndDecreasesEveryTrial) {
  const CampaignResult result =
      RunCampaign(LoadScenarioFile(testing::ShippedScenarioPath("paper_gilc"),
                                   testing::BuiltinLaws()),
                  testing::BuiltinLaws());
  ExpectMonotoneConvergence(result, 0.05);  // paper: 0.309 / 1.92 = 16%
}

TEST(PaperScenariosTest, SameScenarioAndSeedGiveBitIdenticalResults) {
  const Scenario scenario =
      LoadScenarioFile(testing::ShippedScenarioPath("paper_gilc"),
                       testing::BuiltinLaws(), {"trials=3"});
  const CampaignResult a = RunCampaign(scenario, testing::BuiltinLaws());
  const CampaignResult b = RunCampaign(scenario, testing::BuiltinLaws());
  ASSERT_EQ(a.trials.size(), b.trials.size());
  for (size_t k = 0; k < a.trials.size(); ++k) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(a.trials[k].error_2norm[c], b.trials[k].error_2norm[c]);
    }
    EXPECT_EQ(a.trials[k].input_2norm, b.trials[k].input_2norm);
  }
}

TEST(PaperScenariosTest, GradientStepAboveTheBoundDivergesWithExitCode3) {
  // beta far above 2 / sigma_max(G)^2: the law warns, the stand tips over
  // the tilt limit, the run stops with exit code 3 and a readable summary.
  namespace fs = std::filesystem;
  const testing::TemporaryDirectory temp("hbird_diverge_");
  const fs::path out = temp.path() / "run";
  const std::string command =
      std::string(HBIRD_TEST_BINARY) + " run " +
      testing::ShippedScenarioPath("paper_gilc") + " --out " + out.string() +
      " --set law.name=gradient --set 'law.settings={beta: 1.0e+3}'"
      " --set trials=6 --quiet 2>" +
      (out.string() + ".err");
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
  const std::string messages = testing::FileText(out.string() + ".err");
  EXPECT_THAT(messages, HasSubstr("warning")) << messages;
  EXPECT_THAT(messages, HasSubstr("diverged")) << messages;
  std::ifstream in(out / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  EXPECT_TRUE(summary["trials"].back()["diverged"].get<bool>());
}

TEST(PaperScenariosTest, RunWritesTheSummaryShapeOtherToolsRead) {
  namespace fs = std::filesystem;
  const testing::TemporaryDirectory temp("hbird_summary_");
  const fs::path out = temp.path() / "run";
  const std::string command = std::string(HBIRD_TEST_BINARY) + " run " +
                              testing::ShippedScenarioPath("paper_noilc") +
                              " --out " + out.string() +
                              " --set trials=2 --quiet";
  ASSERT_EQ(std::system(command.c_str()), 0);
  std::ifstream in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_EQ(s["scenario"], "paper_noilc");
  EXPECT_EQ(s["law"], "norm-optimal");
  EXPECT_EQ(s["provenance"]["mujoco_version"], "2.2.2");
  EXPECT_EQ(s["provenance"]["scenario_sha256"].get<std::string>().size(), 64u);
  EXPECT_EQ(s["provenance"]["seed"], 0);
  ASSERT_EQ(s["trials"].size(), 2u);
  const auto& t2 = s["trials"][1];
  EXPECT_EQ(t2["trial"], 2);
  // Learning happened: trial 2 is far below trial 1.
  EXPECT_LT(t2["error_2norm"]["roll"].get<double>(),
            0.1 * s["trials"][0]["error_2norm"]["roll"].get<double>());
  EXPECT_GT(t2["input_2norm"].get<double>(), 0.0);
  EXPECT_EQ(t2["saturated_samples"], 0);
  EXPECT_FALSE(t2["diverged"].get<bool>());
  EXPECT_TRUE(fs::exists(out / "trial_001.csv"));
  EXPECT_TRUE(fs::exists(out / "trials.csv"));
  EXPECT_TRUE(fs::exists(out / "scenario.yaml"));
}

}  // namespace
}  // namespace hbird
