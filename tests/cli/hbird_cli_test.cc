// End-to-end checks of the `hbird` executable (exit codes and messages).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "hbird/base/version.h"
#include "tests/support/hbird_process.h"
#include "tests/support/temp_dir.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

namespace fs = std::filesystem;

using Result = testing::ProcessResult;
using testing::RunHbirdShell;

class HbirdCliTest : public ::testing::Test {
 protected:
  testing::TemporaryDirectory temp_dir_{"hbird_cli_"};
  const fs::path root_ = temp_dir_.path();
};

TEST_F(HbirdCliTest, ValidateMalformedScenarioExitsOneWithLocatedMessage) {
  const std::string path = (root_ / "bad.yaml").string();
  std::ofstream(path) << "name: bad\ntiming:\n  sample_period_s: 0.01\n"
                         "  trial_lenght_s: 2\n";
  const Result result = RunHbirdShell("validate '" + path + "'");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(result.output,
            "hbird: error: " + path +
                ":4:3: timing.trial_lenght_s: unknown key 'trial_lenght_s' "
                "(did you mean 'trial_length_s'?)\n");
}

TEST_F(HbirdCliTest, ValidateShippedModelScenarioIsOk) {
  const std::string path = (root_ / "good.yaml").string();
  std::ofstream(path) << "plant: {model_file: '" << HBIRD_SOURCE_DIR
                      << "/models/hummingbird_stand.xml'}\ntrials: 3\n";
  const Result result = RunHbirdShell(
      "validate '" + path + "' --set trials=5 --set law.name=gradient");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_EQ(result.output.rfind(path + ": ok (law gradient, 5 trials", 0), 0u)
      << result.output;
}

TEST_F(HbirdCliTest, UsageErrorsExitOneOnOneLine) {
  const Result no_command = RunHbirdShell("");
  EXPECT_EQ(no_command.exit_code, 1);
  EXPECT_EQ(no_command.output.rfind("hbird: error: ", 0), 0u);
  const Result bad_option = RunHbirdShell("run --frobnicate x.yaml");
  EXPECT_EQ(bad_option.exit_code, 1);
  EXPECT_EQ(bad_option.output.find('\n'), bad_option.output.size() - 1)
      << bad_option.output;
}

TEST_F(HbirdCliTest, MisspelledCommandsAndOptionsGetTheNearestKnownOne) {
  const Result command = RunHbirdShell("rnu x.yaml");
  EXPECT_EQ(command.exit_code, 1);
  EXPECT_EQ(command.output,
            "hbird: error: unknown command 'rnu'; did you mean 'run'? (see "
            "hbird --help)\n");
  const Result option = RunHbirdShell("run x.yaml --rendr");
  EXPECT_EQ(option.exit_code, 1);
  EXPECT_THAT(option.output,
              HasSubstr("run: unknown option '--rendr'; did you mean "
                        "'--render'?"))
      << option.output;
  // An option of another subcommand is unknown here: sweep has --resume,
  // run does not; the nearest of run's own is offered only if close.
  const Result other = RunHbirdShell("sweep x.yaml --resme");
  EXPECT_THAT(other.output, HasSubstr("did you mean '--resume'?"))
      << other.output;
  // Nothing close: the known words are listed instead of a wild guess.
  const Result far = RunHbirdShell("frobnicate");
  EXPECT_THAT(far.output,
              HasSubstr("unknown command 'frobnicate' (expected one of "))
      << far.output;
  // Values are not options: a negative number after --set is fine, and a
  // known command with a bad value keeps the parser's own message.
  const Result value = RunHbirdShell("render x --still -1 --jobs=abc");
  EXPECT_THAT(value.output, Not(HasSubstr("unknown option"))) << value.output;
}

// Every command that writes somewhere takes -o as its --out, as users of
// other command-line tools expect.
TEST_F(HbirdCliTest, EveryOutOptionHasTheShortFormO) {
  for (const char* command : {"run", "sweep", "merge", "fit", "render", "new",
                              "paper", "learn", "replay"}) {
    const Result help = RunHbirdShell(std::string(command) + " --help");
    EXPECT_EQ(help.exit_code, 0) << command;
    EXPECT_THAT(help.output, HasSubstr("-o,--out")) << command;
  }
}

TEST_F(HbirdCliTest, VersionPrintsBuildVersion) {
  const Result result = RunHbirdShell("--version");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_THAT(result.output, HasSubstr(kVersion)) << result.output;
}

}  // namespace
}  // namespace hbird
