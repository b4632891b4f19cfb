#include "hbird/base/csv_split.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string_view>

namespace hbird {
namespace {

using ::testing::ElementsAre;

TEST(CsvSplitTest, CellsAreTrimmedAndEmptyCellsKept) {
  EXPECT_THAT(SplitCsvLine(" a ,\tb,,c \r"), ElementsAre("a", "b", "", "c"));
  EXPECT_THAT(SplitCsvLine(""), ElementsAre(""));
  EXPECT_THAT(SplitCsvLine(","), ElementsAre("", ""));
  EXPECT_THAT(SplitCsvLine("1.5e-3,-inf"), ElementsAre("1.5e-3", "-inf"));
}

TEST(CsvSplitTest, ViewsPointIntoTheLine) {
  const std::string_view line = "x, y";
  const auto cells = SplitCsvLine(line);
  ASSERT_EQ(cells.size(), 2u);
  EXPECT_EQ(cells[1].data(), line.data() + 3);
}

}  // namespace
}  // namespace hbird
