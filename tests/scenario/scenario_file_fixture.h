// A scratch tree shaped like the repository for the scenario-file tests:
// DIR/scenarios/*.yaml next to DIR/models/hummingbird_stand.xml (the default
// model_file), each test in its own temporary directory.
#ifndef HBIRD_TESTS_SCENARIO_SCENARIO_FILE_FIXTURE_H_
#define HBIRD_TESTS_SCENARIO_SCENARIO_FILE_FIXTURE_H_

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/support/scenario_error_of.h"
#include "tests/support/temp_dir.h"

namespace hbird::testing {

class ScenarioFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = temp_.path();
    std::filesystem::create_directories(root_ / "scenarios");
    std::filesystem::create_directories(root_ / "models");
    Write("models/hummingbird_stand.xml", "<mujoco/>\n");
  }

  std::string Write(const std::string& relative, const std::string& text) {
    const std::filesystem::path path = root_ / relative;
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path) << text;
    return path.string();
  }

  // The one-line message LoadScenarioFile throws (empty if none).
  std::string ErrorOf(const std::string& path,
                      const std::vector<std::string>& overrides = {}) {
    return ScenarioErrorOf(path, overrides);
  }

  TemporaryDirectory temp_{"hbird_scenario_"};
  std::filesystem::path root_;
};

}  // namespace hbird::testing

#endif  // HBIRD_TESTS_SCENARIO_SCENARIO_FILE_FIXTURE_H_
