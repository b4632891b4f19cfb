// Law plugins through the `hbird` executable: --plugin, a scenario's
// plugins: list, provenance, and the exit code and single error line of
// every failure, with the outputs already written kept whole.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "hbird/base/sha256.h"
#include "tests/support/file_text.h"
#include "tests/support/hbird_process.h"
#include "tests/support/temp_dir.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

namespace fs = std::filesystem;

using Result = testing::ProcessResult;
using testing::FileText;
using testing::RunHbirdShell;

// Lines of `text` that start with "hbird: error: ".
int ErrorLines(const std::string& text) {
  int count = 0;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("hbird: error: ", 0) == 0) ++count;
  }
  return count;
}

class PluginCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = temp_.path();
    fs::create_directories(root_ / "lib");
    fs::copy_file(HBIRD_TEST_LAWS_PLUGIN, root_ / "lib/laws.so");
  }

  // A 1 s, 4-trial scenario on the shipped model using `law`.
  std::string Scenario(const std::string& name, const std::string& law,
                       const std::string& extra = "") {
    const std::string path = (root_ / (name + ".yaml")).string();
    std::ofstream(path) << "plant: {model_file: '" << HBIRD_SOURCE_DIR
                        << "/models/hummingbird_stand.xml'}\n"
                        << "trials: 4\ntiming: {trial_length_s: 1}\n"
                        << "reference: {roll: {type: sine, amplitude_rad: "
                           "0.05, start_s: 0.1, period_s: 0.8}}\n"
                        << "feedback: {enabled: true, kp_nm_per_rad: [0.2, "
                           "0.2, 0.2], kd_nms_per_rad: [0.065, 0.065, 0.085]}\n"
                        << "output: {time_series: false}\n"
                        << "law: " << law << "\n"
                        << extra;
    return path;
  }

  ::hbird::testing::TemporaryDirectory temp_{"hbird_plugin_cli_"};
  fs::path root_;
};

TEST_F(PluginCliTest, LawsListsPluginLawsWithTheirSettings) {
  const Result result =
      RunHbirdShell("laws --plugin '" + (root_ / "lib/laws.so").string() + "'");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output,
              HasSubstr("test-gradient: u += beta G^T e through the "
                        "plugin boundary's operators  [plugin " +
                        (root_ / "lib/laws.so").string() + "]"))
      << result.output;
  EXPECT_THAT(result.output,
              HasSubstr("    beta                 default 0.5        "
                        "step size, (N m / rad)^2"))
      << result.output;
  EXPECT_THAT(result.output, HasSubstr("norm-optimal: "));
}

// plugins: is relative to the scenario file; the run records the file's
// path and SHA-256 (checked against the bytes on disk), and the resolved
// scenario.yaml runs again on its own.
TEST_F(PluginCliTest, ScenarioPluginListRunsAndIsRecordedInProvenance) {
  const std::string scenario =
      Scenario("relative", "{name: test-gradient, settings: {beta: 0.04}}",
               "plugins: [lib/laws.so]\n");
  const fs::path out = root_ / "run";
  const Result result = RunHbirdShell(
      "run '" + scenario + "' --allow-plugins -q --no-plots --out '" +
      out.string() + "'");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const nlohmann::json summary =
      nlohmann::json::parse(FileText(out / "summary.json"));
  ASSERT_EQ(summary["trials"].size(), 4u);
  const nlohmann::json& plugins = summary["provenance"]["plugins"];
  ASSERT_EQ(plugins.size(), 1u);
  EXPECT_EQ(plugins[0]["path"], (root_ / "lib/laws.so").string());
  EXPECT_EQ(plugins[0]["sha256"], Sha256Hex(FileText(root_ / "lib/laws.so")));
  // beta = 0.04 < 2 / sigma_max(G)^2 (about 0.08 on this loop): the
  // gradient law's error falls every trial (paper eq. 10).
  for (int k = 1; k < 4; ++k) {
    EXPECT_LT(summary["trials"][k]["error_2norm"]["roll"].get<double>(),
              summary["trials"][k - 1]["error_2norm"]["roll"].get<double>());
  }

  const Result again =
      RunHbirdShell("run '" + (out / "scenario.yaml").string() +
                    "' --allow-plugins -q --no-plots --out '" +
                    (root_ / "again").string() + "'");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(FileText(root_ / "again/trials.csv"), FileText(out / "trials.csv"));
}

