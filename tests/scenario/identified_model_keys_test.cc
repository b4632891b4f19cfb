// controller_model: {source: identified, file: PATH}: the file is read with
// the scenario (its blocks bit for bit), its SHA-256 recorded in the
// resolved scenario and checked when that is read again; a missing,
// malformed or mismatched file, or a file where none belongs, is one line
// naming the key and the file. Scenarios without it emit what they did.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "hbird/base/sha256.h"
#include "hbird/scenario/identified_model_file.h"
#include "hbird/scenario/scenario_emitter.h"
#include "hbird/scenario/scenario_error.h"
#include "hbird/scenario/scenario_file.h"
#include "tests/support/scenario_error_of.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

// N = 50 at 10 ms, three blocks.
IdentifiedModel SmallIdentifiedModel() {
  IdentifiedModel m;
  m.sample_period_s = 0.01;
  m.num_samples = 50;
  m.relative_degrees = {1, 1, 2};
  for (int i = 0; i < 3; ++i) {
    Eigen::MatrixXd g(3, 3);
    for (int k = 0; k < 9; ++k) g(k / 3, k % 3) = 0.1 * (i + 1) + 1e-3 * k / 7;
    m.blocks.push_back(g);
  }
  return m;
}

void WriteIdentifiedText(const std::filesystem::path& path,
                         const std::string& text) {
  std::ofstream(path) << text;
}

std::string IdentifiedScenarioYaml(const std::string& controller_model,
                                   double trial_length_s = 0.5) {
  return "name: identified\nplant: {model_file: " +
         testing::ShippedModelPath() +
         "}\ntiming: {sample_period_s: 0.01, trial_length_s: " +
         std::to_string(trial_length_s) +
         "}\ncontroller_model: " + controller_model +
         "\nlaw: {name: norm-optimal}\n";
}

class IdentifiedModelKeysTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_text_ = FormatIdentifiedModel(SmallIdentifiedModel(), "");
    WriteIdentifiedText(dir_.path() / "model.json", model_text_);
  }
  std::string Write(const std::string& yaml) {
    const std::string path = (dir_.path() / "s.yaml").string();
    WriteIdentifiedText(path, yaml);
    return path;
  }

  testing::TemporaryDirectory dir_;
  std::string model_text_;
};

