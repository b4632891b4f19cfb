// The learning state reads back bit for bit what was written, and every way
// its fields can disagree with each other is refused with one line naming
// the file and the key.
#include "hbird/rig/learning_state.h"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "tests/support/random_normal.h"
#include "tests/support/temp_dir.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

LearningState TwoTrials(InputSource source) {
  LearningState state;
  state.scenario_sha256 = std::string(64, 'a');
  state.law = "norm-optimal";
  state.law_settings = {{"q", {1, 1, 1}}, {"q_growth", {3}}};
  state.input_from = source;
  state.next_trial = 3;
  state.num_samples = 20;
  state.relative_degrees = {1, 1, 2};
  state.input_nm = testing::RandomNormalVector(60, 1);
  for (unsigned k = 0; k < 2; ++k) {
    LearntTrial trial;
    trial.error_rad = testing::RandomNormalVector(60, 10 + k);
    trial.error_rad[7] = 1e-300;  // subnormal-adjacent values survive too
    trial.error_rad[8] = -0.0;
    trial.error_2norm_rad = ErrorTwoNorms(trial.error_rad);
    trial.log_sha256 = std::string(64, static_cast<char>('a' + k));
    if (source == InputSource::kLog)
      trial.applied_input_nm = testing::RandomNormalVector(60, 20 + k);
    state.trials.push_back(trial);
  }
  return state;
}

// Empty vectors have no data pointer, which memcmp may not be given.
bool SameBits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         (a.size() == 0 ||
          std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0);
}

std::string ErrorOf(const std::string& text) {
  try {
    ParseLearningState(text, "S.json");
  } catch (const LearningStateError& error) {
    return error.what();
  }
  return "(accepted)";
}