// A sweep runs a plugin law in every case (two workers): each case learns.
TEST_F(PluginCliTest, ASweepRunsAPluginLawInEveryCase) {
  const std::string scenario =
      Scenario("plugin_sweep", "{name: test-gradient, settings: {beta: 0.04}}",
               "plugins: [lib/laws.so]\n"
               "sweep:\n  grid:\n    perturbation.inertia_scale: "
               "{linspace: [1.0, 1.5, 2], format: \"[{}, {}, 1]\"}\n");
  const fs::path out = root_ / "sweep";
  const Result result =
      RunHbirdShell("sweep '" + scenario + "' --allow-plugins -q -j 2 --out '" +
                    out.string() + "'");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const nlohmann::json table =
      nlohmann::json::parse(FileText(out / "sweep.json"));
  ASSERT_EQ(table["cases"].size(), 2u) << table.dump();
  for (const nlohmann::json& row : table["cases"]) {
    EXPECT_EQ(row["law"], "test-gradient") << row.dump();
    EXPECT_EQ(row["error"], "") << row.dump();
    // beta = 0.04 is inside the gradient law's monotone range on both
    // plants: the last trial's error is below the first's.
    EXPECT_LT(row["measured"]["final_ratio"].get<double>(), 1.0) << row.dump();
    // test-gradient declares no form: no prediction, nothing to agree with.
    EXPECT_TRUE(row["predicted"].contains("skipped")) << row.dump();
    EXPECT_FALSE(row["predicted"].contains("final_ratio")) << row.dump();
    EXPECT_FALSE(row.contains("agree")) << row.dump();
  }
  EXPECT_THAT(result.output,
              HasSubstr("no predicted columns for 2 case(s): law "
                        "'test-gradient' does not declare itself"))
      << result.output;
}

TEST_F(PluginCliTest, BadPluginArgumentsExitOneWithOneLine) {
  const std::string scenario = Scenario("s", "{name: norm-optimal}");
  const std::string missing = (root_ / "nope.so").string();
  for (const char* command : {"laws", "validate", "run", "sweep"}) {
    const Result result =
        RunHbirdShell(std::string(command) + " --plugin '" + missing + "'" +
                      (std::string(command) == "laws" ? std::string()
                                                      : " '" + scenario + "'"));
    EXPECT_EQ(result.exit_code, 1) << command << ": " << result.output;
    EXPECT_EQ(result.output,
              "hbird: error: --plugin " + missing + ": plugin file not found\n")
        << command;
  }
  const Result abi = RunHbirdShell(
      "laws --plugin '" + std::string(HBIRD_TEST_ABI_MISMATCH_PLUGIN) + "'");
  EXPECT_EQ(abi.exit_code, 1);
  EXPECT_THAT(abi.output,
              HasSubstr("plugin ABI version 3, but this hbird loads "
                        "versions 1 to 2"))
      << abi.output;
}

TEST_F(PluginCliTest, ScenarioPluginErrorsAreLocatedInTheFile) {
  const std::string scenario =
      Scenario("located", "{name: norm-optimal}", "plugins: [lib/absent.so]\n");
  const Result result =
      RunHbirdShell("validate --allow-plugins '" + scenario + "'");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(result.output, "hbird: error: " + scenario + ":8:11: plugins[0]: " +
                               (root_ / "lib/absent.so").string() +
                               ": plugin file not found\n");
}

TEST_F(PluginCliTest, RejectedSettingExitsOneNamingTheKey) {
  const std::string scenario =
      Scenario("rejected", "{name: test-gradient, settings: {beta: 1.0e7}}",
               "plugins: [lib/laws.so]\n");
  const Result result =
      RunHbirdShell("run '" + scenario + "' --allow-plugins -q --no-plots");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(result.output, "hbird: error: " + scenario +
                               ":7:39: law.settings.beta: expected a step "
                               "size <= 1e6, got 10000000.000000\n");
}

