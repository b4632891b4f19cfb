// `hbird identify` against independent truths: from records of the
// linearised stand (its lifted G built by DenseLiftedModel from the state
// space) it gives the Markov parameters back within 1% noise-free and
// within 10% under the realistic stand's measurement noise at the data
// length docs/identify.md states; norm-optimal learning with the identified
// model converges on a plant with +15% inertia and a 4 ms input delay the
// scenario's nominal plant does not have; the file records the data it came
// from (each file's SHA-256 equal to the bytes' own) and a residual equal
// to one recomputed from the records.
#include "hbird/cli/identify_command.h"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "hbird/base/exit_code.h"
#include "hbird/base/sha256.h"
#include "hbird/base/text_file.h"
#include "hbird/cli/commands.h"
#include "hbird/cli/rig_commands.h"
#include "hbird/ilc/linear_model.h"
#include "hbird/output/run_directory.h"
#include "hbird/scenario/scenario_error.h"
#include "hbird/scenario/scenario_file.h"
#include "hbird/trial/campaign.h"
#include "hbird/trial/campaign_setup.h"
#include "hbird/trial/lift_rows.h"
#include "hbird/trial/robust_region.h"
#include "tests/cli/identify_support.h"
#include "tests/support/temp_dir.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
using testing::kIdentifySamplePeriodS;
using testing::kIdentifySamples;

std::string IdentifyReadBack(const std::string& path) {
  return ReadTextFile(path, std::size_t{1} << 30);
}

// The nominal stand's linearised controller model, lifted, and its degrees.
struct LinearisedStand {
  DiscreteLinearModel model;
  std::vector<int> degrees;
  Eigen::MatrixXd g;
};

LinearisedStand LineariseIdentifyStand(const std::filesystem::path& dir,
                                       const std::string& yaml) {
  const std::string file = (dir / "stand.yaml").string();
  testing::WriteIdentifyText(file, yaml);
  const CampaignSetup setup =
      PrepareCampaign(LoadScenarioFile(file, testing::BuiltinLaws()));
  LinearisedStand stand{setup.model, setup.relative_degrees, {}};
  stand.g =
      DenseLiftedModel(stand.model, setup.num_samples, stand.degrees).matrix();
  return stand;
}

int RunIdentify(IdentifyOptions options, std::string* out_text = nullptr,
                std::string* err_text = nullptr) {
  std::ostringstream out, err;
  const int code = IdentifyCommand(options, testing::BuiltinLaws(), out, err);
  if (out_text) *out_text = out.str();
  if (err_text) *err_text = err.str();
  return code;
}

IdentifyOptions LogOptions(const std::vector<std::string>& logs,
                           const std::filesystem::path& output,
                           const testing::IdentifyRecordSpec& spec = {}) {
  IdentifyOptions options;
  options.sources = logs;
  options.output_file = output.string();
  options.sample_period_s = spec.sample_period_s;
  options.samples = spec.samples;
  return options;
}

std::string LinearisedStandYaml() {
  return testing::IdentifyStandYaml(
      "controller_model: {source: linearised}\nlaw: {name: norm-optimal}\n");
}

