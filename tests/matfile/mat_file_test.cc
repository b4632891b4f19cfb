// run.mat and sweep.mat read back through libmatio agree with the JSON they
// were written from: the same doubles, shapes, strings and provenance.
#include <gtest/gtest.h>
#include <matio.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "hbird/matfile/sweep_mat.h"
#include "hbird/output/run_directory.h"
#include "tests/support/run_process.h"
#include "tests/support/temp_dir.h"

namespace hbird {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

struct MatCloser {
  void operator()(mat_t* file) const { Mat_Close(file); }
};
struct VarFreer {
  void operator()(matvar_t* variable) const { Mat_VarFree(variable); }
};

// A field of a struct variable (owned by the struct).
matvar_t* Field(matvar_t* parent, const char* name, std::size_t index = 0) {
  matvar_t* field = Mat_VarGetStructFieldByName(parent, name, index);
  EXPECT_NE(field, nullptr) << "no field " << name;
  return field;
}

double At(matvar_t* matrix, std::size_t row, std::size_t col) {
  EXPECT_EQ(matrix->class_type, MAT_C_DOUBLE);
  return static_cast<const double*>(matrix->data)[col * matrix->dims[0] + row];
}

std::string Text(matvar_t* chars) {
  EXPECT_EQ(chars->class_type, MAT_C_CHAR);
  return std::string(static_cast<const char*>(chars->data), chars->nbytes);
}

// JSON numbers as the writer reads them: null is NaN.
void ExpectSameNumber(double mat, const Json& json, const std::string& what) {
  if (json.is_null()) {
    EXPECT_TRUE(std::isnan(mat)) << what;
  } else {
    EXPECT_EQ(mat, json.get<double>()) << what;
  }
}

class MatFileTest : public ::testing::Test {
 protected:
  void SetUp() override { root_ = temp_.path(); }

  std::unique_ptr<matvar_t, VarFreer> ReadVariable(const fs::path& file,
                                                   const char* name) {
    const std::unique_ptr<mat_t, MatCloser> mat(
        Mat_Open(file.c_str(), MAT_ACC_RDONLY));
    EXPECT_NE(mat, nullptr) << file;
    if (!mat) return nullptr;
    EXPECT_EQ(Mat_GetVersion(mat.get()), MAT_FT_MAT5);
    return std::unique_ptr<matvar_t, VarFreer>(Mat_VarRead(mat.get(), name));
  }

  ::hbird::testing::TemporaryDirectory temp_{"hbird_mat_"};
  fs::path root_;
};

TEST_F(MatFileTest, RunMatAgreesWithSummaryJsonAndTrialFiles) {
  const fs::path dir = root_ / "run";
  const testing::ProcessResult run = testing::RunProcess(
      {HBIRD_TEST_BINARY, "run",
       std::string(HBIRD_SOURCE_DIR) + "/scenarios/paper_gilc.yaml", "--out",
       dir.string(), "--set", "trials=3", "--set", "timing.trial_length_s=2",
       "--no-plots", "-q", "--mat"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::ifstream in(dir / "summary.json");
  const Json summary = Json::parse(in);
  const Json& trials = summary["trials"];
  ASSERT_EQ(trials.size(), 3u);

  const auto run_var = ReadVariable(dir / "run.mat", "run");
  ASSERT_NE(run_var, nullptr);
  ASSERT_EQ(run_var->class_type, MAT_C_STRUCT);
  EXPECT_EQ(Text(Field(run_var.get(), "scenario")), summary["scenario"]);
  EXPECT_EQ(Text(Field(run_var.get(), "law")), summary["law"]);

  matvar_t* table = Field(run_var.get(), "trials");
  matvar_t* norms = Field(table, "error_2norm_rad");
  matvar_t* rms = Field(table, "error_rms_rad");
  ASSERT_EQ(norms->rank, 2);
  ASSERT_EQ(norms->dims[0], 3u);  // K x 3
  ASSERT_EQ(norms->dims[1], 3u);
  const char* channels[] = {"roll", "pitch", "yaw"};
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(At(Field(table, "trial"), k, 0),
              trials[k]["trial"].get<double>());
    for (std::size_t c = 0; c < 3; ++c) {
      ExpectSameNumber(At(norms, k, c), trials[k]["error_2norm"][channels[c]],
                       "error_2norm");
      ExpectSameNumber(At(rms, k, c), trials[k]["error_rms_rad"][channels[c]],
                       "error_rms_rad");
    }
    ExpectSameNumber(At(Field(table, "input_2norm_nm"), k, 0),
                     trials[k]["input_2norm"], "input_2norm");
    ExpectSameNumber(At(Field(table, "saturated_samples"), k, 0),
                     trials[k]["saturated_samples"], "saturated_samples");
    ExpectSameNumber(At(Field(table, "law_gain"), k, 0), trials[k]["law_gain"],
                     "law_gain");
    matvar_t* diverged = Field(table, "diverged");
    EXPECT_TRUE(diverged->isLogical);
    EXPECT_EQ(static_cast<const std::uint8_t*>(diverged->data)[k],
              trials[k]["diverged"].get<bool>() ? 1 : 0);
  }
  // The learning worked, so the numbers are not zeros by accident.
  EXPECT_LT(At(norms, 2, 1), At(norms, 0, 1));

  // Time series: the trial CSV's columns, read independently.
  matvar_t* series = Field(run_var.get(), "time_series");
  ASSERT_EQ(series->dims[1], 3u);
  const TrialRecord first = ReadTrialCsv((dir / "trial_001.csv").string(), 1);
  matvar_t* output = Field(series, "output_rad", 0);
  ASSERT_EQ(output->dims[0], static_cast<std::size_t>(first.output_rad.rows()));
  ASSERT_EQ(output->dims[1], 3u);
  for (Eigen::Index n = 0; n < first.output_rad.rows(); n += 17) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(At(output, n, c), first.output_rad(n, c));
    }
  }
  EXPECT_EQ(At(Field(series, "t_s", 2), 1, 0), first.time_s(1));
  EXPECT_EQ(At(Field(series, "trial", 2), 0, 0), 3.0);

