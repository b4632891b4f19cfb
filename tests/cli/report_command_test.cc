// hbird report: exit codes and messages for bad directories, and the paper
// table a scenario name selects.
#include "hbird/cli/report_command.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hbird/base/exit_code.h"
#include "hbird/cli/paper_report.h"
#include "tests/support/temp_dir.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;

namespace fs = std::filesystem;

class ReportCommandTest : public ::testing::Test {
 protected:
  void SetUp() override { root_ = temp_.path(); }
  ::hbird::testing::TemporaryDirectory temp_{"hbird_report_cmd_"};
  fs::path root_;
  std::ostringstream out_, err_;
};

TEST_F(ReportCommandTest, MissingDirectoryIsOneLineAndExitOne) {
  const std::string missing = (root_ / "nope").string();
  EXPECT_EQ(ReportCommand({missing, false, {}}, out_, err_), kExitBadInput);
  EXPECT_EQ(err_.str(), "hbird: error: '" + missing +
                            "': expected a run or sweep directory, no such "
                            "directory\n");
  EXPECT_EQ(out_.str(), "");
}

TEST_F(ReportCommandTest, DirectoryWithoutRunFilesIsExitOneAndWritesNothing) {
  fs::create_directories(root_ / "plain");
  std::ofstream(root_ / "plain/notes.txt") << "mine\n";
  EXPECT_EQ(ReportCommand({(root_ / "plain").string(), true, {}}, out_, err_),
            kExitBadInput);
  EXPECT_THAT(err_.str(), HasSubstr("not a run or sweep directory"));
  const std::string message = err_.str();
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1);
  EXPECT_FALSE(fs::exists(root_ / "plain/report.html"));
  EXPECT_FALSE(fs::exists(root_ / "plain/run.mat"));
}

TEST_F(ReportCommandTest, UnwritableDirectoryIsExitTwo) {
  if (geteuid() == 0) GTEST_SKIP() << "root writes anywhere";
  fs::create_directories(root_ / "ro");
  std::ofstream(root_ / "ro/sweep.json") << R"({"cases": []})";
  fs::permissions(root_ / "ro", fs::perms::owner_read | fs::perms::owner_exec);
  EXPECT_EQ(ReportCommand({(root_ / "ro").string(), false, {}}, out_, err_),
            kExitRuntimeFailure);
  fs::permissions(root_ / "ro", fs::perms::owner_all);
}

TEST(PaperTablesLookupTest, TableNumberAndLawSelectTheRowGroup) {
  const PaperReferenceLookup lookup = PaperTablesLookup();
  const std::optional<PaperReference> gust = lookup(4, "gradient-optimal");
  ASSERT_TRUE(gust.has_value());
  EXPECT_EQ(gust->table_title, PaperTables()[1].title);  // Table 4
  EXPECT_EQ(gust->law_label, "G-ILC + Disturbance Injection");
  EXPECT_EQ(gust->trials, std::vector<int>({1, 3, 7, 10}));
  const std::optional<PaperReference> plain = lookup(3, "norm-optimal");
  ASSERT_TRUE(plain.has_value());
  EXPECT_EQ(plain->table_title, PaperTables()[0].title);  // Table 3
  ASSERT_EQ(plain->columns.size(), 2u);
  EXPECT_EQ(plain->columns[0].channel, "pitch");
  // The paper's NO-ILC Table 3 pitch column, as printed.
  EXPECT_EQ(plain->columns[0].values,
            std::vector<double>({1.92, 1.24, 0.476, 0.121}));
  EXPECT_FALSE(lookup(3, "p-type").has_value());  // no row for that law
  EXPECT_FALSE(lookup(0, "norm-optimal").has_value());
  EXPECT_FALSE(lookup(5, "norm-optimal").has_value());
}

}  // namespace
}  // namespace hbird
