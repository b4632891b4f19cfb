// Messages name the file and the key (docs/errors.md), end to end on the
// built binary: values that read fine one by one but make the simulation,
// the controller's model or the reference meaningless, a sweep case's bad
// value, a corrupt model, names the file system cannot take. Each is one
// line "hbird: error: FILE:LINE:COL: key: expected ..., got ...", exit 1,
// from `validate` (which never says ok first) and from `run` (which writes
// nothing).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/hbird_process.h"
#include "tests/support/temp_dir.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

namespace fs = std::filesystem;
using testing::RunHbirdArgs;

std::string ShippedModel() {
  return std::string(HBIRD_SOURCE_DIR) + "/models/hummingbird_stand.xml";
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The 1-based line of `path` on which `needle` first appears.
int LineOf(const fs::path& path, const std::string& needle) {
  std::ifstream in(path);
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.find(needle) != std::string::npos) return number;
  }
  return -1;
}

class ErrorMessagesTest : public ::testing::Test {
 protected:
  // The shipped paper_gilc setting, short, with `lines` (YAML) replacing
  // its feedback and reference sections.
  fs::path Write(const std::string& file, const std::string& feedback,
                 const std::string& reference) const {
    const fs::path path = dir_.path() / file;
    std::ofstream(path)
        << "name: messages\ntrials: 2\n"
        << "plant: {model_file: " << ShippedModel() << "}\n"
        << "timing: {sample_period_s: 0.01, trial_length_s: 1.0}\n"
        << "reference:\n"
        << reference << "feedback:\n  enabled: true\n"
        << feedback << "law: {name: gradient-optimal}\n"
        << "output: {directory: " << (dir_.path() / "out").string() << "}\n";
    return path;
  }

  static constexpr const char* kSine =
      "  roll:  {type: sine, amplitude_rad: 0.096, start_s: 0.1, period_s: "
      "0.8}\n";
  static constexpr const char* kGains =
      "  kp_nm_per_rad: [0.2, 0.2, 0.2]\n"
      "  kd_nms_per_rad: [0.065, 0.065, 0.085]\n";

  // `validate` and `run` both refuse `scenario` with exactly one line that
  // matches `expected` (a regex), exit 1, and `run` leaves no output.
  void ExpectRefused(const fs::path& scenario, const std::string& expected) {
    const auto validate = RunHbirdArgs({"validate", scenario.string()});
    EXPECT_EQ(validate.exit_code, 1) << validate.output;
    const std::vector<std::string> lines = Lines(validate.output);
    ASSERT_EQ(lines.size(), 1u) << validate.output;
    EXPECT_TRUE(std::regex_search(lines[0], std::regex(expected)))
        << lines[0] << "\n  expected: " << expected;
    EXPECT_THAT(validate.output, Not(HasSubstr(": ok (")));

    const auto run = RunHbirdArgs({"run", scenario.string(), "-q"});
    EXPECT_EQ(run.exit_code, 1) << run.output;
    EXPECT_THAT(run.output, HasSubstr(lines[0])) << "run and validate differ:\n"
                                                 << run.output;
    EXPECT_EQ(Lines(run.output).size(), 1u) << run.output;
    EXPECT_FALSE(fs::exists(dir_.path() / "out" / "summary.json"));
  }

  static std::string Escaped(const fs::path& path) {
    return std::regex_replace(path.string(),
                              std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)");
  }

  testing::TemporaryDirectory dir_;
};

TEST_F(ErrorMessagesTest, HugeFeedbackGainsNameTheGainAndItsLine) {
  // Was "RelativeDegrees: output channel 0 does not respond to any input
  // within 8 samples": no file, no key.
  const fs::path file = Write("huge_gains.yaml",
                              "  kp_nm_per_rad: [1e300, 1e300, 1e300]\n"
                              "  kd_nms_per_rad: [1e300, 1e300, 1e300]\n",
                              kSine);
  ExpectRefused(file, "^hbird: error: " + Escaped(file) + ":" +
                          std::to_string(LineOf(file, "kp_nm_per_rad")) +
                          R"(:\d+: feedback\.kp_nm_per_rad\[0\]: expected a )"
                          R"(gain the physics step can fly .*got 1e\+300)");
}

