// hbird learn driven by hbird's own simulated stand (hbird replay stands in
// for the rig) reproduces the in-process campaign to the bit: the rig
// bridge adds nothing but files. Bad or mismatched logs are refused with one
// line, and no file is overwritten.
#include "hbird/cli/rig_commands.h"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hbird/base/exit_code.h"
#include "hbird/plots/png_check.h"
#include "hbird/rig/learning_state.h"
#include "hbird/rig/rig_files.h"
#include "hbird/rig/state_lock.h"
#include "hbird/scenario/scenario_file.h"
#include "hbird/trial/campaign.h"
#include "hbird/trial/campaign_setup.h"
#include "tests/support/file_text.h"
#include "tests/support/hbird_process.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using ::testing::AnyOf;
using ::testing::HasSubstr;
using ::testing::Not;

namespace fs = std::filesystem;

class RigCommandsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scenario_ = (dir_.path() / "rig.yaml").string();
    std::ofstream(scenario_)
        << "name: rig\ntrials: 4\n"
        << "plant: {model_file: '" << testing::ShippedModelPath() << "'}\n"
        << "timing: {trial_length_s: 2}\n"
        << "reference:\n"
           "  roll: {type: sine, amplitude_rad: 0.05, "
           "start_s: 0.2, period_s: 1.5}\n"
           "  pitch: {type: step, amplitude_rad: 0.03, "
           "start_s: 0.5, taper_s: 0.4}\n"
           "feedback: {enabled: true, kp_nm_per_rad: "
           "[0.2, 0.2, 0.2], kd_nms_per_rad: [0.065, "
           "0.065, 0.085]}\n"
           "controller_model: {source: analytic}\n"
           "law: {name: norm-optimal, settings: {q: [1, "
           "1, 1], r: [1e-4, 1e-4, 1e-4], solver: riccati}}\n";
  }
  std::string Path(const std::string& name) const {
    return (dir_.path() / name).string();
  }
  int Learn(const std::string& log, const std::string& out_file,
            const std::string& input_from = "commanded") {
    LearnOptions options{scenario_, {},       Path("state.json"),
                         log,       out_file, input_from};
    out_.str("");
    err_.str("");
    return LearnCommand(options, testing::BuiltinLaws(), out_, err_);
  }
  int Replay(const std::string& input, const std::string& log) {
    ReplayOptions options{scenario_, {}, input, log, "", 1};
    out_.str("");
    err_.str("");
    return ReplayCommand(options, testing::BuiltinLaws(), out_, err_);
  }

  testing::TemporaryDirectory dir_;
  std::string scenario_;
  std::ostringstream out_, err_;
};

TEST_F(RigCommandsTest, LearnOnTheSimulatedRigEqualsTheCampaign) {
  const CampaignResult campaign =
      RunCampaign(LoadScenarioFile(scenario_, testing::BuiltinLaws()),
                  testing::BuiltinLaws());
  ASSERT_EQ(campaign.trials.size(), 4u);

  ASSERT_EQ(Learn("", Path("input_1.csv")), kExitOk) << err_.str();
  for (int k = 1; k <= 4; ++k) {
    const std::string input = Path(fmt::format("input_{}.csv", k));
    const std::string log = Path(fmt::format("log_{}.csv", k));
    ASSERT_EQ(Replay(input, log), kExitOk) << err_.str();
    ASSERT_EQ(Learn(log, Path(fmt::format("input_{}.csv", k + 1))), kExitOk)
        << err_.str();
  }
  const LearningState state = ReadLearningState(Path("state.json"));
  EXPECT_EQ(state.next_trial, 5);
  ASSERT_EQ(state.trials.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    for (int c = 0; c < 3; ++c) {
      // Bit for bit: the files carry every double exactly.
      EXPECT_EQ(state.trials[k].error_2norm_rad[c],
                campaign.trials[k].error_2norm[c])
          << "trial " << k + 1 << " channel " << c;
    }
  }
  // And learning worked: the last error is well below the first.
  EXPECT_LT(state.trials[3].error_2norm_rad[0],
            0.1 * state.trials[0].error_2norm_rad[0]);
}

