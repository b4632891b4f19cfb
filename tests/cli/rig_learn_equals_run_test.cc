// `hbird learn`, one call per trial with hbird's simulated stand standing
// in for the rig (`hbird replay`), hands out exactly the inputs `hbird run`
// flies, to the bit, for every law in the registry (so laws added later are
// covered without a change here) and for a plugin law that keeps state of
// its own. Settings that make the gain vary by trial (norm-optimal's
// q_growth, gradient-optimal's first_trials) are set wherever a law has
// them: a law rebuilt at each call without its history would restart them.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "hbird/base/exit_code.h"
#include "hbird/cli/rig_commands.h"
#include "hbird/laws/plugin_loader.h"
#include "hbird/rig/learning_state.h"
#include "hbird/rig/rig_files.h"
#include "hbird/scenario/scenario_file.h"
#include "hbird/trial/campaign.h"
#include "hbird/trial/campaign_setup.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

constexpr int kTrials = 4;
constexpr double kSamplePeriodS = 0.01;

// Values that make a law's gain change from trial to trial, by setting
// name, for any law that has the setting; and input limits tight enough to
// bind (the constrained law's, which campaigns do not give it yet).
const std::map<std::string, std::string>& VaryingSettings() {
  static const std::map<std::string, std::string> settings = {
      {"q_growth", "3"},
      {"q_growth_trials", "2"},
      {"first_beta_relative", "0.05"},
      {"first_trials", "2"},
      {"limit_nm", "0.002"}};
  return settings;
}

std::string SettingsYaml(const LawInfo& info) {
  std::string yaml;
  for (const SettingSpec& spec : info.settings) {
    const auto it = VaryingSettings().find(spec.key);
    if (it == VaryingSettings().end()) continue;
    yaml +=
        fmt::format("{}{}: {}", yaml.empty() ? "" : ", ", spec.key, it->second);
  }
  return yaml;
}

class LearnEqualsRunTest : public ::testing::Test {
 protected:
  std::string Path(const std::string& name) const {
    return (dir_.path() / name).string();
  }
  std::string WriteScenario(const std::string& law, const std::string& settings,
                            const std::string& extra = "") {
    const std::string path = Path(law + ".yaml");
    std::ofstream(path)
        << "name: rig\ntrials: " << kTrials << "\n"
        << "plant: {model_file: '" << testing::ShippedModelPath() << "'}\n"
        << "timing: {trial_length_s: 1.5}\n"
        << "reference:\n"
           "  roll: {type: sine, amplitude_rad: 0.05, start_s: 0.2, "
           "period_s: 1.0}\n"
           "  pitch: {type: step, amplitude_rad: 0.03, start_s: 0.3, "
           "taper_s: 0.4}\n"
           "feedback: {enabled: true, kp_nm_per_rad: [0.2, 0.2, 0.2], "
           "kd_nms_per_rad: [0.065, 0.065, 0.085]}\n"
           "controller_model: {source: analytic}\n"
        << "law: {name: " << law << ", settings: {" << settings << "}}\n"
        << extra;
    return path;
  }

  // The torque rows run flies in each trial.
  std::vector<Eigen::MatrixXd> RunInputs(const std::string& scenario,
                                         LawRegistry& registry) {
    std::vector<Eigen::MatrixXd> inputs;
    const CampaignResult result =
        RunCampaign(LoadScenarioFile(scenario, registry), registry,
                    [&](const TrialRecord& record, const TrialMetrics&) {
                      inputs.push_back(record.requested_torque_nm);
                    });
    // A law whose defaults do not suit this stand may diverge: the trials
    // flown up to and including the diverged one are still compared.
    if (result.diverged) inputs.resize(result.trials.size());
    return inputs;
  }

  // The torque rows of the input files K learn calls write.
  std::vector<Eigen::MatrixXd> LearnInputs(const std::string& scenario,
                                           LawRegistry& registry,
                                           const std::string& input_from,
                                           int rows, int trials) {
    std::vector<Eigen::MatrixXd> inputs;
    const std::string state = Path(fmt::format("{}.state.json", ++campaign_));
    for (int k = 1; k <= trials; ++k) {
      const std::string input = Path(fmt::format("{}.in{}.csv", campaign_, k));
      const std::string log =
          k == 1 ? "" : Path(fmt::format("{}.log{}.csv", campaign_, k - 1));
      LearnOptions learn{scenario, {}, state, log, input, input_from};
      std::ostringstream out, err;
      EXPECT_EQ(LearnCommand(learn, registry, out, err), kExitOk) << err.str();
      inputs.push_back(ReadRigInput(input, kSamplePeriodS, rows));
      if (k == trials) break;  // its log is not needed
      ReplayOptions replay{
          scenario, {}, input, Path(fmt::format("{}.log{}.csv", campaign_, k)),
          "",       k};
      EXPECT_EQ(ReplayCommand(replay, registry, out, err), kExitOk)
          << err.str();
    }
    return inputs;
  }

