// Reading input files: regular files only, size-capped, one-line errors.
#include "hbird/base/text_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tests/support/temp_dir.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

namespace fs = std::filesystem;

class TextFileTest : public ::testing::Test {
 protected:
  void SetUp() override { root_ = temp_.path(); }

  std::string ErrorOf(const std::string& path, std::size_t cap = 1000) {
    try {
      ReadTextFile(path, cap, "scenario file");
    } catch (const TextFileError& error) {
      return error.what();
    }
    return "";
  }
  ::hbird::testing::TemporaryDirectory temp_{"hbird_text_"};
  fs::path root_;
};

TEST_F(TextFileTest, ReadsARegularFileExactly) {
  const std::string text("a\0b\nc", 5);
  std::ofstream(root_ / "f", std::ios::binary) << text;
  EXPECT_EQ(ReadTextFile((root_ / "f").string(), 5), text);
}

TEST_F(TextFileTest, RefusesFilesAboveTheCapBeforeReadingThem) {
  std::ofstream(root_ / "f") << std::string(1001, 'x');
  const std::string message = ErrorOf((root_ / "f").string());
  EXPECT_THAT(message, HasSubstr("1001 bytes, expected at most 1000"))
      << message;
  // A sparse file far above the cap: refused from its size, not read.
  const fs::path big = root_ / "big";
  std::ofstream(big).close();
  fs::resize_file(big, std::uintmax_t{8} << 30);
  EXPECT_THAT(ErrorOf(big.string(), kMaxScenarioFileBytes),
              HasSubstr("expected at most"));
}

TEST_F(TextFileTest, RefusesDevicesDirectoriesAndFifosWithoutBlocking) {
  EXPECT_THAT(ErrorOf("/dev/zero"), HasSubstr("expected a regular file, got a "
                                              "character device"));
  EXPECT_THAT(ErrorOf(root_.string()), HasSubstr("got a directory"));
  const fs::path fifo = root_ / "fifo";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  // No writer: a blocking open would hang here.
  EXPECT_THAT(ErrorOf(fifo.string()), HasSubstr("got a FIFO"));
  const std::string missing = ErrorOf((root_ / "none").string());
  EXPECT_THAT(missing, HasSubstr((root_ / "none").string() +
                                 ": cannot open scenario file"))
      << missing;
  EXPECT_THAT(missing, Not(HasSubstr("\n")));
}

}  // namespace
}  // namespace hbird
