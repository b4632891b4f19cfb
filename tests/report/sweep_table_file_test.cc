// sweep.json's one reader: the report and sweep.mat refuse the same files.
#include "hbird/report/sweep_table_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "hbird/report/report_directory.h"
#include "tests/support/temp_dir.h"

namespace hbird {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::string SweepTableErrorOf(const std::string& directory) {
  try {
    ReadSweepTableFile(directory);
  } catch (const ReportInputError& error) {
    return error.what();
  }
  return "";
}

TEST(SweepTableFileTest, ReadsKeysAsTextAndKeepsTheCases) {
  const testing::TemporaryDirectory temp("hbird_sweep_table_");
  std::ofstream(temp.path() / "sweep.json")
      << R"({"name": "s", "keys": ["law", 3],
            "cases": [{"case": 0}, {"case": 1, "law": "p-type"}]})";
  const SweepTableFile file = ReadSweepTableFile(temp.path().string());
  EXPECT_EQ(file.path, (temp.path() / "sweep.json").string());
  EXPECT_THAT(file.keys, ElementsAre("law", "3"));
  ASSERT_EQ(file.cases().size(), 2u);
  EXPECT_EQ(file.cases()[1]["law"], "p-type");
}

TEST(SweepTableFileTest, MalformedTablesAreOneLineNamingTheFile) {
  const testing::TemporaryDirectory temp("hbird_sweep_table_");
  const std::string dir = temp.path().string();
  const std::string json = (temp.path() / "sweep.json").string();
  EXPECT_THAT(SweepTableErrorOf(dir), HasSubstr("not a run or sweep"));
  std::ofstream(json) << R"({"cases": {"case": 0}})";
  EXPECT_EQ(SweepTableErrorOf(dir),
            "'" + json + "': key 'cases': expected an array of cases");
  std::ofstream(json) << R"({"cases": [{"case": 0}, {"case": "one"}]})";
  EXPECT_EQ(
      SweepTableErrorOf(dir),
      "'" + json + "': key 'cases': expected objects with an integer 'case'");
  std::ofstream(json) << "{\"cases\": [";
  EXPECT_THAT(SweepTableErrorOf(dir),
              HasSubstr("'" + json + "': expected JSON"));
}

}  // namespace
}  // namespace hbird