TEST_F(IdentifiedModelKeysTest, TheFileIsReadAndItsHashRecordedAndChecked) {
  const Scenario s = LoadScenarioFile(
      Write(IdentifiedScenarioYaml("{source: identified, file: model.json}")),
      testing::BuiltinLaws());
  ASSERT_NE(s.controller_model.identified, nullptr);
  const IdentifiedModel& m = *s.controller_model.identified;
  const IdentifiedModel expected = SmallIdentifiedModel();
  ASSERT_EQ(m.blocks.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(m.blocks[i], expected.blocks[i]) << i;
  EXPECT_EQ(m.relative_degrees, expected.relative_degrees);
  EXPECT_EQ(s.controller_model.file_sha256, Sha256Hex(model_text_));
  EXPECT_EQ(s.controller_model.file,
            (dir_.path() / "model.json").lexically_normal().string());
  // The resolved scenario names the file and its hash; read again it is the
  // same scenario, until the file changes.
  const std::string resolved = EmitResolved(s, false);
  EXPECT_THAT(resolved,
              HasSubstr("file_sha256: \"" + Sha256Hex(model_text_) + "\""));
  const std::string again = Write(resolved);
  EXPECT_EQ(LoadScenarioFile(again, testing::BuiltinLaws()).controller_model,
            s.controller_model);
  WriteIdentifiedText(
      dir_.path() / "model.json",
      FormatIdentifiedModel(SmallIdentifiedModel(), "{}") + " ");
  EXPECT_THAT(testing::ScenarioErrorOf(again),
              AllOf(HasSubstr("controller_model.file_sha256"),
                    HasSubstr("model.json"), HasSubstr("changed")));
}

TEST_F(IdentifiedModelKeysTest, OtherSourcesEmitNoFileKeys) {
  const Scenario s =
      LoadScenarioFile(Write(IdentifiedScenarioYaml("{source: linearised}")),
                       testing::BuiltinLaws());
  EXPECT_THAT(EmitResolved(s, false), Not(HasSubstr("file_sha256")));
  EXPECT_EQ(s.controller_model.identified, nullptr);
}

TEST_F(IdentifiedModelKeysTest, BadFilesAreOneLineNamingKeyAndFile) {
  EXPECT_THAT(
      testing::ScenarioErrorOf(Write(
          IdentifiedScenarioYaml("{source: identified, file: missing.json}"))),
      AllOf(HasSubstr("controller_model.file"), HasSubstr("missing.json")));
  EXPECT_THAT(testing::ScenarioErrorOf(
                  Write(IdentifiedScenarioYaml("{source: identified}"))),
              HasSubstr("expected controller_model.file"));
  EXPECT_THAT(testing::ScenarioErrorOf(Write(IdentifiedScenarioYaml(
                  "{source: linearised, file: model.json}"))),
              AllOf(HasSubstr("controller_model.file"),
                    HasSubstr("only with controller_model.source: "
                              "identified")));
  // N = 80 against the file's 50; 20 ms against its 10 ms.
  EXPECT_THAT(testing::ScenarioErrorOf(Write(IdentifiedScenarioYaml(
                  "{source: identified, file: model.json}", 0.8))),
              AllOf(HasSubstr("timing.trial_length_s"), HasSubstr("model.json"),
                    HasSubstr("N = 50"), HasSubstr("got N = 80")));
  EXPECT_THAT(testing::ScenarioErrorOf(
                  Write(IdentifiedScenarioYaml(
                      "{source: identified, file: model.json}")),
                  {"timing.sample_period_s=0.02", "timing.trial_length_s=1"}),
              AllOf(HasSubstr("timing.sample_period_s"),
                    HasSubstr("model.json"), HasSubstr("0.01 s")));
  EXPECT_THAT(
      testing::ScenarioErrorOf(Write(IdentifiedScenarioYaml(
          "{source: identified, file: model.json, file_sha256: "
          "abc}"))),
      AllOf(HasSubstr("controller_model.file_sha256"), HasSubstr("changed")));
  // Malformed: cut short, a block of 8 numbers, a non-finite number, not
  // hbird's format.
  const std::string path = (dir_.path() / "model.json").string();
  const auto error_with = [&](const std::string& text) {
    WriteIdentifiedText(path, text);
    return testing::ScenarioErrorOf(Write(
        IdentifiedScenarioYaml("{source: identified, file: model.json}")));
  };
  EXPECT_THAT(
      error_with(model_text_.substr(0, model_text_.size() / 2)),
      AllOf(HasSubstr("controller_model.file"), HasSubstr("model.json: byte")));
  EXPECT_THAT(error_with(R"({"format": "hbird-identified-model", "version": 1,
      "sample_period_s": 0.01, "num_samples": 50, "relative_degrees": [1, 1, 1],
      "markov_blocks": [[1, 2, 3, 4, 5, 6, 7, 8]]})"),
              HasSubstr("markov_blocks[0]: expected a list of 9 numbers"));
  EXPECT_THAT(error_with(R"({"format": "hbird-identified-model", "version": 1,
      "sample_period_s": 0.01, "num_samples": 50, "relative_degrees": [1, 1, 1],
      "markov_blocks": [[1, 2, 3, 4, 5, 6, 7, 8, 1e999]]})"),
              HasSubstr("out of the range of a double"));
  EXPECT_THAT(error_with(R"({"format": "hbird-learning-state"})"),
              HasSubstr("format: expected \"hbird-identified-model\""));
  EXPECT_THAT(error_with(R"({"format": "hbird-identified-model", "version": 1,
      "sample_period_s": 0.01, "num_samples": 50, "relative_degrees": [1, 1],
      "markov_blocks": [[1, 2, 3, 4, 5, 6, 7, 8, 9]]})"),
              HasSubstr("relative_degrees: expected a list of 3 integers"));
}

}  // namespace
}  // namespace hbird
