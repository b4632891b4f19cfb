// hbird fit: it recovers the parameters a curve was made with (the curve
// simulated by hbird itself, so the true values are known), says "not
// identifiable" for a parameter that has no effect, and refuses bad fit
// files with one line naming the key.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hbird/fit/fit_objective.h"
#include "hbird/fit/fit_runner.h"
#include "hbird/fit/fit_spec.h"
#include "hbird/fit/fit_target.h"
#include "hbird/scenario/scenario_file.h"
#include "hbird/trial/campaign.h"
#include "tests/support/file_text.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

namespace fs = std::filesystem;

constexpr double kTrueR = 0.5;       // 1 / (N m)^2
constexpr double kTrueGrowth = 1.6;  // Q_{k+1} / Q_k

// 6 trials of 2 s at 20 ms (N = 100 per channel), PD loop, NO-ILC with a
// growing weight: each campaign takes a few tens of milliseconds.
std::string BaseScenario() {
  return testing::TinyCampaignYaml("tiny_fit", 6) +
         "law: {name: norm-optimal, settings: {q: 1.0, r: 1.0, solver: 1, "
         "q_growth: 1.0}}\n";
}

class FitTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // The measured curve: hbird itself with the true values.
    const Scenario truth = ParseScenario(
        BaseScenario(), (dir_ / "truth.yaml").string(), testing::BuiltinLaws(),
        {"law.settings.r=" + std::to_string(kTrueR),
         "law.settings.q_growth=" + std::to_string(kTrueGrowth)});
    const CampaignResult result = RunCampaign(truth, testing::BuiltinLaws());
    ASSERT_EQ(result.trials.size(), 6u);
    std::ofstream csv(dir_ / "measured.csv");
    csv << "# hbird's own curve, r = 0.5, q_growth = 1.6\n"
        << "trial,error_2norm_roll,error_2norm_pitch\n";
    for (const TrialMetrics& m : result.trials) {
      csv.precision(17);
      csv << m.trial << "," << m.error_2norm[0] << "," << m.error_2norm[1]
          << "\n";
    }
  }

  std::string WriteFitFile(const std::string& fit_section) {
    const std::string file = (dir_ / "fit.yaml").string();
    std::ofstream(file) << BaseScenario() << fit_section;
    return file;
  }

  testing::TemporaryDirectory temp_dir_{"hbird_fit_"};
  const fs::path dir_ = temp_dir_.path();
};

TEST_F(FitTest, RecoversKnownParametersAndFlagsOneWithoutEffect) {
  // aerodynamics.drag_area_m2 acts only through wind, and there is none.
  const std::string file = WriteFitFile(R"(fit:
  parameters:
    law.settings.r: {range: [0.05, 5], log: true}
    law.settings.q_growth: {range: [1, 3]}
    aerodynamics.drag_area_m2: {range: [0.005, 0.05], log: true}
  target: {csv: measured.csv, channel: pitch}
  optimiser: {algorithm: bobyqa, max_evaluations: 80, seed: 1}
)");
  const FitSpec spec = LoadFitSpec(file, {}, testing::BuiltinLaws());
  ASSERT_EQ(spec.target.trials.size(), 6u);
  std::ostringstream err;
  const FitResult result = RunFit(spec, testing::BuiltinLaws(), err, true);
  ASSERT_EQ(result.parameters.size(), 3u);
  EXPECT_NEAR(result.parameters[0].value, kTrueR, 0.05 * kTrueR);
  EXPECT_NEAR(result.parameters[1].value, kTrueGrowth, 0.05 * kTrueGrowth);
  EXPECT_TRUE(result.parameters[0].identifiable);
  EXPECT_TRUE(result.parameters[1].identifiable);
  EXPECT_FALSE(result.parameters[2].identifiable);
  EXPECT_EQ(result.parameters[2].objective_spread, 0.0);
  EXPECT_LE(result.evaluations, 80);
  EXPECT_LT(result.best.objective, 1e-4);
  const std::string summary = FitSummaryText(spec, result);
  EXPECT_THAT(summary, HasSubstr("aerodynamics.drag_area_m2"));
  EXPECT_THAT(summary, HasSubstr("not identifiable"));

  // The fitted scenario runs again and gives the fitted curve.
  WriteFitResults(spec, result, (dir_ / "out").string());
  const Scenario again = LoadScenarioFile(
      (dir_ / "out" / "fitted.yaml").string(), testing::BuiltinLaws());
  const CurveFit rerun =
      SimulateAndCompare(again, testing::BuiltinLaws(), spec.target);
  EXPECT_NEAR(rerun.objective, result.best.objective, 1e-12);
}

