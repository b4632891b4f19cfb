// Running the built `hbird` binary from tests without a shell: arguments go
// to execve as they are, so a test can pass paths and values containing
// quotes, newlines, `backquotes` and $(...) verbatim.
#ifndef HBIRD_TESTS_SUPPORT_HBIRD_PROCESS_H_
#define HBIRD_TESTS_SUPPORT_HBIRD_PROCESS_H_

#include <fcntl.h>
#include <spawn.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/run_process.h"  // ProcessResult

extern char** environ;

namespace hbird::testing {

// A running `hbird ARGUMENTS...`; Wait() collects its exit code and output.
class HbirdProcess {
 public:
  explicit HbirdProcess(const std::vector<std::string>& arguments) {
    char pattern[] = "/tmp/hbird_process_XXXXXX";
    log_fd_ = mkstemp(pattern);
    log_path_ = pattern;
    std::vector<std::string> args = {HBIRD_TEST_BINARY};
    args.insert(args.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, log_fd_, 1);
    posix_spawn_file_actions_adddup2(&actions, log_fd_, 2);
    if (posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ) !=
        0) {
      pid_ = -1;
    }
    posix_spawn_file_actions_destroy(&actions);
  }
  ~HbirdProcess() {
    if (pid_ > 0) Wait();
    close(log_fd_);
    unlink(log_path_.c_str());
  }
  HbirdProcess(const HbirdProcess&) = delete;
  HbirdProcess& operator=(const HbirdProcess&) = delete;

  pid_t pid() const { return pid_; }

  ProcessResult Wait() {
    ProcessResult result;
    if (pid_ <= 0) return result;
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0) {
    }
    pid_ = -1;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream in(log_path_, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    result.output = text.str();
    return result;
  }

 private:
  pid_t pid_ = -1;
  int log_fd_ = -1;
  std::string log_path_;
};

inline ProcessResult RunHbirdArgs(const std::vector<std::string>& arguments) {
  return HbirdProcess(arguments).Wait();
}

// `hbird ARGUMENTS` through /bin/sh, for tests written as command lines
// (the test quotes its own arguments); stdout and stderr together.
// `wrapper` goes before the binary (e.g. "timeout 60 ").
inline ProcessResult RunHbirdShell(const std::string& arguments,
                                   const std::string& wrapper = "") {
  const std::string command =
      wrapper + "'" + HBIRD_TEST_BINARY + "' " + arguments + " 2>&1";
  ProcessResult result;
  std::FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer;
  std::size_t count = 0;
  while ((count = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) {
    result.output.append(buffer.data(), count);
  }
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

}  // namespace hbird::testing

#endif  // HBIRD_TESTS_SUPPORT_HBIRD_PROCESS_H_