TEST_F(RigCommandsTest, ReplayComparesAMeasuredTrialAndPlotsIt) {
  ASSERT_EQ(Learn("", Path("input_1.csv")), kExitOk) << err_.str();
  ASSERT_EQ(Replay(Path("input_1.csv"), Path("log_1.csv")), kExitOk);
  // The "measured" trial is the twin's own: the two agree exactly.
  ReplayOptions options{scenario_,           {},
                        Path("input_1.csv"), Path("sim_1.csv"),
                        Path("log_1.csv"),   1};
  out_.str("");
  ASSERT_EQ(ReplayCommand(options, testing::BuiltinLaws(), out_, err_), kExitOk)
      << err_.str();
  EXPECT_THAT(out_.str(),
              HasSubstr("measured - simulated: 2-norm roll 0.000000e+00 "
                        "pitch 0.000000e+00 yaw 0.000000e+00 rad"))
      << out_.str();
  const std::string plot = Path("sim_1_compare.png");
  EXPECT_EQ(PngDefect(plot), "") << plot;
  // A second comparison into the same name is refused before it flies.
  fs::remove(Path("sim_1.csv"));
  EXPECT_EQ(ReplayCommand(options, testing::BuiltinLaws(), out_, err_),
            kExitBadInput);
  EXPECT_THAT(err_.str(), HasSubstr("sim_1_compare.png: the file exists"))
      << err_.str();
  EXPECT_FALSE(fs::exists(Path("sim_1.csv")));
}

TEST_F(RigCommandsTest, RefusesToOverwriteAndToLearnFromAnotherTrial) {
  ASSERT_EQ(Learn("", Path("input_1.csv")), kExitOk);
  const std::string first_input = testing::FileText(Path("input_1.csv"));
  // Starting again over the same state, or writing over an input: refused.
  EXPECT_EQ(Learn("", Path("input_1b.csv")), kExitBadInput);
  EXPECT_THAT(err_.str(), HasSubstr("a campaign has started already"));
  EXPECT_EQ(Learn("", Path("input_1.csv")), kExitBadInput);
  EXPECT_THAT(err_.str(), HasSubstr("a campaign has started already"));
  EXPECT_EQ(testing::FileText(Path("input_1.csv")), first_input);

  // Trial 1 flown, learnt; then the same log again is the wrong trial (its
  // torque is not trial 2's input).
  ASSERT_EQ(Replay(Path("input_1.csv"), Path("log_1.csv")), kExitOk);
  ASSERT_EQ(Learn(Path("log_1.csv"), Path("input_2.csv")), kExitOk);
  const std::string state_text = testing::FileText(Path("state.json"));
  EXPECT_EQ(Learn(Path("log_1.csv"), Path("input_3.csv")), kExitBadInput);
  EXPECT_THAT(err_.str(), HasSubstr("already learnt from as trial 1 (the same "
                                    "bytes); give the log of trial 2"))
      << err_.str();
  // A copy of it with one more comment line: caught by its torque.
  std::ofstream(Path("log_1b.csv")) << "# copied\n"
                                    << testing::FileText(Path("log_1.csv"));
  EXPECT_EQ(Learn(Path("log_1b.csv"), Path("input_3.csv")), kExitBadInput);
  EXPECT_THAT(err_.str(),
              HasSubstr("differs from the input hbird gave for trial 2"))
      << err_.str();
  EXPECT_FALSE(fs::exists(Path("input_3.csv")));
  EXPECT_EQ(testing::FileText(Path("state.json")), state_text);  // untouched

  // Learning trial 2 into an existing file of other contents: refused.
  ASSERT_EQ(Replay(Path("input_2.csv"), Path("log_2.csv")), kExitOk);
  EXPECT_EQ(Learn(Path("log_2.csv"), Path("input_1.csv")), kExitBadInput);
  EXPECT_THAT(err_.str(),
              HasSubstr("--out " + Path("input_1.csv") + ": the file exists"))
      << err_.str();
  EXPECT_EQ(testing::FileText(Path("input_1.csv")), first_input);
  EXPECT_EQ(testing::FileText(Path("state.json")), state_text);
}

TEST_F(RigCommandsTest, TruncatedLogIsOneLineAndChangesNothing) {
  ASSERT_EQ(Learn("", Path("input_1.csv")), kExitOk);
  ASSERT_EQ(Replay(Path("input_1.csv"), Path("log_1.csv")), kExitOk);
  std::string text = testing::FileText(Path("log_1.csv"));
  text.resize(text.size() / 2);
  text.resize(text.rfind('\n') + 1);  // cut at a line boundary
  std::ofstream(Path("cut.csv")) << text;
  const std::string state_text = testing::FileText(Path("state.json"));
  EXPECT_EQ(Learn(Path("cut.csv"), Path("input_2.csv")), kExitBadInput);
  EXPECT_THAT(err_.str(), HasSubstr("expected at least 201 rows"))
      << err_.str();
  const std::string message = err_.str();
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
  EXPECT_FALSE(fs::exists(Path("input_2.csv")));
  EXPECT_EQ(testing::FileText(Path("state.json")), state_text);
}

