#include "hbird/scenario/scenario_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "hbird/laws/law_registry.h"
#include "hbird/scenario/scenario_emitter.h"
#include "tests/scenario/scenario_file_fixture.h"
#include "tests/support/scenario_error_of.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

namespace fs = std::filesystem;

using testing::ScenarioFileTest;

TEST_F(ScenarioFileTest, UnknownTopLevelKeyNamesNearestKeyAndPosition) {
  const std::string path = Write("scenarios/s.yaml", "name: s\ntrails: 3\n");
  EXPECT_EQ(ErrorOf(path),
            path +
                ":2:1: trails: unknown key 'trails' (did you mean "
                "'trials'?)");
}

TEST_F(ScenarioFileTest, UnknownNestedKeyHasFullPathAndColumn) {
  const std::string path = Write(
      "scenarios/s.yaml", "plant:\n  gyroscopic: true\n  timestep: 0.001\n");
  EXPECT_EQ(ErrorOf(path),
            path +
                ":3:3: plant.timestep: unknown key 'timestep' (did you "
                "mean 'timestep_s'?)");
}

TEST_F(ScenarioFileTest, NegativeTimestepIsRejectedAtItsValue) {
  const std::string path =
      Write("scenarios/s.yaml", "plant:\n  timestep_s: -0.001\n");
  EXPECT_EQ(ErrorOf(path), path +
                               ":2:15: plant.timestep_s: expected a number "
                               "> 0, got -0.001");
}

TEST_F(ScenarioFileTest, NanAndInfinityAreRejectedEverywhere) {
  const std::string nan =
      Write("scenarios/nan.yaml", "timing:\n  trial_length_s: .nan\n");
  EXPECT_EQ(ErrorOf(nan), nan +
                              ":2:19: timing.trial_length_s: expected a "
                              "finite number, got .nan");
  const std::string inf =
      Write("scenarios/inf.yaml", "plant:\n  com_offset_m: [0, -.inf, 0]\n");
  EXPECT_EQ(ErrorOf(inf), inf +
                              ":2:21: plant.com_offset_m[1]: expected a "
                              "finite number, got -.inf");
  const std::string amplitude =
      Write("scenarios/amp.yaml",
            "reference:\n  yaw: {type: sine, amplitude_rad: .inf}\n");
  EXPECT_THAT(ErrorOf(amplitude),
              HasSubstr("reference.yaw.amplitude_rad: expected a "
                        "finite number, got .inf"));
}

TEST_F(ScenarioFileTest, QuotedNumbersAndYamlBooleanWordsAreNotAccepted) {
  EXPECT_THAT(ErrorOf(Write("scenarios/a.yaml", "trials: \"16\"\n")),
              HasSubstr("trials: expected an integer in [1, 10000], got string "
                        "\"16\""));
  EXPECT_THAT(ErrorOf(Write("scenarios/b.yaml", "plant: {gyroscopic: yes}\n")),
              HasSubstr("plant.gyroscopic: expected true or false, got yes"));
}

TEST_F(ScenarioFileTest, TrialCountMustBeWithinRange) {
  EXPECT_NE(ErrorOf(Write("scenarios/a.yaml", "trials: 0\n")), "");
  EXPECT_NE(ErrorOf(Write("scenarios/b.yaml", "trials: 10001\n")), "");
  EXPECT_NE(ErrorOf(Write("scenarios/c.yaml", "trials: 2.5\n")), "");
  EXPECT_EQ(LoadScenarioFile(Write("scenarios/d.yaml", "trials: 10000\n"),
                             testing::BuiltinLaws())
                .trials,
            10000);
}

TEST_F(ScenarioFileTest, EnumsMustMatchExactly) {
  const std::string path =
      Write("scenarios/s.yaml", "plant:\n  integrator: RK4\n");
  EXPECT_THAT(ErrorOf(path),
              HasSubstr(path + ":2:15: plant.integrator: expected one "
                               "of euler, rk4, got RK4"));
}

