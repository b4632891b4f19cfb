// What `hbird fit` reports about what the data cannot determine, on curves
// hbird made itself with known parameters: a pair that trades off exactly
// (norm-optimal ILC depends on q / r only), a well-posed pair recovered
// from every start, held-out trials predicted, a value pinned at its range
// end flagged, under-determined fits refused, bootstrap intervals that
// contain the truth, and the same result for any number of workers.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hbird/fit/fit_runner.h"
#include "hbird/fit/fit_spec.h"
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

constexpr double kMadeWithR = 0.5;       // 1 / (N m)^2
constexpr double kMadeWithGrowth = 1.6;  // Q_{k+1} / Q_k

// 6 trials of 2 s at 20 ms (N = 100 per channel): tens of ms a campaign.
std::string ValidationBaseScenario() {
  std::ostringstream text;
  text << "name: fit_validation\ntrials: 6\nplant: {model_file: "
       << testing::ShippedModelPath() << "}\n"
       << R"(timing: {sample_period_s: 0.02, trial_length_s: 2.0}
reference:
  roll: {type: sine, amplitude_rad: 0.05, start_s: 0.2, period_s: 1.6}
  pitch: {type: sine, amplitude_rad: 0.05, start_s: 0.2, period_s: 1.6}
feedback: {enabled: true, kp_nm_per_rad: [0.2, 0.2, 0.2], kd_nms_per_rad: [0.065, 0.065, 0.085]}
controller_model: {source: analytic}
law: {name: norm-optimal, settings: {q: 1.0, r: 1.0, solver: 1, q_growth: 1.0}}
)";
  return text.str();
}

class FitValidationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const Scenario truth = ParseScenario(
        ValidationBaseScenario(), (dir_ / "truth.yaml").string(),
        testing::BuiltinLaws(),
        {"law.settings.r=" + std::to_string(kMadeWithR),
         "law.settings.q_growth=" + std::to_string(kMadeWithGrowth)});
    const CampaignResult result = RunCampaign(truth, testing::BuiltinLaws());
    ASSERT_EQ(result.trials.size(), 6u);
    std::ofstream csv(dir_ / "made.csv");
    csv << "trial,error_2norm_pitch_rad\n";  // as trials.csv names it
    csv.precision(17);
    for (const TrialMetrics& m : result.trials) {
      csv << m.trial << "," << m.error_2norm[1] << "\n";
      made_pitch_.push_back(m.error_2norm[1]);
    }
  }

  FitSpec Load(const std::string& fit_section) {
    const std::string file = (dir_ / "fit.yaml").string();
    std::ofstream(file) << ValidationBaseScenario() << fit_section;
    return LoadFitSpec(file, {}, testing::BuiltinLaws());
  }

  FitResult Fit(const FitSpec& spec, int workers = 1) {
    std::ostringstream err;
    return RunFit(spec, testing::BuiltinLaws(), err, true, workers);
  }

  testing::TemporaryDirectory temp_dir_{"hbird_fit_validation_"};
  const fs::path dir_ = temp_dir_.path();
  std::vector<double> made_pitch_;
};

TEST_F(FitValidationTest, ParametersThatTradeOffAreNotJointlyIdentifiable) {
  // The law's update depends on q / r only: q and r together are free.
  const FitSpec spec = Load(R"(fit:
  parameters:
    law.settings.q: {range: [0.1, 10], log: true}
    law.settings.r: {range: [0.05, 5], log: true}
  target: {csv: made.csv, channel: pitch}
  optimiser: {algorithm: bobyqa, max_evaluations: 30, seed: 1}
)");
  const FitResult result = Fit(spec);
  // Alone, each moves the objective over its range (the old check passes
  // both) ...
  EXPECT_TRUE(result.parameters[0].identifiable);
  EXPECT_TRUE(result.parameters[1].identifiable);
  // ... but jointly one direction is flat: ln q + ln r, i.e. q * r.
  ASSERT_EQ(result.joint.undetermined.size(), 1u);
  const ParameterCombination& flat = result.joint.undetermined[0];
  EXPECT_NEAR(flat.exponents[0], 1.0, 0.02);
  EXPECT_NEAR(flat.exponents[1], 1.0, 0.02);
  EXPECT_GT(result.joint.condition_number, 1e4);
  EXPECT_GT(result.joint.singular_values[0], 0.1);  // q / r is determined
  const std::string summary = FitSummaryText(spec, result);
  EXPECT_THAT(summary, HasSubstr("NOT DETERMINED jointly: ln(law.settings.q)^1 "
                                 "* ln(law.settings.r)^1"));
}

TEST_F(FitValidationTest,
       WellPosedPairRecoveredFromEveryStartAndPredictsHeldOutTrial) {
  const FitSpec spec = Load(R"(fit:
  parameters:
    law.settings.r: {range: [0.05, 5], log: true, start: 2.0}
    law.settings.q_growth: {range: [1, 3], start: 1.2}
  target: {csv: made.csv, channel: pitch, holdout_trials: [6]}
  optimiser: {algorithm: bobyqa, max_evaluations: 40, seed: 3, starts: 3}
)");
  ASSERT_EQ(spec.target.FittedRatios(), 4);
  const FitResult result = Fit(spec);
  ASSERT_EQ(result.starts.size(), 3u);
  for (std::size_t s = 0; s < result.starts.size(); ++s) {
    EXPECT_NEAR(result.starts[s].values[0], kMadeWithR, 0.05 * kMadeWithR)
        << "start " << s + 1;
    EXPECT_NEAR(result.starts[s].values[1], kMadeWithGrowth,
                0.05 * kMadeWithGrowth)
        << "start " << s + 1;
  }
  EXPECT_TRUE(result.starts_agree);
  EXPECT_TRUE(result.joint.undetermined.empty());
  EXPECT_TRUE(result.parameters[0].at_bound.empty());
  // Trial 6 was not fitted: its ratio is predicted, and matches the curve.
  const TrialResidual& held = result.best.residuals.back();
  EXPECT_EQ(held.trial, 6);
  EXPECT_TRUE(held.held_out);
  EXPECT_NEAR(held.measured_ratio, made_pitch_[5] / made_pitch_[0], 1e-12);
  EXPECT_LT(std::abs(held.log_residual), 0.05);
  double fitted_sum = 0.0;
  for (const TrialResidual& r : result.best.residuals) {
    if (!r.held_out) fitted_sum += r.log_residual * r.log_residual;
  }
  EXPECT_DOUBLE_EQ(result.best.objective, fitted_sum);
}

