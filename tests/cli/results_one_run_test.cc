// Results are one run's (issue 23), end to end on the built binary: a rerun
// moves aside everything the earlier run wrote (report, .mat, plots,
// videos, leftovers) and nothing of the user's; every writer takes the
// directory's lock; nothing is written through a link planted under one of
// hbird's names; a write that fails exits non-zero and leaves no older file
// that could be taken for the new one; a trial MuJoCo warned about is
// divergence.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "hbird/base/directory_lock.h"
#include "hbird/output/previous_results.h"
#include "tests/support/file_text.h"
#include "tests/support/hbird_process.h"
#include "tests/support/temp_dir.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

namespace fs = std::filesystem;
using testing::RunHbirdArgs;

std::size_t Lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

class ResultsOneRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = temp_.path();
    out_ = root_ / "run";
    scenario_ = root_ / "s.yaml";
    std::ofstream(scenario_)
        << "name: one_run\ntrials: 2\nplant: {model_file: " << HBIRD_SOURCE_DIR
        << "/models/hummingbird_stand.xml}\n"
           "timing: {trial_length_s: 0.5}\n";
    victim_ = root_ / "victim";
    std::ofstream(victim_) << "precious\n";
  }

  std::vector<fs::path> PrevDirectories() const {
    std::vector<fs::path> found;
    for (const auto& entry : fs::directory_iterator(root_)) {
      if (entry.path().filename().string().starts_with("run.prev-")) {
        found.push_back(entry.path());
      }
    }
    return found;
  }

  std::vector<std::string> Run(std::vector<std::string> extra) const {
    std::vector<std::string> args = {"run", scenario_.string(), "-q", "--out",
                                     out_.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  }

  ::hbird::testing::TemporaryDirectory temp_{"hbird_one_run_"};
  fs::path root_, out_, scenario_, victim_;
};

TEST_F(ResultsOneRunTest, ARerunMovesAsideEverythingTheEarlierRunWrote) {
  // Plots, report.html, run.mat, a video, a still.
  auto result = RunHbirdArgs(Run({"--mat"}));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  result = RunHbirdArgs(
      {"render", out_.string(), "--trials", "2", "--layout", "single"});
  ASSERT_EQ(result.exit_code, 0) << result.output;
  result = RunHbirdArgs({"render", out_.string(), "--trials", "1", "--layout",
                         "single", "--still", "0.25"});
  ASSERT_EQ(result.exit_code, 0) << result.output;
  // Every file hbird wrote is one of its names (so the table and the
  // writers agree), the lock file apart.
  std::vector<std::string> written;
  for (const auto& entry : fs::directory_iterator(out_)) {
    const std::string name = entry.path().filename().string();
    written.push_back(name);
    if (name == kLockFileName) continue;
    EXPECT_TRUE(std::regex_match(name, RunResultNames())) << name;
  }
  for (const char* name : {"report.html", "run.mat", "convergence.png",
                           "trial_002.mp4", "summary.json"}) {
    EXPECT_TRUE(fs::exists(out_ / name)) << name;
  }
  // A crashed writer's leftovers, and the user's own files.
  std::ofstream(out_ / "report.html.tmp.99999.0123456789abcdef") << "half";
  fs::create_directory(out_ / ".hbird-work-Ab12Cd");
  std::ofstream(out_ / ".hbird-work-Ab12Cd" / "video.mp4") << "half";
  std::ofstream(out_ / "notes.txt") << "mine\n";
  std::ofstream(out_ / "my_report.html") << "mine\n";
  const std::string first_report = testing::FileText(out_ / "report.html");

  // Without plots, without --mat: nothing of the first run may stay.
  result = RunHbirdArgs(Run({"--no-plots", "--set", "trials=1"}));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const std::vector<fs::path> kept = PrevDirectories();
  ASSERT_EQ(kept.size(), 1u);
  // Said even under -q: the user must learn where their results went.
  EXPECT_THAT(result.output, HasSubstr("were moved to "));
  EXPECT_THAT(result.output, HasSubstr(kept[0].filename().string()));
  for (const std::string& name : written) {
    if (name == kLockFileName) continue;
    EXPECT_TRUE(fs::exists(kept[0] / name)) << name << " not kept";
  }
  EXPECT_EQ(testing::FileText(kept[0] / "report.html"), first_report);
  EXPECT_TRUE(fs::exists(kept[0] / "report.html.tmp.99999.0123456789abcdef"));
  EXPECT_TRUE(fs::exists(kept[0] / ".hbird-work-Ab12Cd" / "video.mp4"));
  for (const char* name :
       {"run.mat", "convergence.png", "tracking.png", "input.png",
        "trial_002.mp4", "trial_002.csv",
        "report.html.tmp.99999.0123456789abcdef", ".hbird-work-Ab12Cd"}) {
    EXPECT_FALSE(fs::exists(out_ / name)) << name << " left beside the rerun";
  }
  // The rerun's own report describes one trial.
  ASSERT_TRUE(fs::exists(out_ / "report.html"));
  EXPECT_NE(testing::FileText(out_ / "report.html"), first_report);
  // The user's files stay, and are not copied aside.
  EXPECT_EQ(testing::FileText(out_ / "notes.txt"), "mine\n");
  EXPECT_EQ(testing::FileText(out_ / "my_report.html"), "mine\n");
  EXPECT_FALSE(fs::exists(kept[0] / "notes.txt"));
}

