#include "hbird/output/run_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "hbird/base/sha256.h"
#include "hbird/base/version.h"
#include "hbird/output/paper_tables.h"
#include "hbird/output/run_directory.h"
#include "tests/support/file_text.h"
#include "tests/support/temp_dir.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

std::vector<std::string> KeysOf(const Json& object) {
  std::vector<std::string> keys;
  for (const auto& [key, unused] : object.items()) keys.push_back(key);
  return keys;
}

std::vector<std::string> FirstKeys(const Json& object, std::size_t count) {
  std::vector<std::string> keys = KeysOf(object);
  keys.resize(std::min(count, keys.size()));
  return keys;
}

Scenario TestScenario() {
  Scenario scenario;
  scenario.name = "writer_test";
  scenario.seed = 42;
  scenario.trials = 3;
  scenario.plant.model_file = "/nonexistent/model.xml";
  scenario.law.name = "norm-optimal";
  scenario.law.settings = {{"q", {1.0}}, {"r", {1e-4, 2e-4, 3e-4}}};
  return scenario;
}

TrialRecord TestRecord(int trial, int samples, int nq) {
  TrialRecord record;
  record.trial = trial;
  record.time_s =
      Eigen::VectorXd::LinSpaced(samples, 0.0, 0.01 * (samples - 1));
  auto filled = [&](int cols, double scale) {
    Eigen::MatrixXd m(samples, cols);
    for (int i = 0; i < samples; ++i) {
      for (int j = 0; j < cols; ++j)
        m(i, j) = scale * (0.1 + 0.2 * i) + j / 3.0;
    }
    return m;
  };
  record.reference_rad = filled(3, 1.0);
  record.output_rad = filled(3, 0.5 * trial);
  record.requested_torque_nm = filled(3, 1e-3);
  record.applied_torque_nm = filled(3, 2e-3);
  record.disturbance_wrench = filled(6, 0.0);
  record.qpos = filled(nq, 1.0 / 7.0);
  return record;
}

TrialMetrics TestMetrics(int trial, bool diverged = false) {
  TrialMetrics m;
  m.trial = trial;
  m.error_2norm = {0.1 * trial, 1.0 / 3.0, 0.0};
  m.error_rms_rad = {0.01 * trial, 2.0 / 3.0, 0.0};
  m.input_2norm = 0.1 + 0.2;
  m.saturated_samples = trial;
  m.diverged = diverged;
  m.law_gain = trial == 1 ? 0.5 : 0.0 / 0.0;
  m.elapsed_s = 0.123 * trial;  // wall time: must not reach summary.json
  return m;
}

class RunWriterTest : public ::testing::Test {
 protected:
  // Writes trials 1..count (the last one diverged if requested).
  void WriteRun(const fs::path& directory, int count, bool last_diverged,
                double elapsed_offset_s = 0.0) {
    RunWriter writer(TestScenario(), directory.string());
    for (int k = 1; k <= count; ++k) {
      TrialMetrics metrics = TestMetrics(k, last_diverged && k == count);
      metrics.elapsed_s += elapsed_offset_s;
      writer.AddTrial(TestRecord(k, 5, 2), metrics);
    }
    CampaignResult result;
    result.diverged = last_diverged;
    result.divergence_message = last_diverged ? "trial diverged" : "";
    result.warnings = {"a warning"};
    writer.Finish(result, 1.0 + elapsed_offset_s);
  }

  testing::TemporaryDirectory temp_dir_{"hbird_writer_"};
  const fs::path root_ = temp_dir_.path();
};