TEST(IdentifyCommandTest, NoiseFreeLinearisedRecordsGiveItsMarkovParameters) {
  testing::TemporaryDirectory dir;
  const LinearisedStand stand =
      LineariseIdentifyStand(dir.path(), LinearisedStandYaml());
  ASSERT_EQ(stand.degrees, (std::vector<int>{1, 1, 1}));
  // Seven trials: 6 N difference equations for the 3 N unknowns per output
  // (with 3 N, the square Toeplitz system is near singular).
  const std::vector<std::string> logs = testing::WriteLinearRecords(
      dir.path(), stand.g, stand.degrees, 7, 0.0, 11);
  const auto model_file = dir.path() / "model.json";
  std::string out, err;
  ASSERT_EQ(RunIdentify(LogOptions(logs, model_file), &out, &err), kExitOk)
      << err;
  EXPECT_THAT(out, HasSubstr("from 7 trials (rig logs)"));
  const IdentifiedModel model = ReadIdentifiedModel(model_file.string());
  EXPECT_EQ(model.num_samples, kIdentifySamples);
  EXPECT_EQ(model.sample_period_s, kIdentifySamplePeriodS);
  ASSERT_EQ(model.blocks.size(), static_cast<std::size_t>(kIdentifySamples));
  // Block by block against C A^(i + r_j - 1) B, an independent
  // construction.
  double worst = 0.0, largest = 0.0;
  for (int i = 0; i < kIdentifySamples; ++i) {
    // MarkovParameter(model, k) = C A^k B; relative degree 1 here.
    const Eigen::MatrixXd truth = MarkovParameter(stand.model, i);
    worst = std::max(worst, (model.blocks[i] - truth).norm());
    largest = std::max(largest, truth.norm());
  }
  EXPECT_LT(worst, 0.01 * largest);
  const double error = testing::MarkovBlocksError(model, stand.g);
  std::printf("identify-noise-free: error %.3g\n", error);
  EXPECT_LT(error, 0.01);
  // The file says what it came from: each log's own SHA-256, in order.
  const nlohmann::json file =
      nlohmann::json::parse(IdentifyReadBack(model_file.string()));
  ASSERT_EQ(file["data"]["files"].size(), 7u);
  for (int k = 0; k < 7; ++k) {
    EXPECT_EQ(file["data"]["files"][k]["sha256"],
              Sha256Hex(IdentifyReadBack(logs[k])));
    EXPECT_EQ(file["data"]["trials_used"][k], k + 1);
  }
  EXPECT_LT(file["fit"]["relative_residual"].get<double>(), 1e-6);
  EXPECT_EQ(file["fit"]["numerical_rank"], 3 * kIdentifySamples);
  EXPECT_EQ(file["regularisation"]["relative"], kDefaultIdentificationRidge);
  EXPECT_EQ(file["truncation"]["num_blocks"], kIdentifySamples);
  EXPECT_FALSE(file["provenance"]["hbird_version"].get<std::string>().empty());
  EXPECT_FALSE(file["provenance"]["mujoco_version"].get<std::string>().empty());
  // The diagonal pairs carry the energy: torque about an axis moves that
  // axis (the off-diagonal coupling of the stand is small).
  const auto& energy = file["fit"]["pair_energy_rad2_per_nm2"];
  for (int j = 0; j < 3; ++j) {
    for (int c = 0; c < 3; ++c) {
      if (c != j) {
        EXPECT_LT(energy[j][c].get<double>(),
                  0.01 * energy[j][j].get<double>());
      }
    }
  }
}

// The error under the realistic stand's measurement noise (stand.preset
// realistic: 8.7e-4 rad per sample, a constant bias) on its own linearised
// model (10 ms, N = 100), white torque of 0.03 N m, against the number of
// trials: docs/identify.md's table is printed by this test
// (scripts/docs/measured.py identify-errors).
TEST(IdentifyCommandTest, RealisticNoiseIsWithinTenPercentAtTheStatedLength) {
  testing::TemporaryDirectory dir;
  const LinearisedStand stand =
      LineariseIdentifyStand(dir.path(), testing::IdentifyRealisticStandYaml());
  const testing::IdentifyRecordSpec spec{0.01, 100, 0.03};
  double previous = 1e300;
  double at_stated = 1e300;
  for (int trials : {5, 9, 13, 17}) {
    const auto sub = dir.path() / std::to_string(trials);
    std::filesystem::create_directory(sub);
    const std::vector<std::string> logs = testing::WriteLinearRecords(
        sub, stand.g, stand.degrees, trials, 8.7e-4, 29, spec);
    const auto model_file = sub / "model.json";
    std::string err;
    ASSERT_EQ(RunIdentify(LogOptions(logs, model_file, spec), nullptr, &err),
              kExitOk)
        << err;
    const IdentifiedModel model = ReadIdentifiedModel(model_file.string());
    const double error = testing::MarkovBlocksError(model, stand.g);
    // The operator the law uses: ||G_id - G||_2 / ||G||_2.
    const Eigen::MatrixXd g_id =
        ToeplitzFromBlocks(model.blocks, model.num_samples);
    const double operator_error =
        Eigen::JacobiSVD<Eigen::MatrixXd>(g_id - stand.g).singularValues()[0] /
        Eigen::JacobiSVD<Eigen::MatrixXd>(stand.g).singularValues()[0];
    std::printf("identify-noise: trials %d error %.4g operator %.4g\n", trials,
                error, operator_error);
    EXPECT_LT(error, previous) << trials;
    previous = error;
    if (trials == 17) at_stated = error;
  }
  EXPECT_LT(at_stated, 0.10);
}

