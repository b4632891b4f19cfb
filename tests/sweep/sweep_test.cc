// Sweeps: enumeration, worker-count independence, shards merged (also via
// GNU parallel and the hbird binary) equal to the single run, and --resume.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

#include "hbird/scenario/scenario_file.h"
#include "hbird/sweep/sweep_runner.h"
#include "hbird/sweep/sweep_spec.h"
#include "tests/support/file_text.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;

namespace fs = std::filesystem;

class SweepTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // Tiny: 6 cases of 4 trials of 2 s at 20 ms (N = 100 per channel).
    file_ = (dir_ / "tiny.yaml").string();
    std::ofstream(file_) << testing::TinyCampaignYaml("tiny", 4) << R"(sweep:
  grid:
    perturbation.inertia_scale: {logspace: [0.5, 2, 3], format: "[{}, {}, 1]"}
    law: [{name: gradient-optimal}, {name: norm-optimal, settings: {r: 1.0e-4}}]
)";
  }

  SweepOutcome Run(const std::string& out, int workers, Shard shard = {},
                   bool resume = false) {
    SweepOptions options;
    options.file = file_;
    options.output_directory = (dir_ / out).string();
    options.workers = workers;
    options.shard = shard;
    options.resume = resume;
    options.quiet = true;
    std::ostringstream err;
    return RunSweep(options, testing::BuiltinLaws(), err);
  }
  std::string Table(const std::string& out) {
    return testing::FileText(dir_ / out / "sweep.csv") +
           testing::FileText(dir_ / out / "sweep.json");
  }

  testing::TemporaryDirectory temp_dir_{"hbird_sweep_"};
  const fs::path dir_ = temp_dir_.path();
  std::string file_;
};

TEST_F(SweepTest, GridEnumeratesTheCartesianProductLastKeyFastest) {
  const SweepSpec spec = LoadSweepSpec(file_, {}, testing::BuiltinLaws());
  ASSERT_EQ(spec.cases.size(), 6u);
  EXPECT_EQ(spec.cases[1].overrides[0],
            "perturbation.inertia_scale=[0.5, 0.5, 1]");
  EXPECT_EQ(spec.cases[1].parameters[1].label, "norm-optimal");
  EXPECT_EQ(spec.cases[2].parameters[0].value, 1.0);
  EXPECT_EQ(CaseScenario(spec, spec.cases[5], {}, testing::BuiltinLaws())
                .perturbation.inertia_scale,
            (Vec3{2, 2, 1}));
  EXPECT_THROW(LoadSweepSpec(file_, {"sweep.grid.law=[{name: no-such-law}]"},
                             testing::BuiltinLaws()),
               ScenarioError);
}

// A labelled list value: the key gets `value`, tables and plots `label` and
// `number` (here a whole feedback map at its natural frequency).
TEST_F(SweepTest, LabelledGridValueSetsTheKeyAndCarriesItsNumber) {
  const std::string grid =
      "sweep.grid={feedback: [{label: w1, number: 1.5, value: {enabled: true, "
      "kp_nm_per_rad: [0.03, 0.03, 0.2], kd_nms_per_rad: [0.02, 0.02, "
      "0.085]}}]}";
  const SweepSpec spec = LoadSweepSpec(file_, {grid}, testing::BuiltinLaws());
  ASSERT_EQ(spec.cases.size(), 1u);
  EXPECT_EQ(spec.cases[0].parameters[0].label, "w1");
  EXPECT_EQ(spec.cases[0].parameters[0].value, 1.5);
  const Scenario scenario =
      CaseScenario(spec, spec.cases[0], {}, testing::BuiltinLaws());
  EXPECT_EQ(scenario.feedback.kp_nm_per_rad, (Vec3{0.03, 0.03, 0.2}));
  EXPECT_THROW(
      LoadSweepSpec(file_,
                    {"sweep.grid={feedback: [{label: w, number: fast, value: "
                     "{enabled: false}}]}"},
                    testing::BuiltinLaws()),
      ScenarioError);
}

TEST_F(SweepTest, MonteCarloDrawsDependOnlyOnSeedAndIndex) {
  const std::vector<std::string> mc = {
      "sweep.grid=",
      "sweep.monte_carlo={cases: 5, seed: 3, parameters: "
      "{perturbation.mass_scale: {uniform: [0.5, 1.5]}, "
      "perturbation.input_delay_samples: {choice: [0, 1, 2]}}}"};
  const SweepSpec a =
      LoadSweepSpec(file_, {"sweep.grid=", mc[1]}, testing::BuiltinLaws());
  const SweepSpec b =
      LoadSweepSpec(file_, {"sweep.grid=", mc[1]}, testing::BuiltinLaws());
  ASSERT_EQ(a.cases.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i)
    EXPECT_EQ(a.cases[i].overrides, b.cases[i].overrides);
  EXPECT_NE(a.cases[0].overrides, a.cases[1].overrides);
  for (const SweepCase& c : a.cases) {
    const double m = *c.parameters[0].value;
    EXPECT_GE(m, 0.5);
    EXPECT_LT(m, 1.5);
  }
}