// The README's case: a log cut inside its last cell, with no final newline,
// still parsed (the cell was a shorter number) and was learnt from.
TEST_F(RigCommandsTest, LogCutInsideItsLastCellChangesNothing) {
  ASSERT_EQ(Learn("", Path("input_1.csv")), kExitOk);
  ASSERT_EQ(Replay(Path("input_1.csv"), Path("log_1.csv")), kExitOk);
  ASSERT_EQ(Learn(Path("log_1.csv"), Path("input_2.csv")), kExitOk);
  ASSERT_EQ(Replay(Path("input_2.csv"), Path("log_2.csv")), kExitOk);
  std::string text = testing::FileText(Path("log_2.csv"));
  text.resize(text.size() - 4);  // the newline and three digits of a cell
  std::ofstream(Path("cut.csv")) << text;
  const std::string state_text = testing::FileText(Path("state.json"));
  EXPECT_EQ(Learn(Path("cut.csv"), Path("input_3.csv")), kExitBadInput);
  EXPECT_THAT(err_.str(), HasSubstr(Path("cut.csv") + ":"));
  EXPECT_THAT(err_.str(), HasSubstr("the last line has no newline"))
      << err_.str();
  const std::string message = err_.str();
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
  EXPECT_FALSE(fs::exists(Path("input_3.csv")));
  EXPECT_EQ(testing::FileText(Path("state.json")), state_text);
}

// While one learn holds the state, another is refused at once with a line
// naming the holder, and writes nothing.
TEST_F(RigCommandsTest, ASecondLearnOnAHeldStateIsRefusedNamingTheHolder) {
  ASSERT_EQ(Learn("", Path("input_1.csv")), kExitOk);
  ASSERT_EQ(Replay(Path("input_1.csv"), Path("log_1.csv")), kExitOk);
  const std::string state_text = testing::FileText(Path("state.json"));
  {
    const StateLock holder(Path("state.json"));
    EXPECT_EQ(Learn(Path("log_1.csv"), Path("input_2.csv")),
              kExitRuntimeFailure);
    EXPECT_THAT(err_.str(),
                HasSubstr(fmt::format("--state {}: in use by pid {} (",
                                      Path("state.json"), ::getpid())))
        << err_.str();
    EXPECT_FALSE(fs::exists(Path("input_2.csv")));
    EXPECT_EQ(testing::FileText(Path("state.json")), state_text);
  }
  EXPECT_EQ(Learn(Path("log_1.csv"), Path("input_2.csv")), kExitOk)
      << err_.str();
}

// Two learn processes started together on one state: exactly one learns
// the trial, and the state's next input is the one in the file it wrote.
TEST_F(RigCommandsTest, TwoConcurrentLearnsLeaveOneConsistentPair) {
  ASSERT_EQ(Learn("", Path("input_1.csv")), kExitOk);
  ASSERT_EQ(Replay(Path("input_1.csv"), Path("log_1.csv")), kExitOk);
  const auto args = [&](const std::string& out) {
    return std::vector<std::string>{
        "learn", scenario_,         "--state", Path("state.json"),
        "--log", Path("log_1.csv"), "--out",   Path(out)};
  };
  testing::HbirdProcess a(args("input_2a.csv"));
  testing::HbirdProcess b(args("input_2b.csv"));
  const testing::ProcessResult ra = a.Wait();
  const testing::ProcessResult rb = b.Wait();
  ASSERT_EQ((ra.exit_code == 0) + (rb.exit_code == 0), 1) << ra.output << "\n"
                                                          << rb.output;
  const testing::ProcessResult& loser = ra.exit_code == 0 ? rb : ra;
  // Refused either while the winner held the state, or after it, because
  // the log has then been learnt.
  EXPECT_THAT(loser.output, AnyOf(HasSubstr(": in use by "),
                                  HasSubstr("already learnt from as trial 1")));
  const std::string written =
      Path(ra.exit_code == 0 ? "input_2a.csv" : "input_2b.csv");
  EXPECT_FALSE(
      fs::exists(Path(ra.exit_code == 0 ? "input_2b.csv" : "input_2a.csv")));
  const LearningState state = ReadLearningState(Path("state.json"));
  EXPECT_EQ(state.next_trial, 2);
  const CampaignSetup setup =
      PrepareCampaign(LoadScenarioFile(scenario_, testing::BuiltinLaws()));
  EXPECT_TRUE(ReadRigInput(written, 0.01, setup.rows) ==
              TorqueRows(state.input_nm, setup.num_samples, setup.rows, 0));
}