double TotalErrorNorm(const TrialMetrics& m) {
  return std::sqrt(m.error_2norm[0] * m.error_2norm[0] +
                   m.error_2norm[1] * m.error_2norm[1] +
                   m.error_2norm[2] * m.error_2norm[2]);
}

// The plant the scenario does not know: +15% inertia and a 4 ms input delay
// (one sample at 4 ms).
constexpr const char* kUnknownPlant =
    "perturbation: {inertia_scale: [1.15, 1.15, 1.15], input_delay_samples: "
    "1}\n";

TEST(IdentifyCommandTest, NormOptimalWithTheIdentifiedModelLearnsTheTruePlant) {
  testing::TemporaryDirectory dir;
  const std::string truth = (dir.path() / "truth.yaml").string();
  testing::WriteIdentifyText(
      truth, testing::IdentifyStandYaml(std::string(kUnknownPlant) +
                                        "law: {name: norm-optimal}\n"));
  // Eight trials of white torque flown on the MuJoCo stand (`hbird replay`
  // as the rig), logged as a rig logs them.
  std::mt19937 random(5);
  std::normal_distribution<double> normal;
  std::vector<std::string> logs;
  for (int k = 1; k <= 8; ++k) {
    std::string input = "t_s,tau_roll_nm,tau_pitch_nm,tau_yaw_nm\n";
    for (int n = 0; n <= kIdentifySamples; ++n) {
      input += fmt::format("{:.9g},{},{},{}\n", n * kIdentifySamplePeriodS,
                           0.01 * normal(random), 0.01 * normal(random),
                           0.01 * normal(random));
    }
    const auto input_file = dir.path() / fmt::format("in_{}.csv", k);
    testing::WriteIdentifyText(input_file, input);
    ReplayOptions replay;
    replay.scenario_file = truth;
    replay.input_file = input_file.string();
    replay.log_file = (dir.path() / fmt::format("log_{}.csv", k)).string();
    std::ostringstream out, err;
    ASSERT_EQ(ReplayCommand(replay, testing::BuiltinLaws(), out, err), kExitOk)
        << err.str();
    logs.push_back(replay.log_file);
  }
  const auto model_file = dir.path() / "model.json";
  std::string out, err;
  ASSERT_EQ(RunIdentify(LogOptions(logs, model_file), &out, &err), kExitOk)
      << err;
  // The same scenario, its controller's model from the file; and, for
  // comparison, the nominal plant linearised (what it believes otherwise).
  const std::string identified_file = (dir.path() / "identified.yaml").string();
  testing::WriteIdentifyText(
      identified_file,
      testing::IdentifyStandYaml(std::string(kUnknownPlant) +
                                 "controller_model: {source: identified, "
                                 "file: model.json}\n"
                                 "law: {name: norm-optimal}\n"));
  const CampaignResult learnt =
      RunCampaign(LoadScenarioFile(identified_file, testing::BuiltinLaws()),
                  testing::BuiltinLaws());
  ASSERT_FALSE(learnt.diverged) << learnt.divergence_message;
  ASSERT_EQ(learnt.trials.size(), 10u);
  const double ratio =
      TotalErrorNorm(learnt.trials[9]) / TotalErrorNorm(learnt.trials[0]);
  const CampaignResult nominal = RunCampaign(
      LoadScenarioFile(truth, testing::BuiltinLaws()), testing::BuiltinLaws());
  const double nominal_ratio = nominal.diverged
                                   ? std::nan("")
                                   : TotalErrorNorm(nominal.trials.back()) /
                                         TotalErrorNorm(nominal.trials[0]);
  std::printf(
      "identify-learning: ||e_10|| / ||e_1|| = %.4g with the identified "
      "model, %.4g with the nominal linearised one\n",
      ratio, nominal_ratio);
  EXPECT_LT(ratio, 0.20);
}

