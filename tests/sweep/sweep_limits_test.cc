// What a sweep hands and records beyond the plain campaign: a law that
// honours input limits is given the torque authority in the prediction as
// in the campaign (so a constrained sweep runs), and with `tracking:` the
// whole-trial error is recorded beside the weighted one.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "hbird/sweep/sweep_runner.h"
#include "tests/support/file_text.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

class SweepLimitsTest : public ::testing::Test {
 protected:
  // One case of 3 trials of 2 s at 20 ms, `extra` appended to the scenario.
  nlohmann::json RunOneCase(const std::string& extra) {
    const std::string file = (dir_ / "limits.yaml").string();
    std::ofstream(file) << testing::TinyCampaignYaml("limits", 3) << extra
                        << "sweep:\n  grid:\n    perturbation.mass_scale: "
                           "[1.0]\n";
    SweepOptions options;
    options.file = file;
    options.output_directory = (dir_ / "out").string();
    options.quiet = true;
    std::ostringstream err;
    RunSweep(options, testing::BuiltinLaws(), err);
    csv_ = testing::FileText(dir_ / "out" / "sweep.csv");
    return nlohmann::json::parse(
        testing::FileText(dir_ / "out" / "sweep.json"))["cases"][0];
  }

  testing::TemporaryDirectory temp_dir_{"hbird_sweep_limits_"};
  const fs::path dir_ = temp_dir_.path();
  std::string csv_;
};

TEST_F(SweepLimitsTest, ConstrainedLawSweepRunsWithTheTorqueAuthority) {
  const nlohmann::json c =
      RunOneCase("law: {name: constrained-norm-optimal}\n");
  // Before: "no finite input limits" from the prediction's law, every case.
  EXPECT_EQ(c["error"], "") << c["error"];
  ASSERT_TRUE(c.contains("measured"));
  EXPECT_FALSE(c["measured"]["diverged"].get<bool>());
  // Not a fixed linear map: not predicted, and said so.
  EXPECT_TRUE(c["predicted"].contains("skipped")) << c["predicted"].dump();
  // Without tracking there is no separate whole-trial column.
  EXPECT_THAT(csv_, ::testing::Not(HasSubstr("full_final_ratio")));
  EXPECT_FALSE(c.contains("full_error_2norm"));
}

TEST_F(SweepLimitsTest,
       TrackingSweepRecordsTheWholeTrialErrorBesideTheWeighted) {
  const nlohmann::json c = RunOneCase(
      "law: {name: norm-optimal, settings: {r: 1.0e-4}}\n"
      "tracking:\n  roll: {points: [{t_s: 0.6}, {t_s: 1.4}]}\n"
      "  pitch: {points: [{t_s: 0.6}, {t_s: 1.4}]}\n"
      "  yaw: {points: [{t_s: 0.6}, {t_s: 1.4}]}\n");
  ASSERT_EQ(c["error"], "") << c["error"];
  ASSERT_TRUE(c.contains("full_error_2norm"));
  ASSERT_EQ(c["full_error_2norm"].size(), c["error_2norm"].size());
  for (std::size_t k = 0; k < c["error_2norm"].size(); ++k) {
    // Two instants of 100 samples: the whole-trial norm is the larger.
    EXPECT_GT(c["full_error_2norm"][k].get<double>(),
              c["error_2norm"][k].get<double>())
        << "trial " << k + 1;
  }
  const double full_ratio = c["full_error_2norm"].back().get<double>() /
                            c["full_error_2norm"].front().get<double>();
  EXPECT_DOUBLE_EQ(c["measured"]["full_final_ratio"].get<double>(), full_ratio);
  // The weighted error learns to the points; the two ratios differ.
  EXPECT_LT(c["measured"]["final_ratio"].get<double>(), 0.5 * full_ratio);
  std::istringstream lines(csv_);
  std::string header, row;
  std::getline(lines, header);
  EXPECT_THAT(header, HasSubstr(",final_ratio,full_final_ratio,rate,"));
}

}  // namespace
}  // namespace hbird