TEST_F(ScenarioFileTest, SamplePeriodMustBeWholePhysicsSteps) {
  const std::string bad =
      Write("scenarios/bad.yaml",
            "plant: {timestep_s: 0.001}\ntiming: {sample_period_s: 0.0125}\n");
  EXPECT_THAT(ErrorOf(bad),
              HasSubstr(bad + ":2:27: timing.sample_period_s: expected "
                              "an integer multiple of plant.timestep_s "
                              "= 0.001, got 0.0125"));
  // 0.003 / 0.001 is 2.9999999999999996 in binary: still three steps.
  const std::string good =
      Write("scenarios/good.yaml",
            "plant: {timestep_s: 0.001}\ntiming: {sample_period_s: 0.003}\n");
  EXPECT_EQ(
      LoadScenarioFile(good, testing::BuiltinLaws()).timing.sample_period_s,
      0.003);
}

TEST_F(ScenarioFileTest, TrialMustBeAtLeastOneSample) {
  const std::string path =
      Write("scenarios/s.yaml",
            "timing: {sample_period_s: 0.02, trial_length_s: 0.01}\n");
  EXPECT_THAT(ErrorOf(path),
              HasSubstr("timing.trial_length_s: expected a number >= "
                        "timing.sample_period_s = 0.02, got 0.01"));
}

TEST_F(ScenarioFileTest, MissingFileNamesFileAndReason) {
  const std::string path = (root_ / "scenarios/absent.yaml").string();
  EXPECT_EQ(ErrorOf(path),
            path + ": cannot open scenario file (No such file or directory)");
}

TEST_F(ScenarioFileTest, SyntaxErrorGivesLineOfTheProblem) {
  const std::string path =
      Write("scenarios/s.yaml",
            "name: s\nplant:\n  timestep_s: 0.001\n integrator: rk4\n");
  const std::string error = ErrorOf(path);
  EXPECT_EQ(error.rfind(path + ":4:", 0), 0u) << error;
  EXPECT_THAT(error, HasSubstr("YAML syntax error"));
  EXPECT_THAT(error, Not(HasSubstr("\n")));
}

TEST_F(ScenarioFileTest, DuplicateKeyIsRejected) {
  const std::string path = Write("scenarios/s.yaml", "trials: 2\ntrials: 3\n");
  EXPECT_EQ(ErrorOf(path), path +
                               ":2:1: trials: duplicate key 'trials' "
                               "(first on line 1)");
}

TEST_F(ScenarioFileTest, OverridesReplaceCreateAndParseYamlValues) {
  const std::string path =
      Write("scenarios/s.yaml", "trials: 3\nplant: {timestep_s: 0.002}\n");
  const Scenario scenario =
      LoadScenarioFile(path, testing::BuiltinLaws(),
                       {"trials=5", "reference.roll.type=sine",
                        "reference.roll.amplitude_rad=0.2",
                        "plant.com_offset_m=[0, 0, -0.01]", "trials=7"});
  EXPECT_EQ(scenario.trials, 7);                // later overrides win
  EXPECT_EQ(scenario.plant.timestep_s, 0.002);  // untouched sibling kept
  ASSERT_EQ(scenario.reference.channels[0].terms.size(), 1u);
  EXPECT_EQ(scenario.reference.channels[0].terms[0].type, ReferenceType::kSine);
  EXPECT_EQ(scenario.reference.channels[0].terms[0].amplitude_rad, 0.2);
  EXPECT_EQ(scenario.plant.com_offset_m[2], -0.01);
}

TEST_F(ScenarioFileTest, OverrideErrorsNameTheOverride) {
  const std::string path = Write("scenarios/s.yaml", "trials: 3\n");
  EXPECT_EQ(ErrorOf(path, {"plant.timestep=0.002"}),
            "--set plant.timestep=0.002: unknown key 'timestep' (did you mean "
            "'timestep_s'?)");
  EXPECT_EQ(ErrorOf(path, {"plant={timestep_s: -1}"}),
            "--set plant={timestep_s: -1}: plant.timestep_s: expected a "
            "number > 0, got -1");
  EXPECT_EQ(ErrorOf(path, {"trials.count=2"}),
            "--set trials.count=2: trials: expected a map to set 'count' in, "
            "got 3");
  EXPECT_THAT(ErrorOf(path, {"trials"}), HasSubstr("--set trials: expected "
                                                   "key.path=value"));
}

