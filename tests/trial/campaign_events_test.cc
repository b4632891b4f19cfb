// Events across trials (scenario_events.h): each changes exactly the trials
// it names, a run with events equals the same experiment assembled by hand,
// and learning after a change reaches the changed plant's own level.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "hbird/laws/law_registry.h"
#include "hbird/scenario/scenario_error.h"
#include "hbird/scenario/scenario_file.h"
#include "hbird/trial/campaign.h"
#include "hbird/trial/campaign_setup.h"
#include "hbird/trial/lift_rows.h"
#include "hbird/trial/trial_runner.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;

// A short PD-stabilised campaign: 2 s trials, roll and pitch sines.
std::string Base(const std::string& law, int trials,
                 const std::string& roll =
                     "{type: sine, amplitude_rad: 0.05, start_s: 0.2, "
                     "period_s: 1.6}") {
  return std::string("plant: {model_file: ") + HBIRD_SOURCE_DIR +
         "/models/hummingbird_stand.xml}\n"
         "trials: " +
         std::to_string(trials) +
         "\n"
         "timing: {trial_length_s: 2.0}\n"
         "reference:\n"
         "  roll: " +
         roll +
         "\n"
         "  pitch: {type: sine, amplitude_rad: 0.05, start_s: 0.2, "
         "period_s: 1.6}\n"
         "feedback: {enabled: true, kp_nm_per_rad: [0.2, 0.2, 0.2], "
         "kd_nms_per_rad: [0.065, 0.065, 0.085]}\n"
         "law: " +
         law + "\n";
}

// A law that never learns: every trial flies the same input.
class HoldLaw final : public LearningLaw {
 public:
  std::vector<std::string> Reset(const LiftedModel&) override { return {}; }
  Eigen::VectorXd Update(const Eigen::VectorXd& input,
                         const Eigen::VectorXd&) override {
    return input;
  }
};

// The built-in laws and `hold`.
LawRegistry& Laws() {
  static LawRegistry registry = [] {
    LawRegistry laws = LawRegistry::Builtin();
    LawInfo hold;
    hold.name = "hold";
    hold.summary = "u_{k+1} = u_k (tests)";
    hold.create = [](const LawConfig&) -> std::unique_ptr<LearningLaw> {
      return std::make_unique<HoldLaw>();
    };
    laws.Register(std::move(hold));
    return laws;
  }();
  return registry;
}

Scenario Parse(const std::string& text) {
  return ParseScenario(text, "/tmp/events_test.yaml", Laws());
}

std::string Failure(const std::string& text) {
  try {
    Parse(text);
  } catch (const ScenarioError& error) {
    return error.what();
  }
  return "(no error)";
}

constexpr const char* kNoLearning = "{name: hold}";
constexpr const char* kNormOptimal =
    "{name: norm-optimal, settings: {q: 1.0, r: 1.0e-4}}";
constexpr const char* kPayload =
    "{perturbation.inertia_scale: [1.4, 1.4, 1.2], "
    "perturbation.com_offset_m: [0.0, 0.0, -0.01]}";

TEST(CampaignEventsTest, APlantEventChangesExactlyTheTrialsItNames) {
  // No learning: every trial flies the same (zero) input against the gust,
  // so a trial differs from the plain run only if its plant does.
  const std::string gust =
      "disturbances: [{type: rectangular_gust, force_n: [0.0, 0.3, 0.0], "
      "application_point_m: [0.0, 0.0, 0.1], start_s: 0.5, duration_s: "
      "0.5}]\n";
  const std::string base = Base(kNoLearning, 6) + gust;
  const CampaignResult plain = RunCampaign(Parse(base), Laws());
  const CampaignResult heavy = RunCampaign(
      Parse(base + "perturbation: {inertia_scale: [1.4, 1.4, 1.2]}\n"), Laws());
  const CampaignResult events = RunCampaign(
      Parse(base + "events:\n  - {name: heavy, from_trial: 3, to_trial: 4, "
                   "set: {perturbation.inertia_scale: [1.4, 1.4, 1.2]}}\n"),
      Laws());
  ASSERT_EQ(events.trials.size(), 6u);
  for (int k = 0; k < 6; ++k) {
    const bool covered = k == 2 || k == 3;
    const CampaignResult& expected = covered ? heavy : plain;
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(events.trials[k].error_2norm[c],
                expected.trials[k].error_2norm[c])
          << "trial " << k + 1 << " channel " << c;
    }
    EXPECT_EQ(events.trials[k].events, covered
                                           ? std::vector<std::string>{"heavy"}
                                           : std::vector<std::string>{});
  }
  EXPECT_NE(plain.trials[2].error_2norm[0], heavy.trials[2].error_2norm[0]);
}