// A run directory is a source too: the file lists its trial files with
// their own SHA-256, and its residual is the one recomputed here from the
// CSVs with the identified blocks.
TEST(IdentifyCommandTest, ARunDirectoryIsIdentifiedFromItsTrialFiles) {
  testing::TemporaryDirectory dir;
  const std::string scenario = (dir.path() / "run.yaml").string();
  testing::WriteIdentifyText(
      scenario,
      testing::IdentifyStandYaml("law: {name: p-type, settings: {kp: [2, 2, "
                                 "2]}}\n"));
  RunOptions run;
  run.scenario_file = scenario;
  run.overrides = {"trials=4"};
  run.output_directory = (dir.path() / "run").string();
  run.quiet = true;
  run.plots = false;
  std::ostringstream run_out, run_err;
  ASSERT_EQ(RunCommand(run, testing::BuiltinLaws(), run_out, run_err), kExitOk)
      << run_err.str();
  IdentifyOptions options;
  options.sources = {run.output_directory};
  options.output_file = (dir.path() / "model.json").string();
  std::string out, err;
  ASSERT_EQ(RunIdentify(options, &out, &err), kExitOk) << err;
  EXPECT_THAT(out, HasSubstr("from 4 trials (run directory)"));
  const nlohmann::json file =
      nlohmann::json::parse(IdentifyReadBack(options.output_file));
  const IdentifiedModel model = ReadIdentifiedModel(options.output_file);
  const Eigen::MatrixXd g = ToeplitzFromBlocks(model.blocks, model.num_samples);
  ASSERT_EQ(file["data"]["files"].size(), 4u);
  std::vector<Eigen::VectorXd> u, y;
  for (int k = 0; k < 4; ++k) {
    const std::string path = file["data"]["files"][k]["path"];
    EXPECT_EQ(file["data"]["files"][k]["sha256"],
              Sha256Hex(IdentifyReadBack(path)));
    const TrialRecord record = ReadTrialCsv(path, k + 1);
    Eigen::VectorXd lifted(3 * model.num_samples);
    for (int n = 0; n < model.num_samples; ++n) {
      lifted.segment<3>(3 * n) = record.requested_torque_nm.row(n).transpose();
    }
    u.push_back(lifted);
    y.push_back(LiftRows(record.measured_rad, {1, 1, 1}, model.num_samples));
  }
  double residual = 0.0, scale = 0.0;
  for (int k = 1; k < 4; ++k) {
    const Eigen::VectorXd dy = y[k] - y[0];
    residual += (dy - g * (u[k] - u[0])).squaredNorm();
    scale += dy.squaredNorm();
  }
  EXPECT_NEAR(file["fit"]["relative_residual"].get<double>(),
              std::sqrt(residual / scale), 1e-9);
}