TEST_F(ScenarioFileTest, OverrideOfUnknownLawSettingNamesTheOverride) {
  const LawRegistry registry = LawRegistry::Builtin();
  ASSERT_FALSE(registry.laws().empty());
  const std::string law = registry.laws().front().name;
  const std::string path =
      Write("scenarios/s.yaml", "law: {name: " + law + "}\n");
  const std::string error = ErrorOf(path, {"law.settings.zzz_no_such=1"});
  EXPECT_EQ(error.rfind("--set law.settings.zzz_no_such=1: ", 0), 0u) << error;
}

TEST_F(ScenarioFileTest, LawSettingErrorIsLocatedAtTheSetting) {
  const std::string path =
      Write("scenarios/s.yaml",
            "law:\n  name: norm-optimal\n  settings:\n    q: 1\n    rr: 2\n");
  const std::string error = ErrorOf(path);
  EXPECT_EQ(error.rfind(path + ":5:5: law.settings.rr: ", 0), 0u) << error;
}

TEST_F(ScenarioFileTest, UnknownLawSuggestsNearestName) {
  const std::string path =
      Write("scenarios/s.yaml", "law:\n  name: norm-optimall\n");
  EXPECT_EQ(ErrorOf(path).rfind(path + ":2:9: law.name: unknown law "
                                       "'norm-optimall' (did you mean "
                                       "'norm-optimal'?",
                                0),
            0u)
      << ErrorOf(path);
}

TEST_F(ScenarioFileTest, DefaultsComeFromFileNameAndSiblingModelsDirectory) {
  const std::string path = Write("scenarios/paper_noilc.yaml", "{}\n");
  const Scenario scenario = LoadScenarioFile(path, testing::BuiltinLaws());
  EXPECT_EQ(scenario.name, "paper_noilc");
  EXPECT_EQ(scenario.output.directory, "runs/paper_noilc");
  EXPECT_EQ(fs::path(scenario.plant.model_file),
            fs::absolute(root_ / "models/hummingbird_stand.xml"));
  EXPECT_EQ(scenario.source_file, path);
}

TEST_F(ScenarioFileTest, ModelFileIsRelativeToTheScenarioNotTheCwd) {
  Write("elsewhere/stand.xml", "<mujoco/>\n");
  const std::string path =
      Write("scenarios/deep/s.yaml",
            "plant: {model_file: ../../elsewhere/stand.xml}\n");
  const Scenario scenario = LoadScenarioFile(path, testing::BuiltinLaws());
  EXPECT_EQ(fs::path(scenario.plant.model_file),
            fs::absolute(root_ / "elsewhere/stand.xml"));
  EXPECT_TRUE(fs::path(scenario.plant.model_file).is_absolute());

  const std::string missing =
      Write("scenarios/m.yaml", "plant: {model_file: nope.xml}\n");
  EXPECT_EQ(ErrorOf(missing),
            missing + ":1:21: plant.model_file: model file not found: " +
                fs::absolute(root_ / "scenarios/nope.xml").string());
}

TEST_F(ScenarioFileTest, LawDefaultsAreFilledIn) {
  const Scenario scenario = LoadScenarioFile(
      Write("scenarios/s.yaml",
            "law: {name: norm-optimal, settings: {q: [1, 2, 3]}}\n"),
      testing::BuiltinLaws());
  const LawRegistry registry = LawRegistry::Builtin();
  const LawInfo* info = registry.Find("norm-optimal");
  ASSERT_NE(info, nullptr);
  for (const SettingSpec& spec : info->settings) {
    if (spec.key == "q" || spec.default_value.empty()) continue;
    ASSERT_EQ(scenario.law.settings.count(spec.key), 1u) << spec.key;
    EXPECT_EQ(scenario.law.settings.at(spec.key), spec.default_value);
  }
  EXPECT_EQ(scenario.law.settings.at("q"), (std::vector<double>{1, 2, 3}));
}