TEST_F(FitValidationTest, ValueAtItsRangeEndIsFlagged) {
  // The curve was made with r = 0.5; the range stops at 0.8.
  const FitSpec spec = Load(R"(fit:
  parameters:
    law.settings.r: {range: [0.8, 5], log: true}
  target: {csv: made.csv, channel: pitch}
  optimiser: {algorithm: cobyla, max_evaluations: 25, seed: 1}
)");
  const FitResult result = Fit(spec);
  EXPECT_EQ(result.parameters[0].at_bound, "low");
  EXPECT_THAT(FitSummaryText(spec, result),
              HasSubstr("AT THE LOW END OF ITS RANGE"));
}

TEST_F(FitValidationTest, UnderdeterminedFitIsRefusedUnlessAsked) {
  const std::string section = R"(fit:
  parameters:
    law.settings.r: {range: [0.05, 5], log: true}
    law.settings.q_growth: {range: [1, 3]}
  target: {csv: made.csv, channel: pitch, trials: [1, 3, 6]}
)";
  FitSpec spec = Load(section);
  try {
    CheckFitIsPosed(spec);
    ADD_FAILURE() << "2 parameters for 2 ratios accepted";
  } catch (const ScenarioError& error) {
    const std::string message = error.what();
    EXPECT_THAT(message,
                HasSubstr("fit.parameters: 2 parameters for 2 fitted ratios"))
        << message;
    EXPECT_THAT(message, HasSubstr("--allow-underdetermined"));
    EXPECT_THAT(message, Not(HasSubstr(std::string(1, '\n'))));
  }
  EXPECT_THROW(Fit(spec), ScenarioError);  // RunFit checks too
  spec.allow_underdetermined = true;
  EXPECT_NO_THROW(CheckFitIsPosed(spec));
  EXPECT_NO_THROW(
      CheckFitIsPosed(Load(section + "  allow_underdetermined: true\n")));
  // Holding trial 3 out leaves 1 ratio for 2 parameters.
  FitSpec held = Load(section);
  HoldOutTrials(held, {3});
  EXPECT_EQ(held.target.FittedRatios(), 1);
  EXPECT_THROW(HoldOutTrials(held, {1}), ScenarioError);  // the reference
  EXPECT_THROW(HoldOutTrials(held, {4}), ScenarioError);  // not a target trial
}

TEST_F(FitValidationTest,
       BootstrapIntervalsContainTheTruthAndAnyWorkerCountGivesTheSameFit) {
  const FitSpec spec = Load(R"(fit:
  parameters:
    law.settings.r: {range: [0.05, 5], log: true}
    law.settings.q_growth: {range: [1, 3]}
  target: {csv: made.csv, channel: pitch, relative_uncertainty: 0.01}
  optimiser: {algorithm: bobyqa, max_evaluations: 25, seed: 5, starts: 2}
  bootstrap: {replicas: 5, max_evaluations: 12}
)");
  const FitResult one = Fit(spec, 1);
  const FitResult two = Fit(spec, 2);
  for (std::size_t i = 0; i < one.parameters.size(); ++i) {
    const FittedParameter& p = one.parameters[i];
    const double truth = i == 0 ? kMadeWithR : kMadeWithGrowth;
    EXPECT_LE(p.linear_low, truth) << p.key;
    EXPECT_GE(p.linear_high, truth) << p.key;
    EXPECT_LE(p.bootstrap_low, truth * 1.01) << p.key;
    EXPECT_GE(p.bootstrap_high, truth * 0.99) << p.key;
    // A 1% target uncertainty is a narrow interval for a well-posed pair.
    EXPECT_LT(p.linear_high / p.linear_low, 1.5) << p.key;
    EXPECT_EQ(p.value, two.parameters[i].value) << p.key;
    EXPECT_EQ(p.bootstrap_low, two.parameters[i].bootstrap_low) << p.key;
    EXPECT_EQ(p.bootstrap_high, two.parameters[i].bootstrap_high) << p.key;
    EXPECT_EQ(p.linear_low, two.parameters[i].linear_low) << p.key;
  }
  EXPECT_EQ(one.best.objective, two.best.objective);
  EXPECT_EQ(one.evaluations, two.evaluations);
  EXPECT_EQ(one.bootstrap_evaluations, two.bootstrap_evaluations);
  EXPECT_EQ(FitSummaryText(spec, one), FitSummaryText(spec, two));
  WriteFitResults(spec, one, (dir_ / "one").string());
  WriteFitResults(spec, two, (dir_ / "two").string());
  EXPECT_EQ(testing::FileText(dir_ / "one" / "fit.json"),
            testing::FileText(dir_ / "two" / "fit.json"));
}

}  // namespace
}  // namespace hbird
