// The name table that decides what a rerun moves aside: every name hbird
// writes (and every writer's leftovers), nothing else.
#include "hbird/output/previous_results.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "tests/support/temp_dir.h"

namespace hbird {
namespace {

namespace fs = std::filesystem;

TEST(PreviousResultsTest, RunNamesCoverReportMatVideosAndLeftovers) {
  for (const char* name : {"scenario.yaml",
                           "summary.json",
                           "trials.csv",
                           "timing.json",
                           "trial_001.csv",
                           "trial_0100.csv",
                           "convergence.png",
                           "tracking.png",
                           "input.png",
                           "report.html",
                           "run.mat",
                           "trial_016.mp4",
                           "trials_003_vs_016.mp4",
                           "trial_002_t0.25s.png",
                           "report.html.tmp.4242.0123456789abcdef",
                           "run.mat.partial",
                           "report.html.stale",
                           "run.mat.stale",
                           "summary.json.tmp",
                           ".hbird-work-a1B2c3",
                           ".hbird-plot-Zz9yY8",
                           "convergence_relative.png",
                           "error.svg",
                           "input.svg",
                           "model_geometry.json"}) {
    EXPECT_TRUE(std::regex_match(name, RunResultNames())) << name;
  }
  for (const char* name :
       {".hbird.lock", "notes.txt", "my_report.html", "report.html.bak",
        "run.mat.orig", "data.mat", "paper.png", "scenario.yaml~",
        ".hbird-work-", ".hbird-other-abcdef", "cases", "error.txt",
        "my_geometry.json"}) {
    EXPECT_FALSE(std::regex_match(name, RunResultNames())) << name;
  }
}

TEST(PreviousResultsTest, SweepNamesCoverReportAndMat) {
  for (const char* name :
       {"cases", "sweep.csv", "sweep.json", "robustness.png", "timing.json",
        "report.html", "sweep.mat", "sweep.mat.stale", ".hbird-work-abcdef",
        "sweep.json.tmp.1.ff"}) {
    EXPECT_TRUE(std::regex_match(name, SweepResultNames())) << name;
  }
  for (const char* name : {".hbird.lock", "notes.txt", "run.mat"}) {
    EXPECT_FALSE(std::regex_match(name, SweepResultNames())) << name;
  }
}

TEST(PreviousResultsTest, MovesOnlyMatchingEntriesAndNothingIsLost) {
  const ::hbird::testing::TemporaryDirectory temp("hbird_prev_");
  const std::string pattern = temp.path().string();
  const fs::path root = pattern;
  const fs::path run = root / "run";
  fs::create_directories(run / ".hbird-work-abcdef");
  for (const char* name :
       {"summary.json", "report.html", "run.mat", "notes.txt", ".hbird.lock"}) {
    std::ofstream(run / name) << name;
  }
  std::ofstream(run / ".hbird-work-abcdef" / "video.mp4") << "half";
  const auto aside = MovePreviousResultsAside(run.string(), RunResultNames());
  ASSERT_TRUE(aside);
  const fs::path kept = *aside;
  EXPECT_EQ(kept.parent_path(), root);
  for (const char* name : {"summary.json", "report.html", "run.mat"}) {
    EXPECT_TRUE(fs::exists(kept / name)) << name;
    EXPECT_FALSE(fs::exists(run / name)) << name;
  }
  EXPECT_TRUE(fs::exists(kept / ".hbird-work-abcdef" / "video.mp4"));
  EXPECT_TRUE(fs::exists(run / "notes.txt"));
  EXPECT_TRUE(fs::exists(run / ".hbird.lock"));
  EXPECT_FALSE(fs::exists(kept / "notes.txt"));
}

}  // namespace
}  // namespace hbird