TEST_F(RunWriterTest, SummaryHasTheDocumentedShapeAndTypes) {
  WriteRun(root_ / "run", 2, false);
  const Json summary =
      Json::parse(testing::FileText(root_ / "run/summary.json"));
  EXPECT_EQ(
      FirstKeys(summary, 4),
      (std::vector<std::string>{"scenario", "law", "provenance", "trials"}));
  EXPECT_EQ(summary["scenario"], "writer_test");
  EXPECT_EQ(summary["law"], "norm-optimal");

  const Json& provenance = summary["provenance"];
  EXPECT_EQ(
      KeysOf(provenance),
      (std::vector<std::string>{"hbird_version", "mujoco_version",
                                "scenario_sha256", "model_sha256", "seed"}));
  EXPECT_EQ(provenance["hbird_version"], kVersion);
  EXPECT_EQ(provenance["mujoco_version"], mj_versionString());
  EXPECT_EQ(provenance["scenario_sha256"],
            Sha256Hex(testing::FileText(root_ / "run/scenario.yaml")));
  EXPECT_TRUE(provenance["seed"].is_number_integer());
  EXPECT_EQ(provenance["seed"], 42);

  ASSERT_TRUE(summary["trials"].is_array());
  ASSERT_EQ(summary["trials"].size(), 2u);
  for (const Json& trial : summary["trials"]) {
    EXPECT_EQ(FirstKeys(trial, 6),
              (std::vector<std::string>{"trial", "error_2norm", "error_rms_rad",
                                        "input_2norm", "saturated_samples",
                                        "diverged"}));
    EXPECT_TRUE(trial["trial"].is_number_integer());
    for (const char* metric : {"error_2norm", "error_rms_rad"}) {
      EXPECT_EQ(KeysOf(trial[metric]),
                (std::vector<std::string>{"roll", "pitch", "yaw"}));
      for (const auto& [unused, value] : trial[metric].items()) {
        EXPECT_TRUE(value.is_number_float()) << metric;
      }
    }
    EXPECT_TRUE(trial["input_2norm"].is_number_float());
    EXPECT_TRUE(trial["saturated_samples"].is_number_integer());
    EXPECT_TRUE(trial["diverged"].is_boolean());
  }
  // Numbers survive exactly (shortest round-trip text).
  EXPECT_EQ(summary["trials"][0]["error_2norm"]["pitch"].get<double>(),
            1.0 / 3.0);
  EXPECT_EQ(summary["trials"][0]["input_2norm"].get<double>(), 0.1 + 0.2);
  // NaN gain is null (JSON has no NaN).
  EXPECT_TRUE(summary["trials"][1]["law_gain"].is_null());
  EXPECT_THAT(testing::FileText(root_ / "run/summary.json"),
              Not(HasSubstr("elapsed")));
}