// The same campaign flown by hand from the parts: the base plant for trials
// before `from`, the payload plant after, one law (reset on the payload
// plant's true model when the model follows), the error always lifted as
// the controller counts samples.
std::vector<double> HandMadePitchNorms(const Scenario& base,
                                       const Scenario& payload, int from,
                                       bool model_follows) {
  const LawRegistry& laws = Laws();
  const CampaignSetup before = PrepareCampaign(base);
  const CampaignSetup after = PrepareCampaign(payload, model_follows);
  std::unique_ptr<LearningLaw> law =
      laws.Create(base.law.name, base.law.settings, 3);
  law->Reset(*before.lifted);
  Eigen::VectorXd input = Eigen::VectorXd::Zero(3 * before.num_samples);
  std::vector<double> norms;
  for (int k = 1; k <= base.trials; ++k) {
    const CampaignSetup& flown = k < from ? before : after;
    const CampaignSetup& belief = model_follows ? flown : before;
    TrialRunner runner(flown.plant(), TrialSettingsOf(base, belief.rows));
    const TrialRecord record =
        runner.Run(k, TorqueRows(input, belief.num_samples, belief.rows, 0),
                   belief.reference);
    const Eigen::VectorXd error =
        belief.lifted_reference - belief.Lift(record.output_rad);
    double pitch = 0.0;
    for (int n = 0; n < belief.num_samples; ++n) {
      pitch += error(3 * n + 1) * error(3 * n + 1);
    }
    norms.push_back(std::sqrt(pitch));
    if (k + 1 == from && model_follows) law->Reset(*after.lifted);
    input = law->Update(input, error);
  }
  return norms;
}

void ExpectEventsRunEqualsHandMade(bool model_follows) {
  const std::string base = Base(kNormOptimal, 8);
  const std::string follows = model_follows ? ", model: follows" : "";
  const Scenario with_events = Parse(
      base + "events:\n  - {name: payload, from_trial: 5, set: " + kPayload +
      follows + "}\n");
  const Scenario payload =
      Parse(base +
            "perturbation: {inertia_scale: [1.4, 1.4, 1.2], com_offset_m: "
            "[0.0, 0.0, -0.01]}\n");
  const CampaignResult result = RunCampaign(with_events, Laws());
  const std::vector<double> by_hand =
      HandMadePitchNorms(Parse(base), payload, 5, model_follows);
  ASSERT_EQ(result.trials.size(), by_hand.size());
  for (std::size_t k = 0; k < by_hand.size(); ++k) {
    EXPECT_EQ(result.trials[k].error_2norm[1], by_hand[k]) << "trial " << k + 1;
  }
}

TEST(CampaignEventsTest, APayloadEventEqualsTheSameTrialsFlownByHand) {
  ExpectEventsRunEqualsHandMade(/*model_follows=*/false);
}

TEST(CampaignEventsTest, AModelThatFollowsIsRebuiltFromTheChangedPlant) {
  ExpectEventsRunEqualsHandMade(/*model_follows=*/true);
}

TEST(CampaignEventsTest, AResetEventEqualsAFreshCampaignOfTheNewScenario) {
  // A reference switch at trial 4 with the law reset: trials 1-3 are the
  // old campaign's, trials 4-7 a new campaign's trials 1-4, to the bit.
  const std::string step =
      "{type: smooth_step, amplitude_rad: 0.04, start_s: 0.3, rise_time_s: "
      "0.5}";
  const std::string base = Base(kNormOptimal, 7);
  const CampaignResult events =
      RunCampaign(Parse(base +
                        "events:\n  - {name: switch, from_trial: 4, reset_law: "
                        "true, set: {reference.roll: " +
                        step + "}}\n"),
                  Laws());
  const CampaignResult before =
      RunCampaign(Parse(Base(kNormOptimal, 3)), Laws());
  const CampaignResult after =
      RunCampaign(Parse(Base(kNormOptimal, 4, step)), Laws());
  ASSERT_EQ(events.trials.size(), 7u);
  for (int k = 0; k < 7; ++k) {
    const TrialMetrics& expected =
        k < 3 ? before.trials[k] : after.trials[k - 3];
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(events.trials[k].error_2norm[c], expected.error_2norm[c])
          << "trial " << k + 1 << " channel " << c;
    }
  }
}