  void ExpectLearnEqualsRun(const std::string& law, LawRegistry& registry,
                            const std::string& settings,
                            const std::string& input_from = "commanded",
                            const std::string& extra = "") {
    SCOPED_TRACE(law + " {" + settings + "} --input-from " + input_from);
    const std::string scenario = WriteScenario(law, settings, extra);
    const std::vector<Eigen::MatrixXd> run = RunInputs(scenario, registry);
    // Trial 3 is the first whose input a restarted trial count changes.
    ASSERT_GE(run.size(), 3u);
    const int trials = static_cast<int>(run.size());
    const std::vector<Eigen::MatrixXd> learnt =
        LearnInputs(scenario, registry, input_from, run[0].rows(), trials);
    ASSERT_EQ(learnt.size(), run.size());
    for (int k = 0; k < trials; ++k) {
      // Exact: the files carry every double in its shortest exact form.
      EXPECT_TRUE(learnt[k] == run[k])
          << "trial " << k + 1 << ": largest difference "
          << (learnt[k] - run[k]).cwiseAbs().maxCoeff() << " N m";
    }
    // And the campaign learnt something (the inputs are not all zero).
    EXPECT_GT(run.back().norm(), 0.0);
  }

  testing::TemporaryDirectory dir_;
  int campaign_ = 0;
};

TEST_F(LearnEqualsRunTest, EveryLawInTheRegistry) {
  LawRegistry registry = LawRegistry::Builtin();
  ASSERT_GE(registry.laws().size(), 6u);
  for (const LawInfo& info : registry.laws()) {
    ExpectLearnEqualsRun(info.name, registry, SettingsYaml(info));
  }
}

// `tracking:` reaches the law the same way through the rig: the state keeps
// the unweighted error, learn and its replay weight it as the campaign does.
TEST_F(LearnEqualsRunTest, PointToPointLearningThroughTheRig) {
  LawRegistry registry = LawRegistry::Builtin();
  const std::string tracking =
      "tracking:\n"
      "  roll: {points: [{t_s: 0.5, target_rad: 0.03}, {t_s: 1.2}]}\n"
      "  pitch: {windows: [{from_s: 0.6, to_s: 0.9, weight: 2}]}\n";
  for (const auto& [law, settings] :
       std::vector<std::pair<std::string, std::string>>{
           {"norm-optimal", "solver: riccati, q_growth: 3"},
           {"norm-optimal", "solver: dense"},
           {"gradient-optimal", "first_trials: 2"},
           {"gradient", ""}}) {
    ExpectLearnEqualsRun(law, registry, settings, "commanded", tracking);
  }
}

TEST_F(LearnEqualsRunTest, APluginLawWithAStateOfItsOwn) {
  LawRegistry registry = LawRegistry::Builtin();
  LoadLawPlugin(HBIRD_TEST_TRIAL_COUNTER_PLUGIN, registry);
  ExpectLearnEqualsRun("test-counting", registry, "");
}

// The test above could fail: a law rebuilt at each call and updated once
// (what learn did before it replayed the history) gives another input for
// trial 4, for the laws whose gain varies.
TEST_F(LearnEqualsRunTest, ALawRebuiltWithoutItsHistoryWouldDiffer) {
  LawRegistry registry = LawRegistry::Builtin();
  LoadLawPlugin(HBIRD_TEST_TRIAL_COUNTER_PLUGIN, registry);
  for (const auto& [law, settings] :
       std::vector<std::pair<std::string, std::string>>{
           {"norm-optimal", "q_growth: 3"},
           {"gradient-optimal", "first_beta_relative: 0.05, first_trials: 2"},
           {"test-counting", ""}}) {
    SCOPED_TRACE(law);
    const std::string path = WriteScenario(law, settings);
    const Scenario scenario = LoadScenarioFile(path, registry);
    const CampaignSetup setup = PrepareCampaign(scenario);
    std::vector<Eigen::VectorXd> errors;
    std::vector<Eigen::MatrixXd> inputs;
    RunCampaign(scenario, registry,
                [&](const TrialRecord& record, const TrialMetrics&) {
                  inputs.push_back(record.requested_torque_nm);
                  errors.push_back(setup.lifted_reference -
                                   setup.Lift(record.output_rad));
                });
    ASSERT_EQ(inputs.size(), static_cast<std::size_t>(kTrials));
    Eigen::VectorXd u3(3 * setup.num_samples);
    for (int n = 0; n < setup.num_samples; ++n) {
      u3.segment<3>(3 * n) = inputs[2].row(n).transpose();
    }
    const auto fresh =
        registry.Create(scenario.law.name, scenario.law.settings, 3);
    fresh->Reset(*setup.lifted);
    const Eigen::MatrixXd naive = TorqueRows(fresh->Update(u3, errors[2]),
                                             setup.num_samples, setup.rows, 0);
    EXPECT_GT((naive - inputs[3]).cwiseAbs().maxCoeff(), 1e-9);
  }
}

}  // namespace
}  // namespace hbird