void ExpectSameScenario(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.trials, b.trials);
  EXPECT_EQ(a.plant.model_file, b.plant.model_file);
  EXPECT_EQ(a.plant.timestep_s, b.plant.timestep_s);
  EXPECT_EQ(a.plant.integrator, b.plant.integrator);
  EXPECT_EQ(a.plant.com_offset_m, b.plant.com_offset_m);
  EXPECT_EQ(a.plant.joint_damping_nms_per_rad,
            b.plant.joint_damping_nms_per_rad);
  EXPECT_EQ(a.plant.joint_frictionloss_nm, b.plant.joint_frictionloss_nm);
  EXPECT_EQ(a.plant.gyroscopic, b.plant.gyroscopic);
  EXPECT_EQ(a.plant.motor_time_constant_s, b.plant.motor_time_constant_s);
  EXPECT_EQ(a.plant.collective_thrust_n, b.plant.collective_thrust_n);
  EXPECT_EQ(a.plant.tilt_limit_rad, b.plant.tilt_limit_rad);
  EXPECT_EQ(a.timing.sample_period_s, b.timing.sample_period_s);
  EXPECT_EQ(a.timing.trial_length_s, b.timing.trial_length_s);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a.reference.channels[i], b.reference.channels[i]);
  }
  EXPECT_EQ(a.feedback.enabled, b.feedback.enabled);
  EXPECT_EQ(a.feedback.kp_nm_per_rad, b.feedback.kp_nm_per_rad);
  EXPECT_EQ(a.feedback.kd_nms_per_rad, b.feedback.kd_nms_per_rad);
  EXPECT_EQ(a.controller_model.source, b.controller_model.source);
  EXPECT_EQ(a.controller_model.discretisation,
            b.controller_model.discretisation);
  EXPECT_EQ(a.controller_model.relative_degree_tolerance,
            b.controller_model.relative_degree_tolerance);
  EXPECT_EQ(a.law.name, b.law.name);
  EXPECT_EQ(a.law.settings, b.law.settings);
  EXPECT_EQ(a.output.directory, b.output.directory);
  EXPECT_EQ(a.output.time_series, b.output.time_series);
}

TEST_F(ScenarioFileTest, EmitResolvedParsesBackToTheSameScenario) {
  const std::string path = Write("scenarios/s.yaml", R"(
name: round-trip
description: "quotes \" and back\\slash\nand a second line: {not: a map}"
seed: 18446744073709551615
trials: 37
plant:
  timestep_s: 0.0005
  integrator: rk4
  com_offset_m: [0.1, -2.5e-3, 0.30000000000000004]
  joint_damping_nms_per_rad: 0.0123
  joint_frictionloss_nm: -1
  gyroscopic: false
  motor_time_constant_s: 0.02
  collective_thrust_n: 7.5
  tilt_limit_rad: 0.5
timing: {sample_period_s: 0.0015, trial_length_s: 3.3}
reference:
  pitch: {type: sine, amplitude_rad: -0.1, start_s: 0.7, period_s: 1.1}
feedback: {enabled: true, kp_nm_per_rad: [1, 2, 3], kd_nms_per_rad: [0.1, 0.2, 1e-7]}
controller_model: {source: analytic, discretisation: euler, relative_degree_tolerance: 1e-9}
law:
  name: norm-optimal
  settings: {q: [1, 2, 3], r: 1e-5}
output: {directory: /tmp/somewhere, time_series: false}
)");
  const Scenario first = LoadScenarioFile(path, testing::BuiltinLaws());
  const std::string text = EmitResolved(first);
  const Scenario second = ParseScenario(text, path, testing::BuiltinLaws());
  ExpectSameScenario(first, second);
  EXPECT_EQ(EmitResolved(second), text);
  // Spot checks that the values are the file's, not defaults.
  EXPECT_EQ(second.seed, 18446744073709551615ull);
  EXPECT_EQ(second.plant.com_offset_m[2], 0.30000000000000004);
  EXPECT_EQ(second.description,
            "quotes \" and back\\slash\nand a second line: {not: a map}");
  EXPECT_EQ(second.controller_model.source, ModelSource::kAnalytic);
}

TEST_F(ScenarioFileTest, EmitWithoutOutputDirectoryDependsOnlyOnTheExperiment) {
  const std::string path = Write("scenarios/s.yaml", "trials: 2\n");
  Scenario a = LoadScenarioFile(path, testing::BuiltinLaws());
  Scenario b = a;
  b.output.directory = "/elsewhere";
  EXPECT_NE(EmitResolved(a), EmitResolved(b));
  EXPECT_EQ(EmitResolved(a, false), EmitResolved(b, false));
  EXPECT_THAT(EmitResolved(a, false), Not(HasSubstr("directory")));
}

}  // namespace
}  // namespace hbird