TEST(CampaignEventsTest, WithoutResetTheLearntInputCarriesOver) {
  const std::string step =
      "{type: smooth_step, amplitude_rad: 0.04, start_s: 0.3, rise_time_s: "
      "0.5}";
  const std::string base = Base(kNormOptimal, 5);
  const CampaignResult carried =
      RunCampaign(Parse(base +
                        "events:\n  - {name: switch, from_trial: 4, set: "
                        "{reference.roll: " +
                        step + "}}\n"),
                  Laws());
  const CampaignResult fresh =
      RunCampaign(Parse(Base(kNormOptimal, 1, step)), Laws());
  // Pitch keeps its reference and its learnt input: its error stays a
  // small fraction of a first trial's (roll's new motion couples into it a
  // little).
  EXPECT_LT(carried.trials[3].error_2norm[1],
            0.2 * carried.trials[0].error_2norm[1]);
  // Roll starts from the old input, not from zero.
  EXPECT_NE(carried.trials[3].error_2norm[0], fresh.trials[0].error_2norm[0]);
}

TEST(CampaignEventsTest, RelearningAfterAPayloadReachesTheNewPlantsOwnLevel) {
  // Payload at trial 9 of 20; the controller keeps its model. By trial 20
  // the error is within 10% of the level a campaign on the payload plant
  // from trial 1 (same model, same length) settles at.
  const std::string base = Base(kNormOptimal, 20);
  const CampaignResult events = RunCampaign(
      Parse(base + "events:\n  - {name: payload, from_trial: 9, set: " +
            kPayload + "}\n"),
      Laws());
  const CampaignResult own = RunCampaign(
      Parse(Base(kNormOptimal, 20) +
            "perturbation: {inertia_scale: [1.4, 1.4, 1.2], com_offset_m: "
            "[0.0, 0.0, -0.01]}\n"),
      Laws());
  ASSERT_EQ(events.trials.size(), 20u);
  // The payload disturbs what was learnt: trial 9 is worse than trial 8.
  EXPECT_GT(events.trials[8].error_2norm[1], events.trials[7].error_2norm[1]);
  for (int c = 0; c < 2; ++c) {
    const double relearnt = events.trials.back().error_2norm[c];
    const double level = own.trials.back().error_2norm[c];
    EXPECT_NEAR(relearnt / level, 1.0, 0.1) << "channel " << c;
  }
}

TEST(CampaignEventsTest, BadEventsAreOneLineErrorsNamingTheEvent) {
  const std::string base = Base(kNormOptimal, 6);
  EXPECT_EQ(
      Failure(base + "events:\n  - {from_trial: 2, set: "
                     "{perturbation.mass_scale: -1}}\n"),
      "/tmp/events_test.yaml:10:27: events[0] 'event 1': set "
      "perturbation.mass_scale: expected a scale factor in [0.001, 1000], "
      "got -1");
  const std::string unknown =
      Failure(base +
              "events:\n  - {name: typo, from_trial: 2, set: "
              "{perturbation.mass_scal: 2}}\n");
  EXPECT_THAT(unknown, HasSubstr("events[0] 'typo'")) << unknown;
  EXPECT_THAT(unknown, HasSubstr("did you mean 'mass_scale'")) << unknown;
  EXPECT_THAT(
      Failure(base + "events:\n  - {from_trial: 2, set: {trials: 9}}\n"),
      HasSubstr("events[0].set.trials: an event cannot set 'trials'"));
  EXPECT_THAT(Failure(base + "events:\n  - {from_trial: 7, set: "
                             "{perturbation.mass_scale: 2}}\n"),
              HasSubstr("events[0].from_trial: expected a trial in [1, trials "
                        "= 6], got 7"));
  EXPECT_THAT(Failure(base + "events:\n  - {from_trial: 4, to_trial: 2, set: "
                             "{perturbation.mass_scale: 2}}\n"),
              HasSubstr("events[0].to_trial"));
  EXPECT_THAT(Failure(base + "events:\n  - {from_trial: 2}\n"),
              HasSubstr("an event must set a key or reset the law"));
  EXPECT_THAT(Failure(base + "events:\n  - {from_trial: 2, model: sometimes, "
                             "reset_law: true}\n"),
              HasSubstr("events[0].model"));
}

}  // namespace
}  // namespace hbird
