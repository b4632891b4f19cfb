// The rig's files read back exactly what was written (a campaign through
// files must equal one in memory), and malformed files give one located line.
#include "hbird/rig/rig_files.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>

#include "hbird/base/numeric_csv.h"
#include "hbird/rig/learning_state.h"
#include "tests/support/temp_dir.h"

namespace hbird {
namespace {

Eigen::MatrixXd Random(int rows, int cols, unsigned seed) {
  std::mt19937 generator(seed);
  std::normal_distribution<double> normal(0.0, 0.1);
  Eigen::MatrixXd m(rows, cols);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) m(i, j) = normal(generator);
  }
  return m;
}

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
  const Eigen::MatrixXd angles = Random(101, 3, 1);
  const Eigen::MatrixXd torque = Random(101, 3, 2);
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
  const Eigen::MatrixXd torque = Random(5, 3, 3);
  Eigen::MatrixXd controls = Random(5, 4, 4).cwiseAbs() * 1e5;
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

TEST_F(RigFilesTest, LearningStateRoundTripsExactly) {
  LearningState state;
  state.scenario_sha256 = std::string(64, 'a');
  state.law = "norm-optimal";
  state.next_trial = 4;
  state.num_samples = 50;
  state.relative_degrees = {1, 1, 2};
  state.input_nm = Random(150, 1, 5).col(0);
  state.error_2norm_history = {{1.5, 1.25, 1e-300}, {0.1, 0.2, 0.3}};
  const std::string path = (dir_.path() / "state.json").string();
  WriteLearningState(path, state);
  const LearningState back = ReadLearningState(path);
  EXPECT_EQ(back.scenario_sha256, state.scenario_sha256);
  EXPECT_EQ(back.law, state.law);
  EXPECT_EQ(back.next_trial, 4);
  EXPECT_EQ(back.relative_degrees, state.relative_degrees);
  EXPECT_EQ(back.input_nm, state.input_nm);
  EXPECT_EQ(back.error_2norm_history, state.error_2norm_history);
}

TEST_F(RigFilesTest, MalformedLearningStatesAreRefusedWithTheKey) {
  const auto error_of = [&](const std::string& text) -> std::string {
    try {
      ReadLearningState(Write("state.json", text));
    } catch (const LearningStateError& error) {
      return error.what();
    }
    return "(accepted)";
  };
  const std::string path = dir_.path().string() + "/state.json";
  EXPECT_EQ(error_of("{\"format\": 3}"),
            path +
                ": format: expected \"hbird-learning-state\" (is this a "
                "learning state file?)");
  EXPECT_EQ(error_of("[1, 2"), path + ": not a JSON learning state (byte 6)");
  EXPECT_EQ(error_of("{\"format\": \"hbird-learning-state\", \"version\": 1}"),
            path + ": scenario_sha256: expected a string");
  EXPECT_EQ(error_of("{\"format\": \"hbird-learning-state\", \"version\": 2}"),
            path + ": version: expected 1, got 2");
}

}  // namespace
}  // namespace hbird