// A plugin law that fails after trial 2: exit 2, one error line naming the
// law, and summary.json valid with the two trials that finished.
TEST_F(PluginCliTest, FailingPluginUpdateExitsTwoKeepingFinishedTrials) {
  for (const char* fault : {"1", "2", "4"}) {
    const std::string scenario =
        Scenario(std::string("fault") + fault,
                 std::string("{name: test-faulty, settings: {fault: ") + fault +
                     ", fault_trial: 2}}",
                 "plugins: [lib/laws.so]\n");
    const fs::path out = root_ / (std::string("out") + fault);
    const Result result = RunHbirdShell(
        "run '" + scenario + "' --allow-plugins -q --no-plots --out '" +
        out.string() + "'");
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_EQ(ErrorLines(result.output), 1) << result.output;
    EXPECT_THAT(result.output,
                HasSubstr("hbird: error: plugin law 'test-faulty' (" +
                          (root_ / "lib/laws.so").string() +
                          "): update after trial 2 "))
        << result.output;
    const nlohmann::json summary =
        nlohmann::json::parse(FileText(out / "summary.json"));
    EXPECT_EQ(summary["trials"].size(), 2u) << fault;
  }
}

// The line of `text` that starts with `start` (empty if none).
std::string LineStarting(const std::string& text, const std::string& start) {
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(start, 0) == 0) return line;
  }
  return "";
}