// A sweep section reads numbers with the scenario's grammar
// (yaml_scalars.h): a quoted number is a string, an integer has no fraction.
TEST_F(SweepTest, SweepNumbersFollowTheScenarioGrammar) {
  const auto error_of = [this](const std::string& monte_carlo) {
    try {
      LoadSweepSpec(file_, {"sweep.grid=", "sweep.monte_carlo=" + monte_carlo},
                    testing::BuiltinLaws());
    } catch (const ScenarioError& error) {
      return std::string(error.what());
    }
    return std::string();
  };
  const std::string draw =
      "parameters: {perturbation.mass_scale: {uniform: [0.5, 1.5]}}";
  EXPECT_EQ(error_of("{cases: 3, " + draw + "}"), "");
  EXPECT_THAT(
      error_of("{cases: \"3\", " + draw + "}"),
      HasSubstr("sweep.monte_carlo.cases: expected an integer in [1, "));
  EXPECT_THAT(
      error_of("{cases: 2.0, " + draw + "}"),
      HasSubstr("sweep.monte_carlo.cases: expected an integer in [1, "));
  EXPECT_THAT(error_of("{cases: 3, seed: \"7\", " + draw + "}"),
              HasSubstr("sweep.monte_carlo.seed: expected an integer >= 0"));
  EXPECT_THAT(error_of("{cases: 3, parameters: {perturbation.mass_scale: "
                       "{uniform: [\"0.5\", 1.5]}}}"),
              HasSubstr("perturbation.mass_scale.uniform[0]: expected a finite "
                        "number"));
}

TEST_F(SweepTest, OneAndTwoWorkersAndMergedShardsGiveIdenticalTables) {
  const SweepOutcome one = Run("one", 1);
  EXPECT_EQ(one.cases_run, 6);
  EXPECT_EQ(one.cases_failed, 0);
  Run("two", 2);
  EXPECT_EQ(Table("one"), Table("two"));
  Run("s1", 2, Shard{1, 2});
  Run("s2", 1, Shard{2, 2});
  EXPECT_NE(Table("s1"), Table("one"));  // a shard alone is not the sweep
  MergeSweepDirectories({(dir_ / "s1").string(), (dir_ / "s2").string()},
                        (dir_ / "merged").string());
  EXPECT_EQ(Table("merged"), Table("one"));
  // Incomplete or mixed inputs are refused.
  EXPECT_THROW(
      MergeSweepDirectories({(dir_ / "s1").string()}, (dir_ / "m2").string()),
      ScenarioError);
}

TEST_F(SweepTest, ResumeKeepsFinishedCasesAndRunsOnlyTheRest) {
  Run("full", 2);
  // An interrupted run: only shard 1/2's cases were written.
  Run("partial", 2, Shard{1, 2});
  const fs::path kept = dir_ / "partial" / "cases" / "case_00000.json";
  const auto written = fs::last_write_time(kept);
  SweepOutcome resumed = Run("partial", 2, Shard{}, /*resume=*/true);
  EXPECT_EQ(resumed.cases_skipped, 3);
  EXPECT_EQ(resumed.cases_run, 3);
  EXPECT_EQ(fs::last_write_time(kept), written);
  EXPECT_EQ(Table("partial"), Table("full"));
  // The outcome holds the directory (for its report) until it lets go.
  ASSERT_NE(resumed.lock, nullptr);
  EXPECT_THROW(Run("partial", 2, Shard{}, true), std::runtime_error);
  resumed.lock.reset();
  EXPECT_EQ(Run("partial", 2, Shard{}, true).cases_run, 0);
}