TEST_F(RunWriterTest, EventsAreRecordedPerTrialInTheCsvAndTheSummary) {
  Scenario scenario = TestScenario();
  scenario.events = {{"payload, heavy",
                      2,
                      0,
                      {{"perturbation.mass_scale", "1.5", ""}},
                      false,
                      EventModel::kFixed},
                     {"reset", 3, 3, {}, true, EventModel::kFollows}};
  RunWriter writer(scenario, (root_ / "events").string());
  const std::vector<std::vector<std::string>> covering = {
      {}, {"payload, heavy"}, {"payload, heavy", "reset"}};
  for (int k = 1; k <= 3; ++k) {
    TrialMetrics metrics = TestMetrics(k);
    metrics.events = covering[k - 1];
    writer.AddTrial(TestRecord(k, 5, 2), metrics);
  }
  writer.Finish(CampaignResult{}, 1.0);
  std::istringstream csv(testing::FileText(root_ / "events/trials.csv"));
  std::vector<std::string> lines;
  for (std::string line; std::getline(csv, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_TRUE(lines[0].ends_with(",law_gain,events")) << lines[0];
  EXPECT_TRUE(lines[1].ends_with(",")) << lines[1];  // no event: empty
  // A name with a comma is quoted; names are ';'-separated.
  EXPECT_TRUE(lines[3].ends_with(",\"payload, heavy;reset\"")) << lines[3];
  const Json summary =
      Json::parse(testing::FileText(root_ / "events/summary.json"));
  EXPECT_EQ(summary["trials"][2]["events"], Json({"payload, heavy", "reset"}));
  ASSERT_EQ(summary["events"].size(), 2u);
  EXPECT_EQ(summary["events"][0]["set"]["perturbation.mass_scale"], "1.5");
  EXPECT_EQ(summary["events"][1]["to_trial"], 3);
  EXPECT_EQ(summary["events"][1]["reset_law"], true);
  EXPECT_EQ(summary["events"][1]["model_follows"], true);
}

TEST_F(RunWriterTest, SameDataGivesByteIdenticalFilesExceptTiming) {
  WriteRun(root_ / "a", 3, false, 0.0);
  WriteRun(root_ / "b", 3, false, 5.0);  // different wall times
  std::vector<std::string> names_a, names_b;
  for (const auto& entry : fs::directory_iterator(root_ / "a")) {
    names_a.push_back(entry.path().filename().string());
  }
  for (const auto& entry : fs::directory_iterator(root_ / "b")) {
    names_b.push_back(entry.path().filename().string());
  }
  std::sort(names_a.begin(), names_a.end());
  std::sort(names_b.begin(), names_b.end());
  ASSERT_EQ(names_a, names_b);
  EXPECT_EQ(names_a,
            (std::vector<std::string>{
                "scenario.yaml", "summary.json", "timing.json", "trial_001.csv",
                "trial_002.csv", "trial_003.csv", "trials.csv"}));
  for (const std::string& name : names_a) {
    if (name == "timing.json") {
      EXPECT_NE(testing::FileText(root_ / "a" / name),
                testing::FileText(root_ / "b" / name));
    } else {
      EXPECT_EQ(testing::FileText(root_ / "a" / name),
                testing::FileText(root_ / "b" / name))
          << name;
    }
  }
}

TEST_F(RunWriterTest, LeavesNoTemporaryFiles) {
  WriteRun(root_ / "run", 3, true);
  for (const auto& entry : fs::directory_iterator(root_ / "run")) {
    EXPECT_THAT(entry.path().filename().string(), Not(HasSubstr(".tmp")))
        << entry.path();
  }
}

TEST_F(RunWriterTest, SummaryIsValidAfterEveryTrial) {
  RunWriter writer(TestScenario(), (root_ / "run").string());
  const fs::path summary_path = root_ / "run/summary.json";
  Json summary = Json::parse(testing::FileText(summary_path));
  EXPECT_TRUE(summary["trials"].empty());
  EXPECT_EQ(summary["finished"], false);

  writer.AddTrial(TestRecord(1, 4, 2), TestMetrics(1));
  summary = Json::parse(testing::FileText(summary_path));
  EXPECT_EQ(summary["trials"].size(), 1u);
  EXPECT_EQ(summary["finished"], false);

  writer.AddTrial(TestRecord(2, 4, 2), TestMetrics(2, /*diverged=*/true));
  CampaignResult result;
  result.diverged = true;
  result.divergence_message = "trial 2 diverged: tilt 0.8 rad";
  writer.Finish(result, 2.0);
  summary = Json::parse(testing::FileText(summary_path));
  EXPECT_EQ(summary["finished"], true);
  EXPECT_EQ(summary["diverged"], true);
  EXPECT_EQ(summary["trials"][1]["diverged"], true);
  EXPECT_EQ(summary["divergence_message"], "trial 2 diverged: tilt 0.8 rad");
  EXPECT_EQ(writer.summary_path(), summary_path.string());
}

TEST_F(RunWriterTest, TrialCsvHasDocumentedColumnsAndExactValues) {
  WriteRun(root_ / "run", 1, false);
  std::istringstream csv(testing::FileText(root_ / "run/trial_001.csv"));
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header,
            "t_s,r_roll_rad,r_pitch_rad,r_yaw_rad,y_roll_rad,y_pitch_rad,"
            "y_yaw_rad,ym_roll_rad,ym_pitch_rad,ym_yaw_rad,"
            "u_req_roll_nm,u_req_pitch_nm,u_req_yaw_nm,"
            "u_applied_roll_nm,u_applied_pitch_nm,u_applied_yaw_nm,fx_n,fy_n,"
            "fz_n,tx_nm,ty_nm,tz_nm,qpos_0,qpos_1");
  std::vector<std::string> rows;
  for (std::string row; std::getline(csv, row);) rows.push_back(row);
  ASSERT_EQ(rows.size(), 5u);
  // Row 1, column r_pitch_rad = 1.0 * (0.1 + 0.2) + 1/3, bit for bit.
  std::istringstream row(rows[1]);
  std::string cell;
  std::getline(row, cell, ',');
  std::getline(row, cell, ',');
  std::getline(row, cell, ',');
  EXPECT_EQ(std::stod(cell), (0.1 + 0.2) + 1.0 / 3.0);

  std::istringstream trials(testing::FileText(root_ / "run/trials.csv"));
  std::getline(trials, header);
  EXPECT_EQ(header,
            "trial,error_2norm_roll_rad,error_2norm_pitch_rad,"
            "error_2norm_yaw_rad,error_rms_roll_rad,error_rms_pitch_rad,"
            "error_rms_yaw_rad,input_2norm_nm,saturated_samples,diverged,"
            "law_gain");
}

TEST_F(RunWriterTest, TrialsCsvLeavesValuesWithoutMeaningEmpty) {
  {
    RunWriter writer(TestScenario(), (root_ / "run").string());
    writer.AddTrial(TestRecord(1, 4, 2), TestMetrics(1));
    TrialMetrics last = TestMetrics(2, /*diverged=*/true);
    last.error_2norm = {std::nan(""), std::nan(""), std::nan("")};
    writer.AddTrial(TestRecord(2, 4, 2), last);
  }
  std::istringstream trials(testing::FileText(root_ / "run/trials.csv"));
  std::string header, first, second;
  std::getline(trials, header);
  std::getline(trials, first);
  std::getline(trials, second);
  // Trial 1 has a successor: its gain 0.5 is written; 0.1 + 0.2 exactly.
  EXPECT_EQ(first,
            "1,0.1,0.3333333333333333,0,0.01,0.6666666666666666,0,"
            "0.30000000000000004,1,0,0.5");
  // Trial 2 diverged (no norms) and is the last (no gain): empty, not nan.
  EXPECT_EQ(second, "2,,,,0.02,0.6666666666666666,0,0.30000000000000004,2,1,");
  EXPECT_THAT(testing::FileText(root_ / "run/trials.csv"),
              Not(HasSubstr("nan")));
}

TEST_F(RunWriterTest, TrialCsvReadsBackAsTheRecordWritten) {
  TrialRecord written = TestRecord(2, 6, 3);
  // Every matrix distinct, so a column read into the wrong place shows.
  written.measured_rad = written.output_rad.array() + 1.0 / 9.0;
  written.disturbance_wrench = written.qpos.replicate(1, 2).array() * -3.0;
  written.disturbance_wrench(4, 5) = -HUGE_VAL;  // survives as "-inf"
  {
    RunWriter writer(TestScenario(), (root_ / "run").string());
    writer.AddTrial(written, TestMetrics(2));
  }
  const TrialRecord read =
      ReadTrialCsv((root_ / "run/trial_002.csv").string(), 2);
  EXPECT_EQ(read.trial, 2);
  EXPECT_EQ(read.time_s, written.time_s);
  EXPECT_EQ(read.reference_rad, written.reference_rad);
  EXPECT_EQ(read.output_rad, written.output_rad);
  EXPECT_EQ(read.measured_rad, written.measured_rad);
  EXPECT_EQ(read.requested_torque_nm, written.requested_torque_nm);
  EXPECT_EQ(read.applied_torque_nm, written.applied_torque_nm);
  EXPECT_EQ(read.disturbance_wrench, written.disturbance_wrench);
  EXPECT_EQ(read.qpos, written.qpos);
}

TEST_F(RunWriterTest, RejectsRecordWithWrongShape) {
  RunWriter writer(TestScenario(), (root_ / "run").string());
  TrialRecord record = TestRecord(1, 5, 2);
  record.output_rad.resize(4, 3);
  EXPECT_THROW(writer.AddTrial(record, TestMetrics(1)), std::invalid_argument);
}

TEST_F(RunWriterTest, MovesAnEarlierRunAsideAndKeepsOtherFiles) {
  fs::create_directories(root_ / "run");
  std::ofstream(root_ / "run/trial_099.csv") << "earlier\n";
  std::ofstream(root_ / "run/summary.json") << "{}\n";
  std::ofstream(root_ / "run/convergence.png") << "png\n";
  std::ofstream(root_ / "run/summary.json.tmp.12.ab") << "torn\n";
  std::ofstream(root_ / "run/notes.txt") << "mine\n";
  RunWriter writer(TestScenario(), (root_ / "run").string());
  ASSERT_TRUE(writer.previous_results().has_value());
  const fs::path aside = *writer.previous_results();
  EXPECT_EQ(aside.parent_path(), fs::absolute(root_));
  EXPECT_TRUE(aside.filename().string().starts_with("run.prev-"));
  EXPECT_EQ(testing::FileText(aside / "trial_099.csv"), "earlier\n");
  EXPECT_EQ(testing::FileText(aside / "summary.json"), "{}\n");
  EXPECT_TRUE(fs::exists(aside / "convergence.png"));
  EXPECT_TRUE(fs::exists(aside / "summary.json.tmp.12.ab"));
  EXPECT_FALSE(fs::exists(root_ / "run/trial_099.csv"));
  EXPECT_EQ(testing::FileText(root_ / "run/notes.txt"),
            "mine\n");  // not ours: kept
  EXPECT_FALSE(fs::exists(aside / "notes.txt"));

  // A fresh directory, or one with no results, moves nothing.
  RunWriter fresh(TestScenario(), (root_ / "fresh").string());
  EXPECT_FALSE(fresh.previous_results().has_value());
}

TEST(PaperTablesTest, TableAndLawFindTheRowGroup) {
  ASSERT_NE(FindPaperEntry(3, "norm-optimal"), nullptr);
  EXPECT_EQ(FindPaperEntry(3, "norm-optimal")->scenario, "paper_noilc");
  EXPECT_EQ(FindPaperEntry(4, "norm-optimal")->scenario, "paper_noilc_gust");
  EXPECT_EQ(FindPaperEntry(4, "gradient-optimal")->scenario, "paper_gilc_gust");
  EXPECT_EQ(FindPaperEntry(3, "p-type"), nullptr);
  EXPECT_EQ(FindPaperEntry(0, "norm-optimal"), nullptr);
  EXPECT_EQ(FindPaperTable(2), nullptr);
  // The paper's trial-1 value of Table 3 is the same for both laws.
  EXPECT_EQ(FindPaperEntry(3, "gradient-optimal")->paper_values[0][0],
            FindPaperEntry(3, "norm-optimal")->paper_values[0][0]);
}

TEST_F(RunWriterTest, UnwritableDirectoryIsOneLineNamingThePath) {
  std::ofstream(root_ / "file") << "x";  // a file where a directory must go
  const std::string directory = (root_ / "file/run").string();
  try {
    RunWriter writer(TestScenario(), directory);
    FAIL() << "expected OutputError";
  } catch (const OutputError& error) {
    const std::string message = error.what();
    EXPECT_THAT(message, HasSubstr(directory)) << message;
    EXPECT_THAT(message, Not(HasSubstr("\n")));
  }
}

}  // namespace
}  // namespace hbird