// Each refusal is one line naming the file or option and what was
// expected, exit 1, and nothing is written (an existing -o stays as it was).
TEST(IdentifyCommandTest, BadRecordsAndOptionsAreOneLineAndWriteNothing) {
  testing::TemporaryDirectory dir;
  const LinearisedStand stand =
      LineariseIdentifyStand(dir.path(), LinearisedStandYaml());
  const std::vector<std::string> logs = testing::WriteLinearRecords(
      dir.path(), stand.g, stand.degrees, 3, 0.0, 3);
  const auto model_file = dir.path() / "model.json";
  const auto refused = [&](IdentifyOptions options) {
    std::string err;
    EXPECT_EQ(RunIdentify(options, nullptr, &err), kExitBadInput);
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_FALSE(std::filesystem::exists(model_file));
    return err;
  };
  IdentifyOptions missing = LogOptions(logs, model_file);
  missing.sources.push_back((dir.path() / "log_9.csv").string());
  EXPECT_THAT(refused(missing), HasSubstr("log_9.csv"));
  EXPECT_THAT(refused(LogOptions({logs[0]}, model_file)),
              HasSubstr("expected at least 2 trials"));
  IdentifyOptions no_timing = LogOptions(logs, model_file);
  no_timing.sample_period_s = 0;
  EXPECT_THAT(refused(no_timing), HasSubstr("--sample-period-s"));
  IdentifyOptions too_long = LogOptions(logs, model_file);
  too_long.samples = kIdentifySamples + 5;
  EXPECT_THAT(refused(too_long), HasSubstr("log_1.csv"));
  testing::WriteIdentifyText(dir.path() / "cut.csv",
                             IdentifyReadBack(logs[1]).substr(0, 300));
  EXPECT_THAT(refused(LogOptions({logs[0], (dir.path() / "cut.csv").string()},
                                 model_file)),
              HasSubstr("cut.csv"));
  IdentifyOptions same = LogOptions({logs[0], logs[0]}, model_file);
  EXPECT_THAT(refused(same), HasSubstr("every trial's input equals"));
  // An existing -o is kept without --overwrite, replaced with it.
  testing::WriteIdentifyText(model_file, "mine\n");
  std::string err;
  EXPECT_EQ(RunIdentify(LogOptions(logs, model_file), nullptr, &err),
            kExitBadInput);
  EXPECT_THAT(err, HasSubstr("--overwrite"));
  EXPECT_EQ(IdentifyReadBack(model_file.string()), "mine\n");
  IdentifyOptions overwrite = LogOptions(logs, model_file);
  overwrite.overwrite = true;
  EXPECT_EQ(RunIdentify(overwrite, nullptr, &err), kExitOk) << err;
  EXPECT_NO_THROW(ReadIdentifiedModel(model_file.string()));
}

// Where an identified model is not certified, validate says so and robust
// refuses in one line.
TEST(IdentifyCommandTest, RobustRefusesAnIdentifiedModelAndValidateSaysSo) {
  testing::TemporaryDirectory dir;
  const LinearisedStand stand =
      LineariseIdentifyStand(dir.path(), LinearisedStandYaml());
  const std::vector<std::string> logs = testing::WriteLinearRecords(
      dir.path(), stand.g, stand.degrees, 7, 0.0, 13);
  ASSERT_EQ(RunIdentify(LogOptions(logs, dir.path() / "model.json")), kExitOk);
  const std::string file = (dir.path() / "identified.yaml").string();
  testing::WriteIdentifyText(
      file, testing::IdentifyStandYaml(
                "controller_model: {source: identified, file: model.json}\n"
                "law: {name: norm-optimal}\n"
                "uncertainty: {inertia_scale_roll_pitch: [0.8, 1.2], points: "
                "2}\n"));
  EXPECT_THROW(
      ComputeRobustRegion(LoadScenarioFile(file, testing::BuiltinLaws()),
                          testing::BuiltinLaws()),
      ScenarioError);
  ValidateOptions validate;
  validate.files = {file};
  std::ostringstream out, err;
  EXPECT_EQ(ValidateCommand(validate, testing::BuiltinLaws(), out, err),
            kExitOk)
      << err.str();
  EXPECT_THAT(out.str(), HasSubstr("robust: not certified: the controller "
                                   "model is identified"));
}

}  // namespace
}  // namespace hbird