TEST_F(ErrorMessagesTest, StiffFeedbackGainBlamesKpNotALawSetting) {
  // kp 1e5 blamed law.settings.beta (-nan), a key the file does not have,
  // after validate had said ok. The largest gain the message offers flies.
  const fs::path file = Write("stiff.yaml",
                              "  kp_nm_per_rad: [0.2, 1e5, 0.2]\n"
                              "  kd_nms_per_rad: [0.065, 0.065, 0.085]\n",
                              kSine);
  const std::string kp_line = std::to_string(LineOf(file, "kp_nm_per_rad"));
  ExpectRefused(file,
                "^hbird: error: " + Escaped(file) + ":" + kp_line +
                    R"(:\d+: feedback\.kp_nm_per_rad\[1\]: .*I = [0-9.e-]+ )"
                    R"(kg m\^2 about pitch .*so kp < ([0-9.e+]+) N m/rad\), )"
                    R"(got 100000)");
  const auto validate = RunHbirdArgs({"validate", file.string()});
  EXPECT_THAT(validate.output, Not(HasSubstr("law.settings")));
  // The bound it names is the one applied: just below it, validate passes.
  std::smatch bound;
  ASSERT_TRUE(std::regex_search(validate.output, bound,
                                std::regex(R"(so kp < ([0-9.e+]+) N m/rad)")));
  const double most = std::stod(bound[1]);
  const fs::path below =
      Write("below.yaml",
            "  kp_nm_per_rad: [0.2, " + std::to_string(0.9 * most) +
                ", 0.2]\n" + "  kd_nms_per_rad: [0.065, 0.065, 0.085]\n",
            kSine);
  const auto ok = RunHbirdArgs({"validate", below.string()});
  EXPECT_THAT(ok.output, Not(HasSubstr("feedback.kp_nm_per_rad"))) << ok.output;
}

TEST_F(ErrorMessagesTest, HugeDampingNamesKd) {
  const fs::path file = Write("damping.yaml",
                              "  kp_nm_per_rad: [0.2, 0.2, 0.2]\n"
                              "  kd_nms_per_rad: [0.065, 0.065, 1e6]\n",
                              kSine);
  ExpectRefused(file, "^hbird: error: " + Escaped(file) + ":" +
                          std::to_string(LineOf(file, "kd_nms_per_rad")) +
                          R"(:\d+: feedback\.kd_nms_per_rad\[2\]: expected )");
}

TEST_F(ErrorMessagesTest, HugeReferenceAmplitudeNamesTheChannel) {
  // Was "law.settings.beta: ... -nan" after validate said ok.
  const fs::path file = Write(
      "huge_reference.yaml", kGains,
      "  pitch: {type: sine, amplitude_rad: 1e300, start_s: 0.1, period_s: "
      "0.8}\n");
  ExpectRefused(file, "^hbird: error: " + Escaped(file) + ":" +
                          std::to_string(LineOf(file, "pitch:")) +
                          R"(:\d+: reference\.pitch: expected a reference )"
                          R"(within \+-0\.7 rad .*got [0-9.e+-]+ rad at t = )");
}

TEST_F(ErrorMessagesTest, AReferenceBeyondTheTiltLimitByARampNamesIt) {
  // Finite and reachable by no trial: a ramp over the tilt limit.
  const fs::path file =
      Write("ramp.yaml", kGains,
            "  roll: {type: ramp, rate_radps: 2.0, start_s: 0.1}\n");
  ExpectRefused(file, "^hbird: error: " + Escaped(file) + ":" +
                          std::to_string(LineOf(file, "roll:")) +
                          R"(:\d+: reference\.roll: expected a reference )");
}

TEST_F(ErrorMessagesTest, MismatchValuesOutsideAMeaningfulRangeNameTheirKey) {
  // Both ran to exit 0 with a plant that no longer responds (1e300) or
  // diverged on a 1e300 m centre of mass.
  const fs::path file = dir_.path() / "mismatch.yaml";
  std::ofstream(file) << "trials: 2\nplant: {model_file: " << ShippedModel()
                      << "}\nperturbation:\n  mass_scale: 1e300\n";
  ExpectRefused(file, "^hbird: error: " + Escaped(file) +
                          R"(:4:15: perturbation\.mass_scale: expected a )"
                          R"(scale factor in \[0\.001, 1000\], got 1e300$)");
  const fs::path com = dir_.path() / "com.yaml";
  std::ofstream(com) << "trials: 2\nplant:\n  model_file: " << ShippedModel()
                     << "\n  com_offset_m: [0, 0, 1e300]\n";
  ExpectRefused(com, "^hbird: error: " + Escaped(com) +
                         R"(:4:\d+: plant\.com_offset_m\[2\]: expected a )"
                         R"(number in \[-0\.5, 0\.5\])");
}

TEST_F(ErrorMessagesTest, AnOverrideIsBlamedAsTheOverride) {
  const fs::path file = Write("fine.yaml", kGains, kSine);
  const auto result =
      RunHbirdArgs({"validate", file.string(), "--set",
                    "feedback.kp_nm_per_rad=[1e300, 0.2, 0.2]"});
  EXPECT_EQ(result.exit_code, 1);
  ASSERT_EQ(Lines(result.output).size(), 1u) << result.output;
  EXPECT_TRUE(result.output.starts_with(
      "hbird: error: --set feedback.kp_nm_per_rad=[1e300, 0.2, 0.2]: "
      "feedback.kp_nm_per_rad[0]: expected"))
      << result.output;
}

