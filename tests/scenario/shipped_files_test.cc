// Where the stand model is found (shipped_files.h): a scenario anywhere
// finds hbird's model, a model next to the file wins, and a resolved
// scenario moved to another directory still finds its model.
#include "hbird/scenario/shipped_files.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "hbird/scenario/scenario_emitter.h"
#include "hbird/scenario/scenario_error.h"
#include "hbird/scenario/scenario_file.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

bool SameFile(const std::string& a, const std::string& b) {
  return fs::equivalent(a, b);
}

std::string WriteFile(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
  return path.string();
}

TEST(ShippedFilesTest, ScenarioAnywhereFindsTheShippedModel) {
  testing::TemporaryDirectory home;
  const std::string file = WriteFile(home.path() / "my.yaml", "name: my\n");
  const Scenario scenario = LoadScenarioFile(file, testing::BuiltinLaws());
  EXPECT_TRUE(SameFile(scenario.plant.model_file, testing::ShippedModelPath()))
      << scenario.plant.model_file;
}

TEST(ShippedFilesTest, AModelNextToTheFileWinsOverHbirds) {
  testing::TemporaryDirectory home;
  const std::string own = WriteFile(home.path() / kStandModelName, "<mujoco/>");
  EXPECT_EQ(ResolveModelPath(kStandModelName, home.path(), false),
            fs::absolute(own).lexically_normal().string());
}

TEST(ShippedFilesTest, APathWithADirectoryIsNotSearched) {
  testing::TemporaryDirectory home;
  const std::string resolved = ResolveModelPath(
      std::string("elsewhere/") + kStandModelName, home.path(), false);
  EXPECT_EQ(resolved, (home.path() / "elsewhere" / kStandModelName).string());
  EXPECT_FALSE(fs::exists(resolved));
}

TEST(ShippedFilesTest, OnlyHbirdsOwnModelsArePortable) {
  EXPECT_EQ(PortableModelPath(testing::ShippedModelPath()), kStandModelName);
  testing::TemporaryDirectory home;
  // Same file name, another directory: a user's model keeps its path.
  const std::string own = WriteFile(home.path() / kStandModelName, "<mujoco/>");
  EXPECT_EQ(PortableModelPath(own), own);
}

TEST(ShippedFilesTest, AResolvedScenarioMovedElsewhereStillRuns) {
  testing::TemporaryDirectory first, second;
  const std::string file = WriteFile(first.path() / "s.yaml", "name: s\n");
  const std::string resolved =
      EmitResolved(LoadScenarioFile(file, testing::BuiltinLaws()));
  EXPECT_THAT(resolved, HasSubstr(std::string("model_file: \"") +
                                  kStandModelName + "\""));
  EXPECT_THAT(resolved, ::testing::Not(HasSubstr(first.path().string())));
  const std::string moved =
      WriteFile(second.path() / "run" / "scenario.yaml", resolved);
  const Scenario again = LoadScenarioFile(moved, testing::BuiltinLaws());
  EXPECT_TRUE(SameFile(again.plant.model_file, testing::ShippedModelPath()));
}

TEST(ShippedFilesTest, AMissingModelNamesWhereItLooked) {
  testing::TemporaryDirectory home;
  const std::string file = WriteFile(
      home.path() / "s.yaml", "name: s\nplant: {model_file: nowhere.xml}\n");
  try {
    LoadScenarioFile(file, testing::BuiltinLaws());
    FAIL() << "a missing model was accepted";
  } catch (const ScenarioError& error) {
    EXPECT_THAT(error.what(), HasSubstr("plant.model_file"));
    EXPECT_THAT(error.what(),
                HasSubstr("model file not found: " +
                          (home.path() / "nowhere.xml").string()));
  }
}

}  // namespace
}  // namespace hbird