// A learn that wrote its input but died before the state: running the same
// command again finds that input in --out and completes the pair.
TEST_F(RigCommandsTest, AnInterruptedPairIsCompletedByTheSameCommand) {
  ASSERT_EQ(Learn("", Path("input_1.csv")), kExitOk);
  ASSERT_EQ(Replay(Path("input_1.csv"), Path("log_1.csv")), kExitOk);
  const std::string old_state = testing::FileText(Path("state.json"));
  ASSERT_EQ(Learn(Path("log_1.csv"), Path("input_2.csv")), kExitOk);
  const std::string new_state = testing::FileText(Path("state.json"));
  const std::string input = testing::FileText(Path("input_2.csv"));
  std::ofstream(Path("state.json"), std::ios::trunc) << old_state;  // "died"
  EXPECT_EQ(Learn(Path("log_1.csv"), Path("input_2.csv")), kExitOk)
      << err_.str();
  EXPECT_THAT(err_.str(), HasSubstr("already holds this input"));
  EXPECT_EQ(testing::FileText(Path("state.json")), new_state);
  EXPECT_EQ(testing::FileText(Path("input_2.csv")), input);
  // The first call too (no state yet, its zero input written).
  fs::remove(Path("state.json"));
  EXPECT_EQ(Learn("", Path("input_1.csv")), kExitOk) << err_.str();
  EXPECT_EQ(ReadLearningState(Path("state.json")).next_trial, 1);
}

// Fields that are each well-formed but do not belong together, or to this
// scenario, are refused with the key; the state is never changed.
TEST_F(RigCommandsTest, AStateThatIsNotThisCampaignsIsRefusedWithTheKey) {
  ASSERT_EQ(Learn("", Path("input_1.csv")), kExitOk);
  ASSERT_EQ(Replay(Path("input_1.csv"), Path("log_1.csv")), kExitOk);
  ASSERT_EQ(Learn(Path("log_1.csv"), Path("input_2.csv")), kExitOk);
  ASSERT_EQ(Replay(Path("input_2.csv"), Path("log_2.csv")), kExitOk);
  const LearningState good = ReadLearningState(Path("state.json"));
  const auto refused = [&](LearningState state, const std::string& expected) {
    WriteLearningState(Path("state.json"), state);
    const std::string text = testing::FileText(Path("state.json"));
    EXPECT_EQ(Learn(Path("log_2.csv"), Path("input_3.csv")), kExitBadInput);
    EXPECT_THAT(err_.str(), HasSubstr(expected)) << err_.str();
    const std::string message = err_.str();
    EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
    EXPECT_FALSE(fs::exists(Path("input_3.csv")));
    EXPECT_EQ(testing::FileText(Path("state.json")), text);
  };
  const std::string where = "--state " + Path("state.json") + ": ";
  LearningState state = good;
  state.law_settings["r"] = {1e-3, 1e-4, 1e-4};
  refused(state, where +
                     "law_settings.r: 0.001, 0.0001, 0.0001 there, "
                     "0.0001, 0.0001, 0.0001 in");
  state = good;
  state.law = "gradient";
  refused(state, where + "law: gradient there, norm-optimal in");
  state = good;
  state.input_from = InputSource::kLog;
  for (LearntTrial& trial : state.trials) {
    trial.applied_input_nm = Eigen::VectorXd::Zero(trial.error_rad.size());
  }
  refused(state, where + "input_from: log there, --input-from commanded in");
  state = good;
  state.scenario_sha256 = std::string(64, '0');
  refused(state, where + "scenario_sha256: 000000000000 there");
  // Consistent in itself, but not what the law learns from its history: an
  // input edited, or an error edited together with its norm.
  state = good;
  state.input_nm[17] += 1e-12;
  refused(state, Path("state.json") +
                     ": input_nm: the norm-optimal law replayed over the 1 "
                     "recorded trials gives another input");
  state = good;
  Eigen::Index largest = 0;
  state.trials[0].error_rad.cwiseAbs().maxCoeff(&largest);
  state.trials[0].error_rad[largest] *= 1.001;
  state.trials[0].error_2norm_rad = ErrorTwoNorms(state.trials[0].error_rad);
  refused(state, ": input_nm: the norm-optimal law replayed");
  // A number beyond a double, and a cut file: one line naming the file.
  std::string text = testing::FileText(Path("state.json"));
  WriteLearningState(Path("state.json"), good);
  text = testing::FileText(Path("state.json"));
  text.replace(text.find("\"input_nm\": [") + 13, 0, "1e999,");
  std::ofstream(Path("state.json"), std::ios::trunc) << text;
  EXPECT_EQ(Learn(Path("log_2.csv"), Path("input_3.csv")), kExitBadInput);
  EXPECT_THAT(err_.str(),
              HasSubstr(Path("state.json") +
                        ": a number is out of the range of a double"))
      << err_.str();
  EXPECT_THAT(err_.str(), Not(HasSubstr("json.exception")));
}

