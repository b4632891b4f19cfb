// The rig's files read back exactly what was written (a campaign through
// files must equal one in memory), and malformed files give one located line.
#include "hbird/rig/rig_files.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>

#include "hbird/base/numeric_csv.h"
#include "tests/support/random_normal.h"
#include "tests/support/temp_dir.h"

namespace hbird {
namespace {

class RigFilesTest : public ::testing::Test {
 protected:
  std::string Write(const std::string& name, const std::string& text) {
    const std::string path = (dir_.path() / name).string();
    std::ofstream(path) << text;
    return path;
  }
  std::string ErrorOf(const std::string& text, int rows) {
    try {
      ReadRigLog(Write("log.csv", text), 0.01, rows);
    } catch (const CsvError& error) {
      return error.what();
    }
    return "(accepted)";
  }
  testing::TemporaryDirectory dir_;
};

TEST_F(RigFilesTest, LogReadsBackBitIdentical) {
  const Eigen::MatrixXd angles = testing::RandomNormalMatrix(101, 3, 1);
  const Eigen::MatrixXd torque = testing::RandomNormalMatrix(101, 3, 2);
  const std::string path = Write("log.csv", FormatRigLog(0.01, angles, torque));
  const RigLog log = ReadRigLog(path, 0.01, 101);
  EXPECT_EQ(log.angles_rad, angles);
  EXPECT_EQ(log.torque_nm, torque);
  // The first rows only, when fewer are asked for.
  EXPECT_EQ(ReadRigLog(path, 0.01, 10).angles_rad, angles.topRows(10));
}

TEST_F(RigFilesTest, DegreeColumnsAndExtraColumnsAreAccepted) {
  const RigLog log = ReadRigLog(
      Write("log.csv",
            "t_s,roll_deg,pitch_rad,yaw_rad,tau_roll_nm,tau_pitch_nm,"
            "tau_yaw_nm,battery_v\n"
            "0,90,0.1,0,0.001,0,0,11.1\n0.01,0,0,0,0,0,0,11.0\n"),
      0.01, 2);
  EXPECT_DOUBLE_EQ(log.angles_rad(0, 0), std::numbers::pi / 2);
  EXPECT_EQ(log.angles_rad(0, 1), 0.1);
  EXPECT_EQ(log.torque_nm(0, 0), 0.001);
}

TEST_F(RigFilesTest, BadLogsGiveOneLocatedLine) {
  const std::string header =
      "t_s,roll_rad,pitch_rad,yaw_rad,tau_roll_nm,tau_pitch_nm,tau_yaw_nm\n";
  EXPECT_EQ(ErrorOf(header + "0,0,0,0,0,0,0\n0.02,0,0,0,0,0,0\n", 2),
            dir_.path().string() +
                "/log.csv:3: t_s: expected 0.01 (sample 1), got 0.02");
  EXPECT_EQ(ErrorOf(header + "0,0,0,0,0,0,0\n", 3),
            dir_.path().string() +
                "/log.csv: expected at least 3 rows (one per 0.01 s sample), "
                "got 1");
  EXPECT_EQ(ErrorOf("t_s,roll_rad,pitch_rad,yaw_rad\n0,0,0,0\n", 1),
            dir_.path().string() +
                "/log.csv:1: expected a column named tau_roll_nm in the header "
                "(4 columns, none of them tau_roll_nm)");
  // A log cut mid-row.
  EXPECT_EQ(ErrorOf(header + "0,0,0,0,0,0,0\n0.01,0,0\n", 2),
            dir_.path().string() + "/log.csv:3: expected 7 cells, got 3");
}

TEST_F(RigFilesTest, InputFileCarriesTorqueAndRotorCommands) {
  const Eigen::MatrixXd torque = testing::RandomNormalMatrix(5, 3, 3);
  Eigen::MatrixXd controls =
      testing::RandomNormalMatrix(5, 4, 4).cwiseAbs() * 1e5;
  controls(2, 1) = -1.0;  // a mixer can ask for a negative W: Omega is 0
  const std::string text = FormatRigInput(0.01, torque, controls);
  const std::string path = Write("input.csv", text);
  EXPECT_EQ(ReadRigInput(path, 0.01, 5), torque);
  const NumericCsv csv = ReadNumericCsv(path);
  EXPECT_EQ(csv.Column("w1_rad2ps2")[3], controls(3, 0));
  EXPECT_EQ(csv.Column("omega4_radps")[0], std::sqrt(controls(0, 3)));
  EXPECT_EQ(csv.Column("omega2_radps")[2], 0.0);
  EXPECT_EQ(csv.Column("t_s")[3], 0.03);  // written as a rig writes it
}

TEST_F(RigFilesTest, ALogCutShortIsRefusedEvenInsideANumber) {
  const Eigen::MatrixXd angles = testing::RandomNormalMatrix(5, 3, 6);
  const std::string whole =
      FormatRigLog(0.01, angles, testing::RandomNormalMatrix(5, 3, 7));
  ASSERT_EQ(ErrorOf(whole, 5), "(accepted)");
  // Cut inside the last cell: "0.0123..." becomes "0.01", still a number,
  // and only the missing newline shows that the row is not complete.
  for (std::size_t cut = 1; cut <= 6; ++cut) {
    const std::string message = ErrorOf(whole.substr(0, whole.size() - cut), 5);
    EXPECT_EQ(message, dir_.path().string() +
                           "/log.csv:6: the last line has no newline: the "
                           "file was cut short (expected complete rows, each "
                           "ending with a newline)")
        << "cut " << cut;
  }
  // Input files are held to the same rule.
  const std::string input =
      FormatRigInput(0.01, testing::RandomNormalMatrix(3, 3, 8),
                     testing::RandomNormalMatrix(3, 4, 9).cwiseAbs());
  EXPECT_THROW(
      ReadRigInput(Write("input.csv", input.substr(0, input.size() - 2)), 0.01,
                   3),
      CsvError);
}

TEST_F(RigFilesTest, AmbiguousOrForeignUnitColumnsAreRefused) {
  const std::string rows = "0,0,0,0,0,0,0,0\n";
  const std::string where = dir_.path().string() + "/log.csv:1: ";
  // Two columns for roll, in two units.
  EXPECT_EQ(ErrorOf("t_s,roll_rad,roll_deg,pitch_rad,yaw_rad,tau_roll_nm,"
                    "tau_pitch_nm,tau_yaw_nm\n" +
                        rows,
                    1),
            where +
                "columns 'roll_rad' and 'roll_deg' both give roll: keep one "
                "(expected roll_rad or roll_deg)");
  // Two spellings of one name.
  EXPECT_EQ(ErrorOf("t_s,roll_rad,pitch_rad,yaw_rad,tau_roll_nm,TAU_ROLL_NM,"
                    "tau_pitch_nm,tau_yaw_nm\n" +
                        rows,
                    1),
            where +
                "columns 'tau_roll_nm' and 'TAU_ROLL_NM' both give tau_roll: "
                "keep one (expected tau_roll_nm)");
  // The right quantity in a unit hbird does not read, or another case.
  EXPECT_EQ(ErrorOf("t_ms,roll_rad,pitch_rad,yaw_rad,tau_roll_nm,"
                    "tau_pitch_nm,tau_yaw_nm\n0,0,0,0,0,0,0\n",
                    1),
            where +
                "column 't_ms': expected t_s (names are case-sensitive; "
                "hbird reads these units only)");
  EXPECT_EQ(ErrorOf("t_s,roll_rad,Pitch_rad,yaw_rad,tau_roll_nm,"
                    "tau_pitch_nm,tau_yaw_nm\n0,0,0,0,0,0,0\n",
                    1),
            where +
                "column 'Pitch_rad': expected pitch_rad or pitch_deg "
                "(names are case-sensitive; hbird reads these units "
                "only)");
  EXPECT_EQ(ErrorOf("t_s,roll_rad,pitch_rad,yaw_mrad,tau_roll_nm,"
                    "tau_pitch_nm,tau_yaw_nm\n0,0,0,0,0,0,0\n",
                    1),
            where +
                "column 'yaw_mrad': expected yaw_rad or yaw_deg (names "
                "are case-sensitive; hbird reads these units only)");
  // Other quantities a rig logs stay welcome.
  EXPECT_EQ(ErrorOf("t_s,roll_rad,pitch_rad,yaw_rad,tau_roll_nm,"
                    "tau_pitch_nm,tau_yaw_nm,roll_rate_radps\n" +
                        rows,
                    1),
            "(accepted)");
}

TEST_F(RigFilesTest, EveryRowOfALongerLogIsOnTheGrid) {
  const std::string header =
      "t_s,roll_rad,pitch_rad,yaw_rad,tau_roll_nm,tau_pitch_nm,tau_yaw_nm\n";
  // Two trials glued: rows past the ones read restart the clock.
  EXPECT_EQ(ErrorOf(header + "0,0,0,0,0,0,0\n0.01,0,0,0,0,0,0\n"
                             "0,0,0,0,0,0,0\n",
                    2),
            dir_.path().string() +
                "/log.csv:4: t_s: expected 0.02 (sample 2), got 0");
}

}  // namespace
}  // namespace hbird
