// The leave-one-out gate on the paper-faithful Table 3 NO-ILC fit: R fitted
// on trials 1 / 3 / 6 of the paper's table (the shipped fit file, one start,
// a short budget) must predict trial 16 within 20%, and land near the R the
// shipped scenario carries. Table 3 G-ILC's leave-one-out fails (+37%), a
// finding docs/explanation/faithful.md states; it is not re-run here (each
// campaign is 16 trials of 10 s).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "hbird/fit/fit_runner.h"
#include "hbird/fit/fit_spec.h"
#include "hbird/scenario/scenario_file.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

TEST(FaithfulLeaveOneOutTest,
     TableThreeNoIlcFittedOnTrialsOneToSixPredictsSixteen) {
  FitSpec spec = LoadFitSpec(
      testing::ShippedScenarioPath("fit_table3_noilc"),
      {"fit.optimiser.starts=1", "fit.optimiser.max_evaluations=10"},
      testing::BuiltinLaws());
  HoldOutTrials(spec, {16});
  std::ostringstream err;
  const FitResult result = RunFit(spec, testing::BuiltinLaws(), err, true, 2);
  ASSERT_TRUE(result.best.failure.empty()) << result.best.failure;
  const TrialResidual& held = result.best.residuals.back();
  ASSERT_EQ(held.trial, 16);
  ASSERT_TRUE(held.held_out);
  EXPECT_LT(std::abs(held.simulated_ratio / held.measured_ratio - 1.0), 0.20)
      << "trial 16 predicted " << held.simulated_ratio << ", paper "
      << held.measured_ratio;
  EXPECT_TRUE(result.parameters[0].at_bound.empty());
  // The shipped scenario's R, fitted on all three ratios.
  const Scenario shipped =
      LoadScenarioFile(testing::ShippedScenarioPath("paper_table3_noilc"),
                       testing::BuiltinLaws());
  const double shipped_r = shipped.law.settings.at("r").at(0);
  EXPECT_NEAR(result.parameters[0].value / shipped_r, 1.0, 0.10);
}

}  // namespace
}  // namespace hbird
