// One writer per directory, and temporaries nobody else can hijack.
#include "hbird/base/directory_lock.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "hbird/base/atomic_file.h"
#include "tests/support/file_text.h"
#include "tests/support/temp_dir.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

namespace fs = std::filesystem;

class DirectoryLockTest : public ::testing::Test {
 protected:
  void SetUp() override { root_ = temp_.path(); }
  ::hbird::testing::TemporaryDirectory temp_{"hbird_lock_"};
  fs::path root_;
};

TEST_F(DirectoryLockTest, ASecondLockIsRefusedNamingTheHolderUntilReleased) {
  const std::string directory = (root_ / "a/b").string();
  {
    const DirectoryLock first(directory);
    EXPECT_TRUE(fs::is_directory(directory));
    try {
      const DirectoryLock second(directory);
      FAIL() << "expected DirectoryBusy";
    } catch (const DirectoryBusy& error) {
      const std::string message = error.what();
      EXPECT_THAT(message,
                  HasSubstr("in use by pid " + std::to_string(getpid())))
          << message;
      EXPECT_THAT(message, HasSubstr(directory)) << message;
      EXPECT_THAT(message, Not(HasSubstr("\n")));
    }
  }
  EXPECT_NO_THROW(DirectoryLock again(directory));  // released
}

TEST_F(DirectoryLockTest, AtomicWritesNeverFollowAPlantedTemporary) {
  // The old fixed temporary name PATH.tmp, planted as a link to a victim.
  const fs::path victim = root_ / "victim";
  std::ofstream(victim) << "precious\n";
  const fs::path path = root_ / "summary.json";
  fs::create_symlink(victim, path.string() + ".tmp");
  WriteFileAtomically(path.string(), "new\n");
  EXPECT_EQ(testing::FileText(victim), "precious\n");
  EXPECT_EQ(testing::FileText(path), "new\n");
  // Unique per call, naming this process.
  const std::string a = UniqueTemporaryName(path.string());
  EXPECT_NE(a, UniqueTemporaryName(path.string()));
  EXPECT_THAT(a, HasSubstr(".tmp." + std::to_string(getpid()) + "."));
}

}  // namespace
}  // namespace hbird