TEST_F(SweepTest, TwoShardsThroughGnuParallelMergeToTheSingleRun) {
  if (std::system("command -v parallel >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "GNU parallel missing (scripts/setup.sh installs it)";
  }
  const std::string hbird = HBIRD_TEST_BINARY;
  const std::string d = dir_.string();
  Run("single", 2);
  const std::string shards =
      "parallel --halt now,fail=1 '" + hbird + " sweep " + file_ +
      " -q -j 1 --shard {}/2 --out " + d + "/shard{}' ::: 1 2 >/dev/null";
  ASSERT_EQ(std::system(shards.c_str()), 0) << shards;
  const std::string merge = hbird + " merge " + d + "/shard1 " + d +
                            "/shard2 --out " + d + "/merged >/dev/null";
  ASSERT_EQ(std::system(merge.c_str()), 0) << merge;
  EXPECT_EQ(Table("merged"), Table("single"));
}

// Hand-written case files (no campaign): merge checks every field it reads
// before writing anything.
TEST_F(SweepTest, MergeRefusesWronglyTypedOrOutOfRangeCasesBeforeWriting) {
  auto write_cases = [&](const std::string& directory,
                         const std::string& second_case) {
    fs::create_directories(dir_ / directory / "cases");
    const std::string common =
        R"("sweep_id": "abc", "sweep_name": "n", "mode": "grid", "law": "x",
           "error": "", "total_cases": 2, "keys": ["trials"],
           "parameters": [{"label": "1", "value": 1}])";
    std::ofstream(dir_ / directory / "cases/case_00000.json")
        << "{" << common << R"(, "case": 0})";
    std::ofstream(dir_ / directory / "cases/case_00001.json")
        << "{" << common << ", \"case\": " << second_case << "}";
  };
  write_cases("good", "1");
  EXPECT_NO_THROW(MergeSweepDirectories({(dir_ / "good").string()},
                                        (dir_ / "good_out").string()));
  EXPECT_TRUE(fs::exists(dir_ / "good_out/sweep.json"));
  for (const auto& [name, value, expected] :
       {std::tuple{"typed", "\"one\"", "case: expected an integer"},
        std::tuple{"range", "7",
                   "case: expected an integer in [0, "
                   "total_cases)"}}) {
    write_cases(name, value);
    const fs::path out = dir_ / (std::string(name) + "_out");
    try {
      MergeSweepDirectories({(dir_ / name).string()}, out.string());
      ADD_FAILURE() << name << ": expected ScenarioError";
    } catch (const ScenarioError& error) {
      EXPECT_THAT(std::string(error.what()), HasSubstr(expected))
          << error.what();
      EXPECT_THAT(std::string(error.what()), HasSubstr("case_00001.json"))
          << error.what();
    }
    EXPECT_FALSE(fs::exists(out / "sweep.json")) << name;
  }
}

// One case of a sweep table as the case files hold it.
nlohmann::json TableCase(int index, const nlohmann::json& trials_to_10) {
  return {
      {"case", index},
      {"parameters",
       {{{"key", "perturbation.mass_scale"}, {"label", "1.5"}, {"value", 1.5}},
        {{"key", "law"}, {"label", "norm-optimal"}, {"value", nullptr}}}},
      {"law", "norm-optimal"},
      {"measured",
       {{"diverged", true},
        {"monotone", false},
        {"final_ratio", nullptr},
        {"rate", nullptr},
        {"last_ratio", nullptr},
        {"trials_to_10_percent", trials_to_10},
        {"trials_to_1_percent", nullptr}}},
      {"predicted", {{"error", "no first trial"}}},
      {"agree", false},
      {"error", ""}};
}

TEST(SweepTableCsvTest, NoRepeatedLawColumnAndEmptyWhereNoValue) {
  nlohmann::json table = {
      {"keys", {"perturbation.mass_scale", "law"}},
      {"cases", {TableCase(0, nullptr), TableCase(1, -1), TableCase(2, 4)}}};
  std::istringstream csv(SweepTableCsv(table));
  std::string header;
  std::getline(csv, header);
  // The swept `law` column is the law's name: no law_name beside it.
  EXPECT_EQ(
      header,
      "case,perturbation.mass_scale,law,diverged,monotone,final_ratio,"
      "rate,last_ratio,trials_to_10_percent,trials_to_1_percent,"
      "predicted_final_ratio,predicted_rate,predicted_spectral_radius,"
      "predicted_norm_2,predicted_monotone,certified_monotone,agree,error");
  std::string row;
  std::getline(csv, row);
  EXPECT_EQ(row, "0,1.5,norm-optimal,1,0,,,,,,,,,,,,0,");
  std::getline(csv, row);  // -1 (case files written before): never reached
  EXPECT_EQ(row, "1,1.5,norm-optimal,1,0,,,,,,,,,,,,0,");
  std::getline(csv, row);
  EXPECT_EQ(row, "2,1.5,norm-optimal,1,0,,,,4,,,,,,,,0,");

  // Without a swept law the law's name has its own column.
  table["keys"] = {"perturbation.mass_scale"};
  for (auto& c : table["cases"]) c["parameters"].erase(1);
  std::istringstream single(SweepTableCsv(table));
  std::getline(single, header);
  EXPECT_EQ(header.rfind("case,perturbation.mass_scale,law_name,diverged,", 0),
            0u)
      << header;
}

}  // namespace
}  // namespace hbird