// `text` with every `from` replaced by `to`.
std::string Replaced(std::string text, const std::string& from,
                     const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

// A plugin law with an alias and a choice setting is listed exactly as the
// built-in norm-optimal (alias NO-ILC, choice solver: dense | riccati):
// the same line shapes, word for word apart from its own names.
TEST_F(PluginCliTest, LawsListsAPluginLawInTheShapeOfABuiltIn) {
  const std::string plugin = (root_ / "lib/laws.so").string();
  const Result result = RunHbirdShell("laws --plugin '" + plugin + "'");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const std::string built_in = LineStarting(result.output, "norm-optimal: ");
  ASSERT_THAT(built_in, HasSubstr("  (also: NO-ILC)")) << built_in;
  EXPECT_EQ(LineStarting(result.output, "test-p-type: "),
            "test-p-type: u += gain e or gain G^T e, a choice and an alias"
            "  (also: TEST-P)  [plugin " +
                plugin + "]");
  const std::string solver = LineStarting(result.output, "    solver ");
  ASSERT_THAT(solver, HasSubstr("default dense      ")) << solver;
  ASSERT_THAT(solver, HasSubstr(" (one of dense | riccati)"));
  EXPECT_EQ(LineStarting(result.output, "    signal "),
            "    signal               default adjoint    error: u += gain e; "
            "adjoint: u += gain G^T e (one of error | adjoint)");
}

// A scenario may name the plugin law by its alias and its choice by the
// word; the resolved scenario writes the name and the word (and runs again
// to the same numbers), and the word reaches the law (error and adjoint
// learn differently).
TEST_F(PluginCliTest, AliasAndChoiceWordWorkInAScenario) {
  const auto run = [&](const std::string& name, const std::string& law) {
    const std::string scenario =
        Scenario(name, law, "plugins: [lib/laws.so]\n");
    const Result result = RunHbirdShell(
        "run '" + scenario + "' --allow-plugins -q --no-plots --out '" +
        (root_ / name).string() + "'");
    EXPECT_EQ(result.exit_code, 0) << result.output;
    return FileText(root_ / name / "trials.csv");
  };
  const std::string by_alias =
      run("alias", "{name: TEST-P, settings: {signal: error, gain: 0.04}}");
  const std::string by_name =
      run("name", "{name: test-p-type, settings: {signal: error, gain: 0.04}}");
  const std::string adjoint =
      run("adjoint",
          "{name: test-p-type, settings: {signal: adjoint, gain: 0.04}}");
  EXPECT_EQ(by_alias, by_name);
  EXPECT_NE(by_alias, adjoint);
  const std::string resolved = FileText(root_ / "alias/scenario.yaml");
  EXPECT_THAT(resolved, HasSubstr("name: \"test-p-type\"")) << resolved;
  EXPECT_THAT(resolved, Not(HasSubstr("TEST-P"))) << resolved;
  EXPECT_THAT(resolved, HasSubstr("signal: error")) << resolved;
  const Result again =
      RunHbirdShell("run '" + (root_ / "alias/scenario.yaml").string() +
                    "' --allow-plugins -q --no-plots --out '" +
                    (root_ / "again").string() + "'");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(FileText(root_ / "again/trials.csv"), by_alias);
}

// A wrong word is the built-in's one-line error, with the plugin's names.
TEST_F(PluginCliTest, WrongChoiceWordIsTheBuiltInError) {
  const std::string built_in_law =
      "{name: norm-optimal, settings: {solver: ricatti}}";
  const std::string plugin_law =
      "{name: test-p-type, settings: {signal: erorr}}";
  const std::string built_in_file = Scenario("builtin_word", built_in_law);
  const Result built_in = RunHbirdShell("validate '" + built_in_file + "'");
  const std::string plugin_file =
      Scenario("plugin_word", plugin_law, "plugins: [lib/laws.so]\n");
  // Both point at the word: line 7 ("law: " + the law), its column.
  const auto at = [](const std::string& law, const std::string& word) {
    return ":7:" + std::to_string(6 + law.find(word)) + ": ";
  };
  const Result plugin =
      RunHbirdShell("validate --allow-plugins '" + plugin_file + "'");
  EXPECT_EQ(built_in.exit_code, 1) << built_in.output;
  EXPECT_EQ(plugin.exit_code, 1) << plugin.output;
  EXPECT_EQ(ErrorLines(plugin.output), 1) << plugin.output;
  std::string expected = built_in.output;
  for (const auto& [from, to] :
       std::vector<std::pair<std::string, std::string>>{
           {built_in_file + at(built_in_law, "ricatti"),
            plugin_file + at(plugin_law, "erorr")},
           {"norm-optimal", "test-p-type"},
           {"solver", "signal"},
           {"dense, riccati", "error, adjoint"},
           {"got ricatti", "got erorr"},
           {"'riccati'", "'error'"}}) {
    expected = Replaced(expected, from, to);
  }
  EXPECT_THAT(built_in.output, HasSubstr("expected one of dense, riccati"))
      << built_in.output;
  EXPECT_EQ(plugin.output, expected);
}

// validate says why a law of undeclared form gets no contraction prediction
// (a Q-filtered P-type law is not u + L e), and warns nothing about it.
TEST_F(PluginCliTest, ValidateNotesALawOfUndeclaredForm) {
  const std::string scenario = Scenario("undeclared", "{name: test-q-filtered}",
                                        "plugins: [lib/laws.so]\n");
  const Result result =
      RunHbirdShell("validate --allow-plugins '" + scenario + "'");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(
      result.output,
      HasSubstr("  no contraction prediction: law 'test-q-filtered' does not "
                "declare itself a fixed linear map u_(k+1) = u_k + L e_k, so "
                "it is not predicted as one (--predict-by-update SECONDS runs "
                "its own update on the model)\n"))
      << result.output;
  EXPECT_THAT(result.output, Not(HasSubstr("predicted on the nominal model")))
      << result.output;
  EXPECT_THAT(result.output, Not(HasSubstr("warning"))) << result.output;
}

// Asked for, validate and run predict the Q-filtered law by its own update
// (never as u + L e) and print the same line.
TEST_F(PluginCliTest, ValidateAndRunPredictALawOfFormOtherByItsOwnUpdate) {
  const std::string scenario = Scenario("undeclared", "{name: test-q-filtered}",
                                        "plugins: [lib/laws.so]\n");
  const Result validated = RunHbirdShell(
      "validate --allow-plugins --predict-by-update 30 '" + scenario + "'");
  EXPECT_EQ(validated.exit_code, 0) << validated.output;
  const std::string line =
      "predicted on the nominal model by the law's own "
      "update (";
  const std::size_t at = validated.output.find(line);
  ASSERT_NE(at, std::string::npos) << validated.output;
  const std::string prediction =
      validated.output.substr(at, validated.output.find('\n', at) - at);
  EXPECT_THAT(validated.output, Not(HasSubstr("no contraction prediction")))
      << validated.output;
  const Result ran = RunHbirdShell(
      "run --allow-plugins --predict-by-update 30 --no-plots --out '" +
      scenario + ".run' '" + scenario + "'");
  EXPECT_EQ(ran.exit_code, 0) << ran.output;
  EXPECT_THAT(ran.output, HasSubstr("hbird: feasibility: " + prediction + "\n"))
      << prediction << "\n"
      << ran.output;
}

}  // namespace
}  // namespace hbird