TEST_F(ErrorMessagesTest, ACorruptModelIsOneLineNamingTheModelAndItsLine) {
  const fs::path model = dir_.path() / "broken.xml";
  std::ofstream(model) << "<mujoco>\n  <worldbody>\n    <body name=\"a\">\n"
                          "  </worldbody>\n</mujoco>\n";
  const fs::path file = dir_.path() / "corrupt_model.yaml";
  std::ofstream(file) << "trials: 2\nplant: {model_file: " << model.string()
                      << "}\n";
  const auto result = RunHbirdArgs({"validate", file.string()});
  EXPECT_EQ(result.exit_code, 1);
  const std::vector<std::string> lines = Lines(result.output);
  ASSERT_EQ(lines.size(), 1u) << result.output;
  // tinyxml2 names the element left open, on line 3.
  EXPECT_TRUE(std::regex_search(
      lines[0],
      std::regex("^hbird: error: " + Escaped(model) +
                 R"(:3: cannot load MJCF: XML_ERROR_MISMATCHED_ELEMENT )")))
      << lines[0];
}

TEST_F(ErrorMessagesTest, ASweepCaseErrorNamesTheSweepFileAndTheCase) {
  const fs::path file = dir_.path() / "bad_case.yaml";
  std::ofstream(file) << "trials: 2\nplant: {model_file: " << ShippedModel()
                      << "}\ntiming: {trial_length_s: 0.5}\n"
                      << "sweep:\n  grid:\n"
                      << "    perturbation.mass_scale: [1.0, -1.0]\n";
  const auto result = RunHbirdArgs({"validate", file.string()});
  EXPECT_EQ(result.exit_code, 1);
  ASSERT_EQ(Lines(result.output).size(), 1u) << result.output;
  EXPECT_TRUE(std::regex_search(
      result.output,
      std::regex("^hbird: error: " + Escaped(file) +
                 R"(: sweep case 1: perturbation\.mass_scale=-1(\.0)?: )"
                 R"(expected a scale factor in \[0\.001, 1000\], got -1)")))
      << result.output;
}

TEST_F(ErrorMessagesTest, ASweepCaseFailingInPreparationNamesTheSweepFile) {
  // Read fine, refused while the campaign is prepared (the PD step check):
  // the case's value is still blamed on the sweep file.
  const fs::path file = dir_.path() / "stiff_case.yaml";
  std::ofstream(file) << "trials: 2\nplant: {model_file: " << ShippedModel()
                      << "}\ntiming: {trial_length_s: 0.5}\n"
                      << "feedback: {enabled: true}\n"
                      << "sweep:\n  grid:\n"
                      << "    feedback.kp_nm_per_rad: [[0.2, 0.2, 0.2], "
                         "[1e6, 0.2, 0.2]]\n";
  const auto result = RunHbirdArgs({"validate", file.string()});
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_TRUE(std::regex_search(
      result.output,
      std::regex(Escaped(file) +
                 R"(: sweep case 1: feedback\.kp_nm_per_rad=)"
                 R"(.*: feedback\.kp_nm_per_rad\[0\]: expected)")))
      << result.output;
}

TEST_F(ErrorMessagesTest, ANameTooLongForADirectoryIsRefusedByValidate) {
  // runs/<name> and its .prev- copy must be creatable: validate said ok
  // and run failed at mkdir after compiling the model.
  const fs::path file = dir_.path() / "long_name.yaml";
  std::ofstream(file) << "name: " << std::string(240, 'n')
                      << "\ntrials: 2\nplant: {model_file: " << ShippedModel()
                      << "}\n";
  const auto validate = RunHbirdArgs({"validate", file.string()});
  EXPECT_EQ(validate.exit_code, 1) << validate.output;
  ASSERT_EQ(Lines(validate.output).size(), 1u) << validate.output;
  EXPECT_TRUE(std::regex_search(
      validate.output,
      std::regex("^hbird: error: " + Escaped(file) +
                 R"(:1:7: name: expected an output directory whose last )"
                 R"(part has at most 223 bytes .*got 240 bytes)")))
      << validate.output;
  const fs::path deep = dir_.path() / "long_directory.yaml";
  std::ofstream(deep) << "trials: 2\nplant: {model_file: " << ShippedModel()
                      << "}\noutput: {directory: " << dir_.path().string()
                      << "/" << std::string(300, 'd') << "/run}\n";
  const auto too_deep = RunHbirdArgs({"validate", deep.string()});
  EXPECT_EQ(too_deep.exit_code, 1) << too_deep.output;
  EXPECT_THAT(
      too_deep.output,
      HasSubstr("output.directory: expected an output directory whose every "
                "part has at most 255 bytes"))
      << too_deep.output;
}

}  // namespace
}  // namespace hbird