namespace hbird {
namespace {

std::string TextErrorOf(const std::string& text) {
  try {
    ParseScenario(text, "/tmp/s.yaml", testing::BuiltinLaws());
  } catch (const ScenarioError& error) {
    return error.what();
  }
  return "(accepted)";
}

// yaml-cpp 0.7's LoadAll never returns on a lone comma (the fuzzer's first
// finding): the parser must refuse it, and count real documents.
TEST(ScenarioDocumentsTest, LoneCommaIsASyntaxErrorNotAHang) {
  EXPECT_EQ(TextErrorOf(","),
            "/tmp/s.yaml:1:1: YAML syntax error: no document can be read "
            "from here");
  EXPECT_EQ(TextErrorOf("trials: 2\n---\ntrials: 3\n---\ntrials: 4\n"),
            "/tmp/s.yaml:2:1: expected one YAML document, got 3");
}

// --- Overrides of list items, 3-vectors, law changes, choices, aliases ----

constexpr const char* kTwoGusts =
    "name: s\n"
    "disturbances:\n"
    "  - {type: rectangular_gust, force_n: [0, 0, 0], start_s: 1, "
    "duration_s: 1}\n"
    "  - {type: rectangular_gust, force_n: [0, 2, 0], start_s: 3, "
    "duration_s: 1}\n"
    "reference:\n"
    "  roll:\n"
    "    - {type: step, amplitude_rad: 0.1}\n"
    "    - {type: sine, amplitude_rad: 0.05, period_s: 2}\n";

TEST_F(ScenarioFileTest, SetAddressesListItemsAtAnyDepth) {
  const std::string path = Write("scenarios/s.yaml", kTwoGusts);
  const Scenario s = LoadScenarioFile(
      path, testing::BuiltinLaws(),
      {"disturbances[1].force_n=[1, 0, 0]", "disturbances[0].start_s=0.5",
       "reference.roll[1].amplitude_rad=0.2"});
  ASSERT_EQ(s.disturbances.size(), 2u);
  EXPECT_EQ(s.disturbances[1].force_n, (Vec3{1, 0, 0}));
  EXPECT_EQ(s.disturbances[0].start_s, 0.5);
  EXPECT_EQ(s.disturbances[0].force_n, (Vec3{0, 0, 0}));  // untouched
  ASSERT_EQ(s.reference.channels[0].terms.size(), 2u);
  EXPECT_EQ(s.reference.channels[0].terms[1].amplitude_rad, 0.2);
  EXPECT_EQ(s.reference.channels[0].terms[0].amplitude_rad, 0.1);
  // A whole item replaced.
  const Scenario whole = LoadScenarioFile(
      path, testing::BuiltinLaws(),
      {"disturbances[0]={type: rectangular_gust, force_n: [0, 0, 3], "
       "start_s: 2, duration_s: 1}"});
  EXPECT_EQ(whole.disturbances[0].force_n, (Vec3{0, 0, 3}));
  // An error inside an item names the override and the item's path.
  EXPECT_EQ(ErrorOf(path, {"disturbances[1].force_n=[1, 0]"}),
            "--set disturbances[1].force_n=[1, 0]: expected a list of 3 "
            "numbers (a number) or one number for all three, got a list of "
            "2");
}

TEST_F(ScenarioFileTest, SetIndexPastTheEndOrOfANonListIsOneError) {
  const std::string path = Write("scenarios/s.yaml", kTwoGusts);
  EXPECT_EQ(ErrorOf(path, {"disturbances[2].force_n=[1, 0, 0]"}),
            "--set disturbances[2].force_n=[1, 0, 0]: disturbances: index 2 "
            "is past the end (the list has 2 items, [0] to [1])");
  EXPECT_EQ(ErrorOf(path, {"trials[0]=3"}),
            "--set trials[0]=3: trials: expected a list to take item [0] of, "
            "got nothing");
  EXPECT_EQ(ErrorOf(path, {"disturbances[x].start_s=1"}),
            "--set disturbances[x].start_s=1: expected key.path=value (list "
            "items as name[0]), got 'disturbances[x]' (an index is a whole "
            "number in [])");
  EXPECT_EQ(ErrorOf(path, {"disturbances[0]x.start_s=1"}),
            "--set disturbances[0]x.start_s=1: expected key.path=value (list "
            "items as name[0]), got 'x' after ']'");
}

TEST_F(ScenarioFileTest, OneNumberSetsEveryThreeVectorKeyAlike) {
  const std::string path =
      Write("scenarios/s.yaml",
            "name: s\nperturbation: {inertia_scale: 2}\nmeasurement: "
            "{noise_std_rad: 0.001}\n");
  const Scenario s = LoadScenarioFile(
      path, testing::BuiltinLaws(),
      {"feedback.kp_nm_per_rad=0.5", "plant.com_offset_m=-0.001"});
  EXPECT_EQ(s.perturbation.inertia_scale, (Vec3{2, 2, 2}));
  EXPECT_EQ(s.measurement.noise_std_rad, (Vec3{0.001, 0.001, 0.001}));
  EXPECT_EQ(s.feedback.kp_nm_per_rad, (Vec3{0.5, 0.5, 0.5}));
  EXPECT_EQ(s.plant.com_offset_m, (Vec3{-0.001, -0.001, -0.001}));
  // The one number is checked by the key's rule, like each of three.
  EXPECT_EQ(ErrorOf(path, {"perturbation.inertia_scale=-1"}),
            "--set perturbation.inertia_scale=-1: expected a scale factor in "
            "[0.001, 1000], got -1");
  // The resolved scenario writes the three.
  EXPECT_THAT(EmitResolved(s, false), HasSubstr("inertia_scale: [2, 2, 2]"));
}

TEST_F(ScenarioFileTest, ANewLawOnTheCommandLineDropsTheOldLawsSettings) {
  const std::string path =
      Write("scenarios/s.yaml",
            "name: s\nlaw: {name: norm-optimal, settings: {r: 0.01, solver: "
            "riccati}}\n");
  // Without the drop, p-type would refuse r and solver.
  const Scenario s = LoadScenarioFile(path, testing::BuiltinLaws(),
                                      {"law.settings.kp=2", "law.name=p-type"});
  EXPECT_EQ(s.law.name, "p-type");
  EXPECT_EQ(s.law.settings.count("r"), 0u);
  EXPECT_EQ(s.law.settings.at("kp"), std::vector<double>{2});  // kept
  ASSERT_EQ(s.notes.lines.size(), 1u);
  EXPECT_EQ(s.notes.lines[0],
            "--set law.name=p-type: the scenario's law.settings (r, solver) "
            "belong to norm-optimal and are dropped; p-type starts from its "
            "defaults");
  // The same law under its paper name keeps them, and is written canonical.
  const Scenario same =
      LoadScenarioFile(path, testing::BuiltinLaws(), {"law.name=NO-ILC"});
  EXPECT_EQ(same.law.name, "norm-optimal");
  EXPECT_EQ(same.law.settings.at("r"), std::vector<double>{0.01});
  EXPECT_TRUE(same.notes.lines.empty());
  EXPECT_THAT(EmitResolved(same, false), HasSubstr("name: \"norm-optimal\""))
      << EmitResolved(same, false);
}

TEST_F(ScenarioFileTest, ChoiceSettingsAreWordsAndOldNumbersReadWithANote) {
  const std::string words =
      Write("scenarios/w.yaml",
            "name: w\nlaw: {name: NO-ILC, settings: {solver: "
            "riccati}}\n");
  const Scenario s = LoadScenarioFile(words, testing::BuiltinLaws());
  EXPECT_EQ(s.law.name, "norm-optimal");
  EXPECT_EQ(s.law.settings.at("solver"), std::vector<double>{1});
  EXPECT_TRUE(s.notes.lines.empty());
  const std::string yaml = EmitResolved(s, false);
  EXPECT_THAT(yaml, HasSubstr("solver: riccati")) << yaml;
  // The resolved YAML reads back to the same scenario.
  EXPECT_EQ(ParseScenario(yaml, words, testing::BuiltinLaws()), s);

  const std::string old =
      Write("scenarios/o.yaml", "name: o\nlaw: {settings: {solver: 1}}\n");
  const Scenario from_number = LoadScenarioFile(old, testing::BuiltinLaws());
  EXPECT_EQ(from_number.law.settings.at("solver"), std::vector<double>{1});
  ASSERT_EQ(from_number.notes.lines.size(), 1u);
  EXPECT_EQ(from_number.notes.lines[0],
            "law.settings.solver: 1 is the old spelling of 'riccati' (write "
            "the word)");

  EXPECT_EQ(ErrorOf(words, {"law.settings.solver=ricatti"}),
            "--set law.settings.solver=ricatti: expected one of dense, "
            "riccati, got ricatti (did you mean 'riccati'?)");
  EXPECT_EQ(ErrorOf(words, {"law.settings.solver=2"}),
            "--set law.settings.solver=2: expected one of dense, riccati, "
            "got 2");
  // A word where the law takes a number.
  EXPECT_EQ(ErrorOf(words, {"law.settings.r=small"}),
            "--set law.settings.r=small: expected a number or a list of "
            "numbers, got small");
}

TEST_F(ScenarioFileTest, ThePapersLawNamesAreAliases) {
  const std::string path =
      Write("scenarios/s.yaml", "name: s\nlaw: {name: G-ILC}\n");
  const Scenario s = LoadScenarioFile(path, testing::BuiltinLaws());
  EXPECT_EQ(s.law.name, "gradient-optimal");
  EXPECT_EQ(s.law.settings.count("zeta"), 1u);  // its defaults filled in
}

TEST_F(ScenarioFileTest, AGustOnTheOpenStandGetsANoteNamingTheStabiliser) {
  const std::string gust =
      "disturbances:\n  - {type: rectangular_gust, force_n: [0, 2, 0], "
      "start_s: 3, duration_s: 0.5}\n";
  const Scenario open =
      LoadScenarioFile(Write("scenarios/open.yaml", "name: open\n" + gust),
                       testing::BuiltinLaws());
  ASSERT_EQ(open.notes.lines.size(), 1u);
  EXPECT_THAT(open.notes.lines[0], HasSubstr("feedback.enabled is false"));
  EXPECT_THAT(open.notes.lines[0], HasSubstr("feedback: {enabled: true"));
  const Scenario closed = LoadScenarioFile(
      Write("scenarios/closed.yaml",
            "name: closed\nfeedback: {enabled: true, kp_nm_per_rad: 0.2, "
            "kd_nms_per_rad: 0.065}\n" +
                gust),
      testing::BuiltinLaws());
  EXPECT_TRUE(closed.notes.lines.empty());
  const Scenario calm = LoadScenarioFile(
      Write("scenarios/calm.yaml", "name: calm\n"), testing::BuiltinLaws());
  EXPECT_TRUE(calm.notes.lines.empty());
}

// Stand parameters far past any stand (1e300 overflowed the physics or ran
// to exit 0) are refused when read, naming the key; the bounds themselves
// are accepted.
TEST_F(ScenarioFileTest, StandParametersPastAnyStandAreRefusedByKey) {
  const std::string path = Write("scenarios/s.yaml", "name: s\n");
  for (const std::string key :
       {"plant.omega_max_rad_s", "plant.joint_frictionloss_nm",
        "plant.joint_damping_nms_per_rad", "plant.motor_time_constant_s",
        "perturbation.joint_frictionloss_nm",
        "perturbation.joint_damping_nms_per_rad",
        "perturbation.motor_time_constant_s", "stand.initial_angle_std_rad",
        "stand.initial_rate_std_radps"}) {
    const std::string message = ErrorOf(path, {key + "=1e300"});
    EXPECT_EQ(
        message.rfind("--set " + key + "=1e300: expected a number in ", 0), 0u)
        << message;
    EXPECT_THAT(message, Not(HasSubstr("\n"))) << message;
  }
  EXPECT_EQ(ErrorOf(path, {"plant.omega_max_rad_s=10000",
                           "plant.joint_frictionloss_nm=100",
                           "plant.motor_time_constant_s=10",
                           "stand.initial_rate_std_radps=100"}),
            "");
}

}  // namespace
}  // namespace hbird
