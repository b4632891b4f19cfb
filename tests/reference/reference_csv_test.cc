#include "hbird/reference/reference_csv.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>

namespace hbird {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

TEST(ReferenceCsvTest, ReadsColumnsWithUnitsAndConvertsDegrees) {
  const ReferenceCsv csv = ParseReferenceCsv(
      "# a comment\n"
      "t_s, roll_rad, yaw_deg\n"
      "0, 0.0, 0\n"
      "\n"
      "0.5, 0.1, 90\r\n",
      "ref.csv");
  EXPECT_EQ(csv.times_s, (std::vector<double>{0.0, 0.5}));
  ASSERT_EQ(csv.columns_rad.size(), 2u);
  EXPECT_EQ(csv.columns_rad.at("roll")[1], 0.1);
  EXPECT_DOUBLE_EQ(csv.columns_rad.at("yaw")[1], std::numbers::pi / 2);
  EXPECT_EQ(csv.sha256.size(), 64u);
}

void ExpectError(const std::string& text, const std::string& message) {
  try {
    ParseReferenceCsv(text, "ref.csv");
    FAIL() << "accepted: " << text;
  } catch (const CsvError& error) {
    EXPECT_EQ(std::string(error.what()), message);
  }
}

TEST(ReferenceCsvTest, BadFilesGiveOneLocatedLine) {
  ExpectError("roll_rad,t_s\n0,0\n",
              "ref.csv:1: column 1: expected the name t_s or time_s in the "
              "header");
  ExpectError("t_s,roll\n0,0\n",
              "ref.csv:1: column 2: expected a name ending in _rad or _deg in "
              "the header");
  ExpectError("t_s,roll_rad\n0,0\n1\n", "ref.csv:3: expected 2 cells, got 1");
  ExpectError("t_s,roll_rad\n0,0\n1,x\n",
              "ref.csv:3: column 2: expected a finite number, got text that "
              "is not a number");
  ExpectError("t_s,roll_rad\n0,0\n0,1\n",
              "ref.csv:3: expected increasing times, got 0 after 0");
  ExpectError("t_s,roll_rad\n0,nan\n",
              "ref.csv:2: column 2: expected a finite number, got a number "
              "that is not finite");
  ExpectError("t_s,roll_rad\n",
              "ref.csv: expected at least one row after "
              "the header");
  ExpectError("t_s,roll_rad,roll_deg\n0,0,0\n",
              "ref.csv:1: column 3: expected a channel no earlier column has "
              "(the same name with _rad and _deg?)");
  ExpectError("t_s,roll_rad,roll_rad\n0,0,0\n",
              "ref.csv:1: columns 2 and 3 have the same name");
  ExpectError("t_s,roll_rad\n0,1e999\n",
              "ref.csv:2: column 2: expected a finite number, got a number "
              "out of range");
  ExpectError("t_s,roll_rad\n0,\n",
              "ref.csv:2: column 2: expected a finite number, got an empty "
              "cell");
}

// A reference file may be any file a scenario names (a system file, a
// colleague's secret): no message quotes a line of it, whatever line the
// parse stops at (header, cell, count, order).
TEST(ReferenceCsvTest, MessagesNeverQuoteTheFile) {
  const std::string secret = "SECRET_MARKER_8ce1";
  for (const std::string& text : {
           secret + "\n0\n",
           "root:x:0:0:" + secret + ":/root:/bin/bash\n",
           "t_s," + secret + "\n0,0\n",
           "t_s,roll_rad\n0," + secret + "\n",
           "t_s,roll_rad\n0,1" + secret + "\n",
           "t_s," + secret + "_rad," + secret + "_deg\n0,0,0\n",
           "t_s," + secret + "_rad," + secret + "_rad\n0,0,0\n",
       }) {
    try {
      ParseReferenceCsv(text, "ref.csv");
      FAIL() << "accepted: " << text;
    } catch (const CsvError& error) {
      const std::string message = error.what();
      EXPECT_THAT(message, Not(HasSubstr("SECRET"))) << message;
      EXPECT_THAT(message, Not(HasSubstr("root"))) << message;
      EXPECT_EQ(message.rfind("ref.csv:", 0), 0u) << message;
      EXPECT_THAT(message, Not(HasSubstr("\n"))) << message;
    }
  }
}

TEST(ReferenceCsvTest, MissingAndNonRegularFilesAreRefused) {
  EXPECT_THROW(ReadReferenceCsv("/nonexistent/ref.csv"), CsvError);
  try {
    ReadReferenceCsv("/tmp");
    FAIL();
  } catch (const CsvError& error) {
    EXPECT_EQ(std::string(error.what()),
              "/tmp: cannot read CSV file: expected a regular file, got a "
              "directory");
  }
}

}  // namespace
}  // namespace hbird