TEST_F(ResultsOneRunTest, ReportAndMatTakeTheDirectoryLock) {
  ASSERT_EQ(RunHbirdArgs(Run({"--no-plots"})).exit_code, 0);
  ASSERT_FALSE(fs::exists(out_ / "run.mat"));
  const std::string report = testing::FileText(out_ / "report.html");
  // This test process holds the directory, as a running hbird would.
  const DirectoryLock held(out_.string());
  const std::string holder = "in use by pid " + std::to_string(getpid());
  const auto result = RunHbirdArgs({"report", out_.string(), "--mat"});
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_THAT(result.output, HasSubstr(holder)) << result.output;
  EXPECT_EQ(Lines(result.output), 1u) << result.output;
  EXPECT_FALSE(fs::exists(out_ / "run.mat"));
  EXPECT_EQ(testing::FileText(out_ / "report.html"), report);
  for (const auto& entry : fs::directory_iterator(out_)) {
    const std::string name = entry.path().filename().string();
    EXPECT_THAT(name, Not(HasSubstr(".hbird-work-"))) << name;
    EXPECT_THAT(name, Not(HasSubstr(".partial"))) << name;
  }
}

TEST_F(ResultsOneRunTest, NothingIsWrittenThroughALinkPlantedInARunDirectory) {
  ASSERT_EQ(RunHbirdArgs(Run({"--no-plots"})).exit_code, 0);
  // report.html and run.mat planted as links to another file.
  for (const char* name : {"report.html", "run.mat"}) {
    fs::remove(out_ / name);
    fs::create_symlink(victim_, out_ / name);
    const auto result = RunHbirdArgs({"report", out_.string(), "--mat"});
    EXPECT_EQ(result.exit_code, 2) << name << ": " << result.output;
    // One error line, naming the link.
    const std::size_t error = result.output.find("hbird: error: ");
    ASSERT_NE(error, std::string::npos) << result.output;
    EXPECT_EQ(Lines(result.output.substr(error)), 1u) << result.output;
    EXPECT_THAT(result.output, HasSubstr("'" + (out_ / name).string() +
                                         "': it is a symbolic link"))
        << result.output;
    EXPECT_EQ(testing::FileText(victim_), "precious\n");
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(out_ / name)));
    fs::remove(out_ / name);
  }
  // The lock file as a hard link to another file: the holder line would
  // truncate it.
  fs::remove(out_ / kLockFileName);
  fs::create_hard_link(victim_, out_ / kLockFileName);
  const auto result = RunHbirdArgs(Run({"--no-plots"}));
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_THAT(result.output, HasSubstr("not a plain file of its own"))
      << result.output;
  EXPECT_EQ(testing::FileText(victim_), "precious\n");
}