  // Settings and provenance.
  std::ifstream yaml(dir / "scenario.yaml", std::ios::binary);
  EXPECT_EQ(Text(Field(run_var.get(), "scenario_yaml")),
            std::string(std::istreambuf_iterator<char>(yaml), {}));
  matvar_t* provenance = Field(run_var.get(), "provenance");
  EXPECT_EQ(Text(Field(provenance, "scenario_sha256")),
            summary["provenance"]["scenario_sha256"]);
  EXPECT_EQ(Text(Field(provenance, "hbird_version")),
            summary["provenance"]["hbird_version"]);
  matvar_t* seed = Field(provenance, "seed");
  ASSERT_EQ(seed->class_type, MAT_C_UINT64);
  EXPECT_EQ(*static_cast<const std::uint64_t*>(seed->data),
            summary["provenance"]["seed"].get<std::uint64_t>());
  EXPECT_EQ(Text(Field(Field(run_var.get(), "units"), "t_s")), "s");

  // The same run directory gives the same bytes (no date in the header).
  std::ifstream before_in(dir / "run.mat", std::ios::binary);
  const std::string before(std::istreambuf_iterator<char>(before_in), {});
  const testing::ProcessResult again =
      testing::RunProcess({HBIRD_TEST_BINARY, "report", dir.string(), "--mat"});
  ASSERT_EQ(again.exit_code, 0) << again.output;
  std::ifstream after_in(dir / "run.mat", std::ios::binary);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(after_in), {}), before);
  EXPECT_FALSE(fs::exists(dir / "run.mat.partial"));
  EXPECT_FALSE(fs::exists(dir / "run.mat.tmp"));
}

