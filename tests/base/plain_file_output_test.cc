// What hbird opens for writing is a plain file of its own: a link, FIFO,
// device or hard link planted under one of its names (the lock file
// included) is refused with one line, and the file it points at is never
// written, truncated or replaced.
#include <fcntl.h>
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

namespace hbird {
namespace {

namespace fs = std::filesystem;

class PlainFileOutputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern =
        (fs::temp_directory_path() / "hbird_plain_XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    root_ = pattern;
    victim_ = root_ / "victim";
    std::ofstream(victim_) << "precious\n";
    run_ = root_ / "run";
    fs::create_directory(run_);
  }
  void TearDown() override { fs::remove_all(root_); }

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

  fs::path root_, victim_, run_;
};

TEST_F(PlainFileOutputTest, AnAtomicWriteRefusesALinkPlantedAsItsName) {
  const fs::path summary = run_ / "summary.json";
  fs::create_symlink(victim_, summary);
  const std::string message =
      ErrorOf([&] { WriteFileAtomically(summary.string(), "{}\n"); });
  EXPECT_NE(message.find("'" + summary.string() + "'"), std::string::npos)
      << message;
  EXPECT_NE(message.find("symbolic link"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos);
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
  EXPECT_NE(
      ErrorOf([&] { WriteFileAtomically(fifo.string(), "x"); }).find("a FIFO"),
      std::string::npos);
  const fs::path directory = run_ / "report.html";
  fs::create_directory(directory);
  EXPECT_NE(ErrorOf([&] {
              WriteFileAtomically(directory.string(), "x");
            }).find("a directory"),
            std::string::npos);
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
  EXPECT_NE(message.find("symbolic link"), std::string::npos) << message;
  EXPECT_NE(message.find(lock.string()), std::string::npos) << message;
  EXPECT_EQ(testing::FileText(victim_), "precious\n");
  fs::remove(lock);
  // A hard link: the holder line would have truncated the victim.
  fs::create_hard_link(victim_, lock);
  message = ErrorOf([&] { DirectoryLock held(run_.string()); });
  EXPECT_NE(message.find("not a plain file of its own"), std::string::npos)
      << message;
  EXPECT_EQ(testing::FileText(victim_), "precious\n");
  fs::remove(lock);
  // A FIFO: refused at once, without blocking.
  ASSERT_EQ(::mkfifo(lock.c_str(), 0600), 0);
  message = ErrorOf([&] { DirectoryLock held(run_.string()); });
  EXPECT_NE(message.find("not a plain file of its own"), std::string::npos)
      << message;
  fs::remove(lock);
  // Its own plain file: taken, and it names the holder.
  {
    const DirectoryLock held(run_.string());
    EXPECT_NE(testing::FileText(lock).find("pid " + std::to_string(getpid())),
              std::string::npos);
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
    EXPECT_NE(ErrorOf([&] {
                workspace.Install("run.mat", destination.string());
              }).find("symbolic link"),
              std::string::npos);
    EXPECT_EQ(testing::FileText(victim_), "precious\n");
    fs::remove(destination);
    workspace.Install("run.mat", destination.string());
    EXPECT_EQ(testing::FileText(destination), "mat\n");
  }
  EXPECT_FALSE(fs::exists(workspace_path));  // removed with what is left
}

}  // namespace
}  // namespace hbird
