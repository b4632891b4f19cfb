// `hbird new`: a scenario of one's own that runs from any directory, whose
// run directory still runs after it is moved; bad names and existing files
// are refused in one line without touching anything.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "hbird/base/exit_code.h"
#include "tests/support/hbird_process.h"
#include "tests/support/temp_dir.h"

namespace hbird {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::RunHbirdArgs;

std::string NewFileText(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(NewCommandTest, ANewScenarioRunsAndItsMovedRunDirectoryRunsAgain) {
  testing::TemporaryDirectory home;
  const fs::path file = home.path() / "mine.yaml";
  const auto made = RunHbirdArgs(
      {"new", "mine", "--from", "paper_gilc", "--out", file.string()});
  ASSERT_EQ(made.exit_code, kExitOk) << made.output;
  const std::string text = NewFileText(file);
  EXPECT_THAT(text, HasSubstr("\nname: mine\n"));
  EXPECT_THAT(text, HasSubstr("# Gradient ILC"));  // the template's comments
  // Its own run directory, never the template's (whose results a run of
  // the copy would otherwise move aside).
  EXPECT_THAT(text, HasSubstr("\n  directory: runs/mine\n"));
  EXPECT_THAT(text, Not(HasSubstr("runs/paper_gilc")));

  const fs::path run = home.path() / "run";
  const auto flown = RunHbirdArgs({"run", file.string(), "--set", "trials=2",
                                   "--out", run.string(), "--no-plots"});
  ASSERT_EQ(flown.exit_code, kExitOk) << flown.output;
  const std::string resolved = NewFileText(run / "scenario.yaml");
  EXPECT_THAT(resolved, HasSubstr("model_file: \"hummingbird_stand.xml\""));
  EXPECT_THAT(resolved, Not(HasSubstr(HBIRD_SOURCE_DIR "/models")));

  const fs::path moved = home.path() / "elsewhere" / "run";
  fs::create_directories(moved.parent_path());
  fs::rename(run, moved);
  const auto again = RunHbirdArgs(
      {"run", (moved / "scenario.yaml").string(), "--set", "trials=1", "--out",
       (home.path() / "again").string(), "--no-plots"});
  EXPECT_EQ(again.exit_code, kExitOk) << again.output;
}

TEST(NewCommandTest, AnExistingFileIsNeverOverwritten) {
  testing::TemporaryDirectory home;
  const fs::path file = home.path() / "mine.yaml";
  std::ofstream(file) << "mine, not hbird's\n";
  const auto made = RunHbirdArgs({"new", "mine", "--out", file.string()});
  EXPECT_EQ(made.exit_code, kExitBadInput);
  EXPECT_THAT(made.output, HasSubstr(file.string() + ": already exists"));
  EXPECT_EQ(NewFileText(file), "mine, not hbird's\n");
}

TEST(NewCommandTest, BadNamesAndTemplatesAreOneLine) {
  testing::TemporaryDirectory home;
  for (const std::string name : {"../escape", "a b", "-x", ""}) {
    const auto made =
        RunHbirdArgs({"new", name, "--out", (home.path() / "x.yaml").string()});
    EXPECT_NE(made.exit_code, kExitOk) << name;
    EXPECT_FALSE(fs::exists(home.path() / "x.yaml")) << name;
  }
  const auto unknown =
      RunHbirdArgs({"new", "x", "--from", "no_such_scenario", "--out",
                    (home.path() / "x.yaml").string()});
  EXPECT_EQ(unknown.exit_code, kExitBadInput);
  EXPECT_THAT(unknown.output,
              HasSubstr("--from no_such_scenario: expected the name of a "
                        "shipped scenario"));
  EXPECT_EQ(std::count(unknown.output.begin(), unknown.output.end(), '\n'), 1);
}

}  // namespace
}  // namespace hbird
