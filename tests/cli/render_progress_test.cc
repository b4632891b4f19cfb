// `hbird render` draws its progress bar (frames, ETA) only when stderr is a
// terminal: run the executable once on a pseudo-terminal and once on a pipe,
// as a log would capture it.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <pty.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <filesystem>
#include <string>
#include <vector>

#include "hbird/output/run_writer.h"
#include "hbird/scenario/scenario_file.h"
#include "tests/support/synthetic_run.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

namespace fs = std::filesystem;

struct Captured {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Everything `fd` yields until end of file (a pipe) or EIO (a pty whose
// child has exited).
std::string ReadAll(int fd) {
  std::string text;
  std::array<char, 4096> buffer;
  while (true) {
    const ssize_t count = read(fd, buffer.data(), buffer.size());
    if (count > 0) {
      text.append(buffer.data(), static_cast<std::size_t>(count));
    } else if (count < 0 && errno == EINTR) {
      continue;
    } else {
      return text;
    }
  }
}

int ExitCode(pid_t child) {
  int status = 0;
  if (waitpid(child, &status, 0) != child) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Runs hbird with `arguments` (no shell) with stdout and stderr on a
// pseudo-terminal (`terminal`) or on a pipe.
Captured RunHbird(std::vector<std::string> arguments, bool terminal) {
  arguments.insert(arguments.begin(), HBIRD_TEST_BINARY);
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);
  Captured result;
  if (terminal) {
    int master = -1;
    const pid_t child = forkpty(&master, nullptr, nullptr, nullptr);
    if (child < 0) return result;
    if (child == 0) {
      execv(argv[0], argv.data());
      _exit(127);
    }
    result.output = ReadAll(master);
    close(master);
    result.exit_code = ExitCode(child);
    return result;
  }
  int ends[2];
  if (pipe(ends) != 0) return result;
  const pid_t child = fork();
  if (child < 0) return result;
  if (child == 0) {
    dup2(ends[1], STDOUT_FILENO);
    dup2(ends[1], STDERR_FILENO);
    close(ends[0]);
    close(ends[1]);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(ends[1]);
  result.output = ReadAll(ends[0]);
  close(ends[0]);
  result.exit_code = ExitCode(child);
  return result;
}

class RenderProgressTest : public ::testing::Test {
 protected:
  void SetUp() override {
    testing::WriteSyntheticRun(
        root_, run_,
        {.name = "progress_test",
         .trials = 2,
         .trial_length_s = 0.2,
         .render = "{width_px: 64, height_px: 48, fps: 30}"});
  }

  testing::TemporaryDirectory temp_dir_{"hbird_render_progress_"};
  const fs::path root_ = temp_dir_.path();
  const std::string run_ = (root_ / "run").string();
};

TEST_F(RenderProgressTest, ProgressBarOnATerminal) {
  const Captured result = RunHbird({"render", run_}, /*terminal=*/true);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  // Side by side, 0.2 s at 30 fps: one video of 6 frames.
  EXPECT_THAT(result.output, HasSubstr("6/6 frames")) << result.output;
  EXPECT_THAT(result.output, HasSubstr("ETA")) << result.output;
  EXPECT_THAT(result.output, HasSubstr("video: "));
}

TEST_F(RenderProgressTest, NoProgressTextInAPipe) {
  const Captured result = RunHbird({"render", run_}, /*terminal=*/false);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("video: ")) << result.output;
  EXPECT_THAT(result.output, Not(HasSubstr("frames  "))) << result.output;
  EXPECT_THAT(result.output, Not(HasSubstr("ETA"))) << result.output;
  EXPECT_THAT(result.output, Not(HasSubstr("\r"))) << result.output;
}

TEST_F(RenderProgressTest, QuietSilencesTheTerminalBar) {
  const Captured result =
      RunHbird({"render", run_, "--quiet"}, /*terminal=*/true);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, Not(HasSubstr("ETA"))) << result.output;
}

}  // namespace
}  // namespace hbird