TEST(FitObjectiveTest, IsTheSumOfSquaredLogRatioResiduals) {
  const FitTarget target{"hand", "pitch", {1, 3, 6}, {2.0, 1.0, 0.5}};
  // Simulated ratios 0.5 * e and 0.25 / e: residuals +1 and -1.
  const CurveFit fit = CompareCurves(
      target, {4.0, 4.0 * 0.5 * std::exp(1.0), 4.0 * 0.25 * std::exp(-1.0)});
  ASSERT_EQ(fit.residuals.size(), 2u);
  EXPECT_NEAR(fit.residuals[0].log_residual, 1.0, 1e-12);
  EXPECT_NEAR(fit.residuals[1].log_residual, -1.0, 1e-12);
  EXPECT_NEAR(fit.objective, 2.0, 1e-12);
  // A missing trial (diverged campaign) costs the bounded penalty.
  const CurveFit failed = CompareCurves(target, {4.0, std::nan("")});
  EXPECT_NEAR(failed.objective, 2 * kFailedLogResidual * kFailedLogResidual,
              1e-9);
}

TEST(FitTargetTest, PaperTableFourIsBuiltIn) {
  const auto target = PaperTarget("table4-noilc", "pitch");
  ASSERT_TRUE(target.has_value());
  EXPECT_EQ(target->trials, (std::vector<int>{1, 3, 7, 10}));
  EXPECT_DOUBLE_EQ(target->error_2norm_rad[3], 0.434);
  // Its second column, printed e_psi, is read as roll (faithful.md).
  EXPECT_DOUBLE_EQ(PaperTarget("table4-noilc", "roll")->error_2norm_rad[0],
                   3.214);
  EXPECT_FALSE(PaperTarget("table4-noilc", "yaw").has_value());  // not given
  EXPECT_FALSE(PaperTarget("table5-noilc", "pitch").has_value());
}

// Each bad input: one line naming the file, the key and what was expected.
TEST_F(FitTest, BadFitInputGetsOneLineNamingTheKey) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"fit:\n  parameters: {law.settings.r: {range: [5, 1]}}\n  target: "
       "{table: table3-noilc}\n",
       "fit.parameters.law.settings.r.range: expected low < high"},
      {"fit:\n  parameters: {law.settings.r: {range: [0, 1], log: true}}\n  "
       "target: {table: table3-noilc}\n",
       "expected low > 0 for a log range"},
      {"fit:\n  parameters: {law.settings.r: {range: [0.1, 1]}}\n  target: "
       "{table: table9}\n",
       "fit.target.table: expected one of table3-gilc"},
      {"fit:\n  parameters: {law.settings.r: {range: [0.1, 1]}}\n  target: "
       "{table: table3-noilc}\n",
       "the target reaches trial 16 but the scenario runs 6 trials"},
      {"fit:\n  parameters: {no.such_key: {range: [0.1, 1]}}\n  target: "
       "{csv: measured.csv}\n",
       "fit.parameters.no.such_key: no.such_key=0.1 gives a bad scenario"},
      {"fit:\n  parameters: {law.settings.r: {range: [0.1, 1]}}\n  target: "
       "{csv: measured.csv, channel: yaw}\n",
       "expected a column named error_2norm_yaw"},
      {"fit:\n  parameters: {law.settings.r: {range: [0.1, 1]}}\n  target: "
       "{csv: measured.csv}\n  optimiser: {algorithm: annealing}\n",
       "fit.optimiser.algorithm: expected bobyqa, cobyla, neldermead or sbplx"},
      {"fit:\n  parameters: {law.settings.r: {range: [0.1, 1]}}\n  target: "
       "{csv: measured.csv}\n  optimiser: {max_evaluations: 0}\n",
       "fit.optimiser.max_evaluations: expected an integer in [1, 100000]"},
  };
  for (const auto& [section, expected] : cases) {
    const std::string file = WriteFitFile(section);
    try {
      LoadFitSpec(file, {}, testing::BuiltinLaws());
      ADD_FAILURE() << "accepted:\n" << section;
    } catch (const ScenarioError& error) {
      const std::string message = error.what();
      EXPECT_THAT(message, HasSubstr(expected)) << message;
      EXPECT_THAT(message, Not(HasSubstr("\n"))) << message;
      EXPECT_EQ(message.rfind(file, 0), 0u) << message;  // names the file
    }
  }
}

}  // namespace
}  // namespace hbird
