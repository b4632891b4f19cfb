// `hbird paper`: Tables 3 and 4 regenerated from the shipped scenarios, the
// issue's targets for the speed-tuned gust scenarios (Table 4's setting)
// and for the paper-faithful ones.
#include "hbird/cli/paper_report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "hbird/cli/commands.h"
#include "hbird/scenario/scenario_file.h"
#include "tests/support/hummingbird_values.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;

namespace fs = std::filesystem;

std::vector<std::vector<std::string>> ReadCsv(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (char ch : line) {
      if (ch == '"') {
        quoted = !quoted;
      } else if (ch == ',' && !quoted) {
        cells.push_back(cell);
        cell.clear();
      } else {
        cell += ch;
      }
    }
    cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

class PaperReportTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // Per process: ctest runs the two tests of this suite in parallel.
    out_dir_ = new fs::path(fs::temp_directory_path() /
                            ("hbird_paper_test_" + std::to_string(::getpid())));
    fs::remove_all(*out_dir_);
    PaperOptions options;
    options.scenario_directory = std::string(HBIRD_SOURCE_DIR) + "/scenarios";
    options.output_directory = out_dir_->string();
    options.quiet = true;
    std::ostringstream err;
    markdown_ = new std::ostringstream;
    status_ = PaperCommand(options, testing::BuiltinLaws(), *markdown_, err);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*out_dir_);
    delete out_dir_;
    delete markdown_;
  }

  static double Ratio(const std::string& scenario, const std::string& channel,
                      int trial) {
    std::ifstream in(*out_dir_ / scenario / "summary.json");
    const nlohmann::json s = nlohmann::json::parse(in);
    return s["trials"][trial - 1]["error_2norm"][channel].get<double>() /
           s["trials"][0]["error_2norm"][channel].get<double>();
  }

  static inline fs::path* out_dir_ = nullptr;
  static inline std::ostringstream* markdown_ = nullptr;
  static inline int status_ = -1;
};

TEST_F(PaperReportTest, GustScenariosMeetTheTargetsAndBeatThePaper) {
  ASSERT_EQ(status_, kExitOk);
  // Table 4: pitch at trial 10 relative to trial 1. Paper: NO-ILC 34%,
  // G-ILC 45%; targets 5% and 15%.
  EXPECT_LT(Ratio("paper_noilc_gust", "pitch", 10), 0.05);
  EXPECT_LT(Ratio("paper_gilc_gust", "pitch", 10), 0.15);
  EXPECT_LT(Ratio("paper_noilc_gust", "pitch", 10), 0.434 / 1.283);
  EXPECT_LT(Ratio("paper_gilc_gust", "pitch", 10), 0.574 / 1.277);
}

TEST_F(PaperReportTest, CsvHoldsThePaperFaithfulAndFastSideBySide) {
  ASSERT_EQ(status_, kExitOk);
  for (const PaperTable& table : PaperTables()) {
    const auto rows = ReadCsv(*out_dir_ / (table.file_stem + ".csv"));
    ASSERT_EQ(rows.size(), 1u + 2 * 4 * 2) << table.file_stem;  // header + rows
    EXPECT_EQ(rows[0][5], "paper_error_2norm_rad");
    EXPECT_EQ(rows[0][6], "faithful_error_2norm_rad");
    EXPECT_EQ(rows[0][7], "fast_error_2norm_rad");
    std::size_t row = 1;
    for (const PaperTableEntry& entry : table.entries) {
      for (std::size_t i = 0; i < entry.trials.size(); ++i) {
        for (int c = 0; c < 2; ++c, ++row) {
          const auto& cells = rows[row];
          ASSERT_EQ(cells.size(), 11u);
          EXPECT_EQ(cells[1], entry.scenario);
          EXPECT_EQ(cells[2], entry.faithful_scenario);
          EXPECT_EQ(std::stoi(cells[3]), entry.trials[i]);
          EXPECT_EQ(cells[4], entry.channels[c]);
          EXPECT_DOUBLE_EQ(std::stod(cells[5]), entry.paper_values[c][i]);
          const int trial = entry.trials[i];
          EXPECT_NEAR(std::stod(cells[9]),
                      Ratio(entry.faithful_scenario, entry.channels[c], trial),
                      1e-12);
          EXPECT_NEAR(std::stod(cells[10]),
                      Ratio(entry.scenario, entry.channels[c], trial), 1e-12);
        }
      }
    }
  }
  EXPECT_THAT(markdown_->str(), HasSubstr("| 16 | 0.0630")) << markdown_->str();
}