// The text of TwoTrials with `from` replaced by `to` (once).
std::string Edited(const std::string& from, const std::string& to,
                   InputSource source = InputSource::kCommanded) {
  std::string text = FormatLearningState(TwoTrials(source));
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(LearningStateTest, RoundTripsBitForBit) {
  for (InputSource source : {InputSource::kCommanded, InputSource::kLog}) {
    const LearningState state = TwoTrials(source);
    testing::TemporaryDirectory dir;
    const std::string path = (dir.path() / "state.json").string();
    WriteLearningState(path, state);
    const LearningState back = ReadLearningState(path);
    EXPECT_EQ(back.scenario_sha256, state.scenario_sha256);
    EXPECT_EQ(back.law, state.law);
    EXPECT_EQ(back.law_settings, state.law_settings);
    EXPECT_EQ(back.input_from, source);
    EXPECT_EQ(back.next_trial, 3);
    EXPECT_EQ(back.relative_degrees, state.relative_degrees);
    EXPECT_TRUE(SameBits(back.input_nm, state.input_nm));
    ASSERT_EQ(back.trials.size(), 2u);
    for (int k = 0; k < 2; ++k) {
      EXPECT_TRUE(
          SameBits(back.trials[k].error_rad, state.trials[k].error_rad));
      EXPECT_TRUE(SameBits(back.trials[k].applied_input_nm,
                           state.trials[k].applied_input_nm));
      EXPECT_EQ(back.trials[k].log_sha256, state.trials[k].log_sha256);
      EXPECT_EQ(back.trials[k].error_2norm_rad,
                state.trials[k].error_2norm_rad);
    }
    EXPECT_EQ(FormatLearningState(back), FormatLearningState(state));
  }
}

TEST(LearningStateTest, FieldsThatDisagreeAreRefusedWithTheKey) {
  // The trial count against the history.
  EXPECT_EQ(ErrorOf(Edited("\"next_trial\": 3", "\"next_trial\": 4")),
            "S.json: next_trial: expected 3 (one more than the 2 trials "
            "recorded), got 4");
  // Sizes against num_samples.
  EXPECT_EQ(ErrorOf(Edited("\"num_samples\": 20", "\"num_samples\": 21")),
            "S.json: input_nm: expected a list of 63 numbers");
  EXPECT_EQ(ErrorOf(Edited("\"input_nm\": [", "\"input_nm\": [0,")),
            "S.json: input_nm: expected a list of 60 numbers");
  EXPECT_EQ(ErrorOf(Edited("\"error_rad\":[", "\"error_rad\":[0,")),
            "S.json: trials[0].error_rad: expected a list of 60 numbers");
  EXPECT_EQ(ErrorOf(Edited("\"relative_degrees\": [1,1,2]",
                           "\"relative_degrees\": [1,1]")),
            "S.json: relative_degrees: expected a list of 3 integers");
  EXPECT_EQ(ErrorOf(Edited("\"relative_degrees\": [1,1,2]",
                           "\"relative_degrees\": [1,1,99]")),
            "S.json: relative_degrees[2]: expected an integer in [0, "
            "num_samples = 20]");
  // The recorded norms against the recorded errors.
  LearningState state = TwoTrials(InputSource::kCommanded);
  const double norm = state.trials[1].error_2norm_rad[1];
  state.trials[1].error_2norm_rad[1] = std::nextafter(norm, 1.0);
  EXPECT_EQ(ErrorOf(FormatLearningState(state)),
            fmt::format("S.json: trials[1].error_2norm_rad: expected the "
                        "2-norms of error_rad ({} for channel 1), got {}",
                        norm, std::nextafter(norm, 1.0)));
  // The applied inputs against the input source.
  EXPECT_EQ(ErrorOf(Edited("\"input_from\": \"commanded\"",
                           "\"input_from\": \"log\"")),
            "S.json: trials[0].applied_input_nm: missing (input_from: log)");
  EXPECT_EQ(ErrorOf(Edited("\"input_from\": \"log\"",
                           "\"input_from\": \"commanded\"", InputSource::kLog)),
            "S.json: trials[0].applied_input_nm: unexpected with input_from: "
            "commanded");
  EXPECT_EQ(ErrorOf(Edited("\"input_from\": \"commanded\"",
                           "\"input_from\": \"measured\"")),
            "S.json: input_from: expected commanded or log, got 'measured'");
}

TEST(LearningStateTest, NumbersAndTextThatAreNotAStateAreOneLine) {
  // A number beyond a double: no raw library exception, the file named.
  EXPECT_EQ(ErrorOf(Edited("\"input_nm\": [", "\"input_nm\": [1e999,")),
            "S.json: a number is out of the range of a double (the state "
            "holds finite numbers only)");
  EXPECT_EQ(ErrorOf(Edited("\"next_trial\": 3",
                           "\"next_trial\": 99999999999999999999")),
            "S.json: next_trial: expected an integer in [1, 1073741824]");
  EXPECT_EQ(ErrorOf(Edited("\"next_trial\": 3", "\"next_trial\": 3.5")),
            "S.json: next_trial: expected an integer in [1, 1073741824]");
  EXPECT_EQ(ErrorOf(Edited("\"input_nm\": [", "\"input_nm\": [\"x\",")),
            "S.json: input_nm: expected a list of 60 numbers");
  EXPECT_EQ(ErrorOf(Edited("\"q_growth\":[3.0]", "\"q_growth\":3.0")),
            "S.json: law_settings.q_growth: expected a list of numbers");
  EXPECT_EQ(ErrorOf("{\"format\": 3}"),
            "S.json: format: expected \"hbird-learning-state\" (is this a "
            "learning state file?)");
  // Cut short anywhere: one line, never accepted.
  const std::string whole = FormatLearningState(TwoTrials(InputSource::kLog));
  for (std::size_t size : {std::size_t{0}, std::size_t{1}, whole.size() / 3,
                           whole.size() / 2, whole.size() - 3}) {
    const std::string message = ErrorOf(whole.substr(0, size));
    EXPECT_EQ(message.rfind("S.json: byte ", 0), 0u) << size << ": " << message;
    EXPECT_THAT(message, Not(HasSubstr("\n")));
  }
  EXPECT_EQ(ErrorOf(Edited("\"version\": 2", "\"version\": 1")),
            "S.json: version: expected 2, got 1 (written by an hbird that did "
            "not keep the history; start a new state file)");
  EXPECT_EQ(ErrorOf(Edited(",\n \"trials\"", ",\n \"trial\"")),
            "S.json: trials: missing");
  EXPECT_EQ(ErrorOf(Edited("\"log_sha256\":\"bbbb", "\"log_sha256\":\"Bbbb")),
            "S.json: trials[1].log_sha256: expected 64 lower-case hex digits");
  EXPECT_EQ(ErrorOf(Edited("\"log_sha256\":\"bbbb", "\"log_sha\":\"bbbb")),
            "S.json: trials[1].log_sha256: missing");
}

}  // namespace
}  // namespace hbird
