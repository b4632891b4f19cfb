// What hbird opens for writing is a plain file of its own: a link, FIFO,
// device or hard link planted under one of its names (the lock file
// included) is refused with one line, and the file it points at is never
// written, truncated or replaced.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "hbird/base/atomic_file.h"
#include "hbird/base/directory_lock.h"
#include "hbird/base/private_workspace.h"
#include "tests/support/file_text.h"
#include "tests/support/temp_dir.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

namespace fs = std::filesystem;

class PlainFileOutputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = temp_.path();
    victim_ = root_ / "victim";
    std::ofstream(victim_) << "precious\n";
    run_ = root_ / "run";
    fs::create_directory(run_);
  }

  // The error of `write`, which must throw OutputError.
  template <typename Write>
  std::string ErrorOf(Write write) {
    try {
      write();
    } catch (const OutputError& error) {
      return error.what();
    }
    ADD_FAILURE() << "expected OutputError";
    return "";
  }

  ::hbird::testing::TemporaryDirectory temp_{"hbird_plain_"};
  fs::path root_, victim_, run_;
};

TEST_F(PlainFileOutputTest, AnAtomicWriteRefusesALinkPlantedAsItsName) {
  const fs::path summary = run_ / "summary.json";
  fs::create_symlink(victim_, summary);
  const std::string message =
      ErrorOf([&] { WriteFileAtomically(summary.string(), "{}\n"); });
  EXPECT_THAT(message, HasSubstr("'" + summary.string() + "'")) << message;
  EXPECT_THAT(message, HasSubstr("symbolic link")) << message;
  EXPECT_THAT(message, Not(HasSubstr("\n")));
  EXPECT_EQ(testing::FileText(victim_), "precious\n");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(summary)));  // left alone
  // No temporary left behind either.
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(run_)) {
    ++entries;
  }
  EXPECT_EQ(entries, 1);
}

TEST_F(PlainFileOutputTest, AnAtomicWriteRefusesAFifoOrDirectory) {
  const fs::path fifo = run_ / "trials.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THAT(ErrorOf([&] { WriteFileAtomically(fifo.string(), "x"); }),
              HasSubstr("a FIFO"));
  const fs::path directory = run_ / "report.html";
  fs::create_directory(directory);
  EXPECT_THAT(ErrorOf([&] { WriteFileAtomically(directory.string(), "x"); }),
              HasSubstr("a directory"));
  // A plain file is replaced, a hard link's other name keeps the old bytes
  // (the rename replaces the name, it never writes through).
  const fs::path plain = run_ / "timing.json";
  fs::create_hard_link(victim_, plain);
  WriteFileAtomically(plain.string(), "new\n");
  EXPECT_EQ(testing::FileText(plain), "new\n");
  EXPECT_EQ(testing::FileText(victim_), "precious\n");
}

TEST_F(PlainFileOutputTest, TheLockFileIsNeverALinkFifoOrHardLink) {
  const fs::path lock = run_ / kLockFileName;
  // A symbolic link to another file.
  fs::create_symlink(victim_, lock);
  std::string message = ErrorOf([&] { DirectoryLock held(run_.string()); });
  EXPECT_THAT(message, HasSubstr("symbolic link")) << message;
  EXPECT_THAT(message, HasSubstr(lock.string())) << message;
  EXPECT_EQ(testing::FileText(victim_), "precious\n");
  fs::remove(lock);
  // A hard link: the holder line would have truncated the victim.
  fs::create_hard_link(victim_, lock);
  message = ErrorOf([&] { DirectoryLock held(run_.string()); });
  EXPECT_THAT(message, HasSubstr("not a plain file of its own")) << message;
  EXPECT_EQ(testing::FileText(victim_), "precious\n");
  fs::remove(lock);
  // A FIFO: refused at once, without blocking.
  ASSERT_EQ(::mkfifo(lock.c_str(), 0600), 0);
  message = ErrorOf([&] { DirectoryLock held(run_.string()); });
  EXPECT_THAT(message, HasSubstr("not a plain file of its own")) << message;
  fs::remove(lock);
  // Its own plain file: taken, and it names the holder.
  {
    const DirectoryLock held(run_.string());
    EXPECT_THAT(testing::FileText(lock),
                HasSubstr("pid " + std::to_string(getpid())));
  }
}

TEST_F(PlainFileOutputTest, AWorkspaceIsPrivateAndInstallsOnlyOverPlainFiles) {
  std::string workspace_path;
  {
    const PrivateWorkspace workspace(run_.string());
    workspace_path = workspace.path();
    struct stat status {};
    ASSERT_EQ(::stat(workspace_path.c_str(), &status), 0);
    EXPECT_EQ(status.st_mode & 0777, 0700u);  // nobody else plants a link
    EXPECT_EQ(fs::path(workspace_path).parent_path(), run_);
    EXPECT_EQ(
        fs::path(workspace_path).filename().string().rfind(kWorkspacePrefix, 0),
        0u);
    std::ofstream(workspace.PathOf("run.mat")) << "mat\n";
    const fs::path destination = run_ / "run.mat";
    fs::create_symlink(victim_, destination);
    EXPECT_THAT(
        ErrorOf([&] { workspace.Install("run.mat", destination.string()); }),
        HasSubstr("symbolic link"));
    EXPECT_EQ(testing::FileText(victim_), "precious\n");
    fs::remove(destination);
    workspace.Install("run.mat", destination.string());
    EXPECT_EQ(testing::FileText(destination), "mat\n");
  }
  EXPECT_FALSE(fs::exists(workspace_path));  // removed with what is left
}

}  // namespace
}  // namespace hbird