// The columns a faithful scenario does not reproduce on a plausible stand,
// each a finding docs/explanation/faithful.md states with its best figure
// (so a change that makes one reproduce shows up here too).
struct UnreproducedColumn {
  const char* scenario;
  const char* channel;
};
constexpr UnreproducedColumn kFindings[] = {
    {"paper_table3_gilc", "pitch"},  // eq. 35: 31% fast at 3, 26% slow at 16
    {"paper_table3_gilc", "roll"},
    {"paper_table4_gilc", "roll"},   // Table 4's second column: 78-88% slow
    {"paper_table4_noilc", "roll"},  // 83-101% slow
};

bool IsFinding(const std::string& scenario, const std::string& channel) {
  for (const UnreproducedColumn& f : kFindings) {
    if (scenario == f.scenario && channel == f.channel) return true;
  }
  return false;
}

// The targets for the paper-faithful scenarios: Table 3's ratios at
// trials 3, 6 and 16 within 20% for both laws; Table 4's at trials 3, 7 and
// 10 within 25%; both columns (Table 4's second read as roll), each on its
// declared stand (the test below).
TEST_F(PaperReportTest, FaithfulScenariosReproduceThePaperRatios) {
  ASSERT_EQ(status_, kExitOk);
  for (const PaperTable& table : PaperTables()) {
    const double tolerance = table.file_stem == "table3" ? 0.20 : 0.25;
    for (const PaperTableEntry& entry : table.entries) {
      for (int c = 0; c < 2; ++c) {
        // Table 4's second column, printed e_psi, is roll (faithful.md).
        const std::string& channel = entry.channels[c];
        const bool finding = IsFinding(entry.faithful_scenario, channel);
        int outside = 0;
        const std::vector<double>& paper = entry.paper_values[c];
        for (std::size_t i = 1; i < entry.trials.size(); ++i) {
          const double expected = paper[i] / paper[0];
          const double hbird =
              Ratio(entry.faithful_scenario, channel, entry.trials[i]);
          if (std::abs(hbird / expected - 1.0) > tolerance) ++outside;
          if (!finding) {
            EXPECT_NEAR(hbird / expected, 1.0, tolerance)
                << entry.faithful_scenario << " " << channel << " trial "
                << entry.trials[i] << ": hbird " << hbird << ", paper "
                << expected;
          }
        }
        if (finding) {
          EXPECT_GT(outside, 0) << entry.faithful_scenario << " " << channel
                                << " now reproduces: drop it from kFindings";
        }
      }
    }
  }
}

// Each faithful scenario flies a stand that could exist: the realistic
// preset's imperfections on, and a stabilising loop that holds it (kp at
// least twice the inverted pendulum's m g h) at a bandwidth a real attitude
// loop of this vehicle could have (3 to 10 rad/s, faithful.md's argument).
TEST(FaithfulStandTest, EveryFaithfulScenarioDeclaresAPlausibleStand) {
  for (const PaperTable& table : PaperTables()) {
    for (const PaperTableEntry& entry : table.entries) {
      const std::string file = std::string(HBIRD_SOURCE_DIR) + "/scenarios/" +
                               entry.faithful_scenario + ".yaml";
      const Scenario s = LoadScenarioFile(file, testing::BuiltinLaws());
      SCOPED_TRACE(file);
      EXPECT_EQ(s.stand.preset, StandPreset::kRealistic);
      const double h = s.plant.com_offset_m[2];
      EXPECT_GT(h, 0.0);  // above the pivot: an inverted pendulum
      EXPECT_GT(s.plant.joint_frictionloss_nm, 0.0);
      EXPECT_GT(s.plant.joint_damping_nms_per_rad, 0.0);
      EXPECT_GT(s.measurement.noise_std_rad[1], 0.0);
      EXPECT_NE(s.measurement.bias_rad[1], 0.0);
      EXPECT_GT(s.stand.initial_angle_std_rad[1], 0.0);
      ASSERT_TRUE(s.feedback.enabled);
      const double mgh = testing::kMass * testing::kGravity * h;
      const double inertia = testing::kIyy + testing::kMass * h * h;
      for (int axis = 0; axis < 2; ++axis) {
        const double kp = s.feedback.kp_nm_per_rad[axis];
        const double kd = s.feedback.kd_nms_per_rad[axis];
        EXPECT_GE(kp, 2.0 * mgh) << "axis " << axis;
        const double wn = std::sqrt((kp - mgh) / inertia);
        EXPECT_GE(wn, 3.0) << "axis " << axis;
        EXPECT_LE(wn, 10.0) << "axis " << axis;
        const double damping = kd / (2.0 * wn * inertia);
        EXPECT_GE(damping, 0.3) << "axis " << axis;
        EXPECT_LE(damping, 1.5) << "axis " << axis;
      }
    }
  }
}

}  // namespace
}  // namespace hbird