// run.mat says which events each trial flew, as summary.json does; a
// trial with none has an empty string.
TEST_F(MatFileTest, RunMatNamesEachTrialsEvents) {
  const fs::path dir = root_ / "run";
  const testing::ProcessResult run = testing::RunProcess(
      {HBIRD_TEST_BINARY, "run",
       std::string(HBIRD_SOURCE_DIR) + "/scenarios/events_gust.yaml", "--out",
       dir.string(), "--set", "trials=6", "--set", "timing.trial_length_s=1",
       "--set", "output.time_series=false", "--no-plots", "-q", "--mat"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto run_var = ReadVariable(dir / "run.mat", "run");
  ASSERT_NE(run_var, nullptr);
  matvar_t* events = Field(Field(run_var.get(), "trials"), "events");
  ASSERT_NE(events, nullptr);
  ASSERT_EQ(events->class_type, MAT_C_CELL);
  ASSERT_EQ(events->dims[0], 6u);
  for (int k = 0; k < 6; ++k) {
    matvar_t* cell = Mat_VarGetCell(events, k);
    ASSERT_NE(cell, nullptr);
    const std::string text = cell->nbytes == 0 ? "" : Text(cell);
    // The gust covers trials 5 onwards (events_gust.yaml).
    EXPECT_EQ(text, k + 1 >= 5 ? "gust" : "") << "trial " << k + 1;
  }
}

TEST_F(MatFileTest, SweepMatAgreesWithSweepJson) {
  const fs::path dir = root_ / "sweep";
  fs::create_directories(dir);
  Json cases = Json::array();
  for (int i = 0; i < 3; ++i) {
    cases.push_back(
        {{"case", i},
         {"parameters",
          {{{"key", "perturbation.mass_scale"},
            {"label", std::to_string(0.5 + i)},
            {"value", 0.5 + i}},
           {{"key", "law"},
            {"label", i % 2 ? "gradient" : "p-type"},
            {"value", nullptr}}}},
         {"overrides", {"perturbation.mass_scale=" + std::to_string(0.5 + i)}},
         {"law", i % 2 ? "gradient" : "p-type"},
         {"error", ""},
         {"error_2norm",
          i == 1 ? Json{1.5, nullptr} : Json{1.5, 0.1 * i, 0.01}},
         {"measured",
          {{"diverged", i == 1},
           {"final_ratio", i == 1 ? Json(nullptr) : Json(0.1 * i / 3)},
           {"monotone", i != 1},
           {"trials_to_10_percent", i == 2 ? Json(3) : Json(-1)}}},
         {"predicted",
          {{"final_ratio", 0.3 / (i + 1)}, {"spectral_radius", 0.9}}},
         {"agree", i != 1}});
  }
  const Json table = {{"sweep_id", "id1"},
                      {"name", "masses"},
                      {"mode", "grid"},
                      {"total_cases", 3},
                      {"keys", {"perturbation.mass_scale", "law"}},
                      {"cases", cases}};
  std::ofstream(dir / "sweep.json") << table.dump();
  WriteSweepMat(dir.string());

  const auto sweep = ReadVariable(dir / "sweep.mat", "sweep");
  ASSERT_NE(sweep, nullptr);
  EXPECT_EQ(Text(Field(sweep.get(), "name")), "masses");
  matvar_t* c = Field(sweep.get(), "cases");
  matvar_t* values = Field(c, "parameter_value");
  ASSERT_EQ(values->dims[0], 3u);
  ASSERT_EQ(values->dims[1], 2u);
  matvar_t* norms = Field(c, "error_2norm_rad");
  ASSERT_EQ(norms->dims[1], 3u);  // the longest campaign
  for (std::size_t i = 0; i < 3; ++i) {
    const Json& json = cases[i];
    EXPECT_EQ(At(Field(c, "case"), i, 0), json["case"].get<double>());
    ExpectSameNumber(At(values, i, 0), json["parameters"][0]["value"], "value");
    EXPECT_TRUE(std::isnan(At(values, i, 1)));  // a law is no number
    ExpectSameNumber(At(Field(c, "final_ratio"), i, 0),
                     json["measured"]["final_ratio"], "final_ratio");
    ExpectSameNumber(At(Field(c, "trials_to_10_percent"), i, 0),
                     json["measured"]["trials_to_10_percent"], "trials_to_10");
    ExpectSameNumber(At(Field(c, "predicted_final_ratio"), i, 0),
                     json["predicted"]["final_ratio"], "predicted");
    for (std::size_t k = 0; k < 3; ++k) {
      const Json& norm = json["error_2norm"];
      ExpectSameNumber(At(norms, i, k), k < norm.size() ? norm[k] : Json(),
                       "error_2norm");
    }
    matvar_t* law_cell = Mat_VarGetCell(Field(c, "law"), static_cast<int>(i));
    ASSERT_NE(law_cell, nullptr);
    EXPECT_EQ(Text(law_cell), json["law"]);
    EXPECT_EQ(static_cast<const std::uint8_t*>(Field(c, "diverged")->data)[i],
              json["measured"]["diverged"].get<bool>() ? 1 : 0);
  }
  EXPECT_TRUE(std::isnan(At(Field(c, "predicted_norm_2"), 0, 0)));  // absent
}

}  // namespace
}  // namespace hbird