// `hbird ARGUMENTS` whose writes fail with EFBIG past `kib` KiB per file
// (RLIMIT_FSIZE through util-linux prlimit, SIGXFSZ ignored so write()
// returns the error): a full disk without root or a small file system.
testing::ProcessResult RunWithFileSizeLimit(int kib,
                                            const std::string& arguments) {
  // prlimit counts bytes (a shell's ulimit -f counts 512- or 1024-byte
  // blocks, depending on the shell).
  const std::string command = "sh -c \"trap '' XFSZ; exec prlimit --fsize=" +
                              std::to_string(kib * 1024) + " '" +
                              HBIRD_TEST_BINARY + "' " + arguments + "\" 2>&1";
  testing::ProcessResult result;
  std::FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[4096];
  std::size_t count = 0;
  while ((count = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) {
    result.output.append(buffer, count);
  }
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

TEST_F(ResultsOneRunTest, AFailedWriteExitsNonZeroAndLeavesNoOlderFile) {
  ASSERT_EQ(RunHbirdArgs(Run({"--mat"})).exit_code, 0);
  ASSERT_TRUE(fs::exists(out_ / "report.html"));
  // The rerun writes small files only (no time series, no plots: each
  // under 4 KiB); its report.html (tables and the resolved scenario, about
  // 7 KiB) does not fit.
  constexpr int kLimitKib = 4;
  const testing::ProcessResult rerun = RunWithFileSizeLimit(
      kLimitKib, "run '" + scenario_.string() + "' -q --no-plots --set " +
                     "output.time_series=false --out '" + out_.string() + "'");
  EXPECT_EQ(rerun.exit_code, 2) << rerun.output;
  EXPECT_THAT(rerun.output, HasSubstr("report.html")) << rerun.output;
  EXPECT_THAT(rerun.output, HasSubstr("File too large")) << rerun.output;
  // The new run's results are there and whole; no report, .mat or trial
  // file of the earlier run beside them (they are in the .prev directory).
  const std::string summary = testing::FileText(out_ / "summary.json");
  EXPECT_THAT(summary, HasSubstr("\"finished\": true")) << summary;
  EXPECT_LT(summary.size(), kLimitKib * 1024u);
  EXPECT_FALSE(fs::exists(out_ / "trial_001.csv"));
  EXPECT_FALSE(fs::exists(out_ / "report.html"));
  EXPECT_FALSE(fs::exists(out_ / "run.mat"));
  ASSERT_EQ(PrevDirectories().size(), 1u);
  EXPECT_TRUE(fs::exists(PrevDirectories()[0] / "report.html"));
  for (const auto& entry : fs::directory_iterator(out_)) {
    const std::string name = entry.path().filename().string();
    EXPECT_THAT(name, Not(HasSubstr(".tmp"))) << name;
    EXPECT_THAT(name, Not(HasSubstr(".hbird-"))) << name;
  }

  // `hbird report` on a directory whose report is older: the failed
  // rewrite keeps it as report.html.stale, never as report.html.
  ASSERT_EQ(RunHbirdArgs({"report", out_.string()}).exit_code, 0);
  const std::string older = testing::FileText(out_ / "report.html");
  const testing::ProcessResult failed =
      RunWithFileSizeLimit(1, "report '" + out_.string() + "'");
  EXPECT_EQ(failed.exit_code, 2) << failed.output;
  EXPECT_EQ(Lines(failed.output), 1u) << failed.output;
  EXPECT_THAT(failed.output, HasSubstr("report.html.stale")) << failed.output;
  EXPECT_FALSE(fs::exists(out_ / "report.html"));
  EXPECT_EQ(testing::FileText(out_ / "report.html.stale"), older);
}

TEST_F(ResultsOneRunTest, ATrialMujocoWarnedAboutIsDivergence) {
  // A user's model whose stand joint is a spring far too stiff for the
  // physics step: the first tilt (the initial scatter) makes MuJoCo find
  // the state "huge", warn and reset the stand.
  std::ifstream in(std::string(HBIRD_SOURCE_DIR) +
                   "/models/hummingbird_stand.xml");
  std::string model((std::istreambuf_iterator<char>(in)), {});
  const std::string joint = "type=\"ball\" damping=\"0\"";
  ASSERT_THAT(model, HasSubstr(joint));
  model.replace(model.find(joint), joint.size(),
                "type=\"ball\" stiffness=\"1e18\" damping=\"0\"");
  std::ofstream(root_ / "stiff.xml") << model;
  const auto result = RunHbirdArgs(
      Run({"--no-plots", "--set",
           "plant.model_file=" + (root_ / "stiff.xml").string(), "--set",
           "stand.initial_angle_std_rad=0.01", "--set",
           // The law's model from the paper's equations, not the spring.
           "controller_model.source=analytic"}));
  EXPECT_EQ(result.exit_code, 3) << result.output;  // kExitDiverged
  EXPECT_THAT(result.output, HasSubstr("MuJoCo warned mjWARN_"))
      << result.output;
  const std::string summary = testing::FileText(out_ / "summary.json");
  EXPECT_THAT(summary, HasSubstr("\"diverged\": true")) << summary;
  EXPECT_THAT(summary, HasSubstr("\"mujoco_warning\"")) << summary;
  EXPECT_THAT(summary, HasSubstr("\"name\": \"mjWARN_")) << summary;
}

TEST_F(ResultsOneRunTest, AHugeInitialRateIsRefusedWhenRead) {
  // 1e300 rad/s once reached MuJoCo (which warned and reset); it is no
  // scatter about rest, so the file is refused naming the key.
  const auto result = RunHbirdArgs(
      Run({"--no-plots", "--set", "stand.initial_rate_std_radps=1e300"}));
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_THAT(result.output,
              HasSubstr("stand.initial_rate_std_radps=1e300: expected "
                        "a number in [0, 100] rad/s"))
      << result.output;
  EXPECT_FALSE(fs::exists(out_ / "summary.json"));
}

}  // namespace
}  // namespace hbird
