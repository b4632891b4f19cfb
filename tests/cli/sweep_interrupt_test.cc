// An interrupted sweep (SIGINT, as Ctrl-C sends it) stops between cases,
// keeps what it finished, and prints the exact command that resumes it;
// that command then runs only the rest. Its stderr goes to a file, as a
// log would capture it: no progress bar is drawn there.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "hbird/base/shell_quote.h"
#include "tests/support/hbird_process.h"
#include "tests/support/temp_dir.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

namespace fs = std::filesystem;

class SweepInterruptTest : public ::testing::Test {
 protected:
  testing::TemporaryDirectory temp_dir_{"hbird_interrupt_"};
  const fs::path root_ = temp_dir_.path();
};

int CaseFiles(const fs::path& directory) {
  if (!fs::is_directory(directory)) return 0;
  int count = 0;
  for (const auto& entry : fs::directory_iterator(directory)) {
    count += entry.path().extension() == ".json";
  }
  return count;
}

TEST_F(SweepInterruptTest, SigintStopsBetweenCasesAndTheResumeLineFinishes) {
  constexpr int kCases = 24;
  const fs::path file = root_ / "sweep.yaml";
  // Cases short enough for the instrumented tree (a case there is ~10x
  // slower), many enough that SIGINT comes before the last.
  std::ofstream(file) << "name: interrupt\ntrials: 1\nplant: {model_file: "
                      << HBIRD_SOURCE_DIR
                      << "/models/hummingbird_stand.xml}\n"
                         "timing: {trial_length_s: 0.5}\n"
                         "sweep:\n  grid:\n    perturbation.mass_scale: "
                         "{linspace: [0.8, 1.2, "
                      << kCases << "]}\n";
  const fs::path out = root_ / "out";
  const std::vector<std::string> arguments = {"sweep", file.string(), "-j", "1",
                                              "--out", out.string()};
  testing::HbirdProcess sweep(arguments);
  ASSERT_GT(sweep.pid(), 0);
  // Interrupt once the first case is written.
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (CaseFiles(out / "cases") == 0 &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_EQ(kill(sweep.pid(), SIGINT), 0);
  const testing::ProcessResult result = sweep.Wait();
  const int finished = CaseFiles(out / "cases");
  if (finished == kCases) GTEST_SKIP() << "the sweep finished before SIGINT";
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_THAT(result.output, HasSubstr("hbird: SIGINT: no new case starts"))
      << result.output;
  std::vector<std::string> resume = {HBIRD_TEST_BINARY};
  resume.insert(resume.end(), arguments.begin(), arguments.end());
  resume.push_back("--resume");
  EXPECT_THAT(result.output,
              HasSubstr(fmt::format(
                  "hbird: error: sweep interrupted by SIGINT after {} of {} "
                  "case(s) to run; resume with: {}\n",
                  finished, kCases, ShellCommand(resume))))
      << result.output;
  // The table of the finished cases is written.
  EXPECT_TRUE(fs::exists(out / "sweep.csv"));
  // A log gets plain progress lines, never a bar or a carriage return.
  EXPECT_THAT(result.output, HasSubstr(" cases (")) << result.output;
  EXPECT_THAT(result.output, Not(HasSubstr("\r")));
  EXPECT_THAT(result.output, Not(HasSubstr("[#"))) << result.output;

  // The printed command (without the program) resumes: only the rest run.
  const testing::ProcessResult resumed = testing::RunHbirdArgs(
      std::vector<std::string>(resume.begin() + 1, resume.end()));
  EXPECT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_THAT(resumed.output,
              HasSubstr(fmt::format("{} to run, {} already done",
                                    kCases - finished, finished)))
      << resumed.output;
  EXPECT_EQ(CaseFiles(out / "cases"), kCases);
}

}  // namespace
}  // namespace hbird
