// Sizes are bounded before anything is allocated, and the scenario file is
// read as a bounded regular file.
#include "hbird/scenario/scenario_limits.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "hbird/base/text_file.h"
#include "hbird/scenario/scenario_file.h"
#include "tests/support/scenario_error_of.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;

namespace fs = std::filesystem;

class ScenarioLimitsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = temp_.path();
    std::ofstream(root_ / "model.xml") << "<mujoco/>\n";
    path_ = (root_ / "s.yaml").string();
    std::ofstream(path_) << "plant: {model_file: model.xml}\n";
  }

  std::string ErrorOf(const std::string& path,
                      const std::vector<std::string>& overrides = {}) {
    return testing::ScenarioErrorOf(path, overrides);
  }
  ::hbird::testing::TemporaryDirectory temp_{"hbird_limits_"};
  fs::path root_;
  std::string path_;
};

TEST_F(ScenarioLimitsTest, SampleAndStepCountsThatWouldOverflowAreRefused) {
  // 3e7 s / 0.01 s = 3e9 samples: more than an int holds.
  const std::string wraps = ErrorOf(path_, {"timing.trial_length_s=3e7"});
  EXPECT_EQ(wraps.rfind(path_ + ": timing.trial_length_s: expected at most "
                                "1000000 samples per trial",
                        0),
            0u)
      << wraps;
  EXPECT_THAT(wraps, HasSubstr("got 3e+09")) << wraps;
  // 2e9 samples: would allocate tens of GB.
  EXPECT_THAT(ErrorOf(path_, {"timing.trial_length_s=2e7"}),
              HasSubstr("timing.trial_length_s"));
  // 1e298 physics steps per sample.
  const std::string steps = ErrorOf(path_, {"plant.timestep_s=1e-300"});
  EXPECT_THAT(steps,
              HasSubstr("plant.timestep_s: expected at most 1000000 physics "
                        "steps per ILC sample"))
      << steps;
  // Inside every bound: accepted as before.
  EXPECT_EQ(
      ErrorOf(path_, {"timing.trial_length_s=1000", "law.settings.solver=1"}),
      "");
}

TEST_F(ScenarioLimitsTest, TheDenseSolverIsRefusedWithItsEstimateAndAWayOut) {
  // N = 10,000 samples x 3: four 30000 x 30000 matrices, 28.8 GB.
  const std::string dense = ErrorOf(path_, {"timing.trial_length_s=100"});
  EXPECT_THAT(dense,
              HasSubstr("law.settings.solver: the dense norm-optimal solver"))
      << dense;
  EXPECT_THAT(dense, HasSubstr("28.8 GB")) << dense;
  EXPECT_THAT(dense, HasSubstr("Riccati")) << dense;
  EXPECT_DOUBLE_EQ(DenseSolverBytes(10000), 4 * 30000.0 * 30000.0 * 8);
  EXPECT_EQ(
      ErrorOf(path_, {"timing.trial_length_s=100", "law.settings.solver=1"}),
      "");
  // The shipped sizes (N = 1000) stay well inside.
  EXPECT_LT(DenseSolverBytes(1000), static_cast<double>(kMaxDenseBytes) / 10);
}

TEST_F(ScenarioLimitsTest, ScenarioFilesAreBoundedRegularFiles) {
  EXPECT_THAT(ErrorOf("/dev/zero"), HasSubstr("expected a regular file"));
  const fs::path fifo = root_ / "fifo.yaml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THAT(ErrorOf(fifo.string()), HasSubstr("got a FIFO"));
  const fs::path big = root_ / "big.yaml";
  std::ofstream(big).close();
  fs::resize_file(big, kMaxScenarioFileBytes + 1);
  EXPECT_THAT(ErrorOf(big.string()), HasSubstr("expected at most 16777216"));
}

TEST_F(ScenarioLimitsTest, AModelPathThatIsNoRegularFileSaysWhatItIs) {
  fs::create_directory(root_ / "models.d");
  const std::string directory =
      ErrorOf(path_, {"plant.model_file=" + (root_ / "models.d").string()});
  EXPECT_THAT(directory,
              HasSubstr("expected a regular file (an MJCF model), got a "
                        "directory"))
      << directory;
  const fs::path fifo = root_ / "model.fifo";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THAT(ErrorOf(path_, {"plant.model_file=" + fifo.string()}),
              HasSubstr("got a special file"));
  EXPECT_THAT(
      ErrorOf(path_, {"plant.model_file=" + (root_ / "no.xml").string()}),
      HasSubstr("model file not found"));
}

}  // namespace
}  // namespace hbird