TEST_F(RigCommandsTest, EventsAreRefusedByLearnAndReplay) {
  std::ofstream(scenario_, std::ios::app)
      << "events:\n  - {name: gust, from_trial: 2, set: "
         "{perturbation.mass_scale: 1.1}}\n";
  EXPECT_EQ(Learn("", Path("input_1.csv")), kExitBadInput);
  EXPECT_THAT(
      err_.str(),
      HasSubstr(scenario_ + ": events: hbird learn does not follow events"))
      << err_.str();
  EXPECT_FALSE(fs::exists(Path("state.json")));
  EXPECT_FALSE(fs::exists(Path("input_1.csv")));
}

// --input-from log: the law is given the torque the rig applied (here a
// rig that saturates trial 2's roll torque at half its peak) instead of the
// commanded one; the next input is the law's update from that pair.
TEST_F(RigCommandsTest, InputFromLogLearnsFromTheAppliedTorque) {
  ASSERT_EQ(Learn("", Path("input_1.csv"), "log"), kExitOk);
  ASSERT_EQ(Replay(Path("input_1.csv"), Path("log_1.csv")), kExitOk);
  ASSERT_EQ(Learn(Path("log_1.csv"), Path("input_2.csv"), "log"), kExitOk)
      << err_.str();
  // A campaign fixed to one source cannot switch.
  EXPECT_EQ(Learn(Path("log_1.csv"), Path("input_2x.csv")), kExitBadInput);
  EXPECT_THAT(err_.str(),
              HasSubstr("input_from: log there, --input-from commanded"))
      << err_.str();

  const Scenario scenario = LoadScenarioFile(scenario_, testing::BuiltinLaws());
  const CampaignSetup setup = PrepareCampaign(scenario);
  Eigen::MatrixXd applied = ReadRigInput(Path("input_2.csv"), 0.01, setup.rows);
  const double limit = 0.5 * applied.col(0).cwiseAbs().maxCoeff();
  ASSERT_GT(limit, 0.0);
  applied.col(0) = applied.col(0).cwiseMax(-limit).cwiseMin(limit);
  // The saturating rig flies the clipped torque and logs it.
  const Eigen::MatrixXd controls = Eigen::MatrixXd::Zero(setup.rows, 4);
  std::ofstream(Path("clipped_2.csv"))
      << FormatRigInput(0.01, applied, controls);
  ASSERT_EQ(Replay(Path("clipped_2.csv"), Path("log_2.csv")), kExitOk);
  // Commanded learning refuses such a log; learning from the log notes it.
  ASSERT_EQ(Learn(Path("log_2.csv"), Path("input_3.csv"), "log"), kExitOk)
      << err_.str();
  EXPECT_THAT(err_.str(),
              HasSubstr("the applied torque differs from the input given "
                        "for trial 2 by up to"))
      << err_.str();

  // Independently: the law (memoryless here: fixed Q) updated from the
  // applied input and the error the log shows.
  const RigLog log = ReadRigLog(Path("log_2.csv"), 0.01, setup.rows);
  Eigen::VectorXd u(3 * setup.num_samples);
  for (int n = 0; n < setup.num_samples; ++n) {
    u.segment<3>(3 * n) = applied.row(n).transpose();
  }
  const auto law = testing::BuiltinLaws().Create(scenario.law.name,
                                                 scenario.law.settings, 3);
  law->Reset(*setup.lifted);
  const Eigen::VectorXd expected =
      law->Update(u, setup.lifted_reference - setup.Lift(log.angles_rad));
  EXPECT_TRUE(ReadRigInput(Path("input_3.csv"), 0.01, setup.rows) ==
              TorqueRows(expected, setup.num_samples, setup.rows, 0));
  const LearningState state = ReadLearningState(Path("state.json"));
  ASSERT_EQ(state.trials.size(), 2u);
  EXPECT_TRUE(state.trials[1].applied_input_nm == u);
}

}  // namespace
}  // namespace hbird
