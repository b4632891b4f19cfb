// A .mat that cannot be written whole (a full disk: here RLIMIT_FSIZE in a
// child process, SIGXFSZ ignored, so writes fail with EFBIG) is an error and
// leaves neither the file nor libmatio's workspace behind.
#include <gtest/gtest.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "hbird/base/atomic_file.h"
#include "hbird/matfile/mat_variable.h"
#include "tests/support/temp_dir.h"

namespace hbird {
namespace {

namespace fs = std::filesystem;

TEST(MatWriteFailureTest, AWriteThatFailsIsAnErrorAndLeavesNothing) {
  const ::hbird::testing::TemporaryDirectory temp("hbird_mat_fail_");
  const std::string pattern = temp.path().string();
  const fs::path root = pattern;
  const std::string path = (root / "run.mat").string();
  // 200,000 pseudo-random doubles: about 1.6 MB, far from compressible to
  // under the 64 KiB limit.
  std::vector<double> values(200000);
  std::uint64_t state = 88172645463325252ull;
  for (double& value : values) {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    value = static_cast<double>(state >> 11);
  }
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{64 * 1024, 64 * 1024};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    int code = 3;  // written: the failure went unnoticed
    try {
      const MatVariable column = MatColumn("values", values);
      WriteMatFile(path, "hbird test", {column.get()});
    } catch (const OutputError&) {
      code = 0;
    } catch (...) {
      code = 4;
    }
    ::_exit(code);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "3: no error, 4: another exception";
  EXPECT_FALSE(fs::exists(path))
      << fs::file_size(path) << " bytes (limit 65536)";
  for (const auto& entry : fs::directory_iterator(root)) {
    ADD_FAILURE() << "left behind: " << entry.path();
  }
}

}  // namespace
}  // namespace hbird
