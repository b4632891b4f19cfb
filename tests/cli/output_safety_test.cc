// Safety of what `hbird` writes and runs, end to end on the built binary:
// no user string reaches gnuplot as code, two writers never share a
// directory, a rerun or a failed run never destroys earlier results, and
// bad input (models, cameras, sweep files, sizes) is refused with exit 1
// before anything is written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "hbird/base/directory_lock.h"
#include "hbird/plots/png_check.h"
#include "tests/support/file_text.h"
#include "tests/support/hbird_process.h"
#include "tests/support/temp_dir.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

namespace fs = std::filesystem;
using testing::HbirdProcess;
using testing::RunHbirdArgs;

// A YAML double-quoted scalar of any text.
std::string YamlString(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string ShippedModel() {
  return std::string(HBIRD_SOURCE_DIR) + "/models/hummingbird_stand.xml";
}

int CountTrialFiles(const fs::path& directory) {
  int count = 0;
  const std::regex trial_file(R"(trial_[0-9]+\.csv)");
  for (const auto& entry : fs::directory_iterator(directory)) {
    count += std::regex_match(entry.path().filename().string(), trial_file);
  }
  return count;
}

int SummaryTrials(const fs::path& directory) {
  const std::string summary = testing::FileText(directory / "summary.json");
  int count = 0;
  for (std::size_t at = summary.find("\"trial\":"); at != std::string::npos;
       at = summary.find("\"trial\":", at + 1)) {
    ++count;
  }
  return count;
}

class OutputSafetyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = temp_.path();
    canary_ = root_ / "PWNED";
  }

  // Every shell-ish way to run `touch CANARY`, plus a gnuplot `system`
  // command after a newline, in one string.
  std::string Hostile(const std::string& canary) const {
    return "q'\"\\ $(touch " + canary + ") `touch " + canary +
           "` @x {y}\nsystem \"touch " + canary + "\"\n! touch " + canary +
           "\n#";
  }

  // A short scenario (2 trials of 0.5 s) with the given name and extra YAML.
  fs::path WriteScenario(const std::string& name, const std::string& extra,
                         const std::string& file = "s.yaml") const {
    const fs::path path = root_ / file;
    std::ofstream(path) << "name: " << YamlString(name) << "\n"
                        << "trials: 2\nplant: {model_file: " << ShippedModel()
                        << "}\ntiming: {trial_length_s: 0.5}\n"
                        << extra;
    return path;
  }

  void ExpectNoCanary() const {
    EXPECT_FALSE(fs::exists(canary_)) << "a command ran";
    // The hostile paths contain "PWNED" as text; a canary is a file of
    // exactly that name.
    for (const auto& entry : fs::recursive_directory_iterator(root_)) {
      const std::string name = entry.path().filename().string();
      EXPECT_TRUE(name != "PWNED" && name != "PWNED_n" && name != "PWNED_s")
          << entry.path();
    }
  }

  ::hbird::testing::TemporaryDirectory temp_{"hbird_safety_"};
  fs::path root_;
  fs::path canary_;
};

TEST_F(OutputSafetyTest, HostileNamesAndPathsNeverReachGnuplotAsCode) {
  // A name may contain neither a slash nor a backslash (it is a directory
  // name), so its command climbs out of gnuplot's
  // working directory instead.
  const std::string name =
      "n'\" $(cd ..;touch PWNED_n) `cd ..;touch "
      "PWNED_n` @m {x}_^&~";
  const fs::path scenario = WriteScenario(
      name, "description: " + YamlString(Hostile(canary_.string())) + "\n");
  const fs::path out = root_ / ("run " + Hostile(canary_.string()));
  const auto result =
      RunHbirdArgs({"run", scenario.string(), "-q", "--out", out.string()});
  ASSERT_EQ(result.exit_code, 0) << result.output;
  ExpectNoCanary();
  for (const char* png : {"convergence.png", "tracking.png", "input.png"}) {
    ASSERT_TRUE(fs::exists(out / png)) << png << "\n" << result.output;
    EXPECT_EQ(PngDefect((out / png).string()), "") << png;
    EXPECT_GT(fs::file_size(out / png), 5000u) << png;  // something drawn
  }
  EXPECT_THAT(result.output, Not(HasSubstr("warning"))) << result.output;
}

TEST_F(OutputSafetyTest, HostileSweepLabelsAndPathsNeverReachGnuplotAsCode) {
  const fs::path sweep =
      WriteScenario("sweep 'x' `touch PWNED_s`",
                    "sweep:\n  grid:\n    perturbation.mass_scale: [0.9, 1.1]\n"
                    "    description: [" +
                        YamlString(Hostile(canary_.string())) + ", plain]\n");
  const fs::path out = root_ / ("sweep " + Hostile(canary_.string()));
  const auto result = RunHbirdArgs(
      {"sweep", sweep.string(), "-q", "-j", "2", "--out", out.string()});
  ASSERT_EQ(result.exit_code, 0) << result.output;
  ExpectNoCanary();
  ASSERT_TRUE(fs::exists(out / "robustness.png")) << result.output;
  EXPECT_EQ(PngDefect((out / "robustness.png").string()), "");
}

TEST_F(OutputSafetyTest, ABusyDirectoryIsRefusedNamingItsHolder) {
  const fs::path out = root_ / "busy";
  const fs::path scenario = WriteScenario("busy", "");
  ASSERT_EQ(RunHbirdArgs({"run", scenario.string(), "-q", "--no-plots", "--out",
                          out.string()})
                .exit_code,
            0);
  const std::string summary = testing::FileText(out / "summary.json");
  const fs::path sweep = WriteScenario(
      "busy_sweep", "sweep:\n  grid:\n    perturbation.mass_scale: [1]\n",
      "sweep.yaml");
  // This test process holds the directory, as a running hbird would.
  const DirectoryLock held(out.string());
  const std::string holder = "in use by pid " + std::to_string(getpid());
  for (const std::vector<std::string>& command :
       {std::vector<std::string>{"run", scenario.string(), "-q", "--out",
                                 out.string()},
        std::vector<std::string>{"render", out.string()},
        std::vector<std::string>{"sweep", sweep.string(), "-q", "--out",
                                 out.string()}}) {
    const auto result = RunHbirdArgs(command);
    EXPECT_EQ(result.exit_code, 2) << command[0] << ": " << result.output;
    EXPECT_THAT(result.output, HasSubstr(holder)) << result.output;
    EXPECT_EQ(std::count(result.output.begin(), result.output.end(), '\n'), 1)
        << result.output;
  }
  EXPECT_EQ(testing::FileText(out / "summary.json"), summary);  // untouched
  EXPECT_EQ(CountTrialFiles(out), 2);
  EXPECT_FALSE(fs::exists(out / "cases"));
  EXPECT_FALSE(fs::exists(out / "trials_001_vs_002.mp4"));
}

TEST_F(OutputSafetyTest, TwoRunsIntoOneDirectoryNeverMixTheirFiles) {
  const fs::path scenario = WriteScenario("race", "");
  const fs::path out = root_ / "race";
  const std::vector<std::string> run = {
      "run",   scenario.string(), "-q",    "--no-plots",
      "--out", out.string(),      "--set", "trials=4"};
  HbirdProcess first(run);
  HbirdProcess second(run);
  const auto a = first.Wait();
  const auto b = second.Wait();
  // Either one was refused (busy, exit 2) or they ran one after the other;
  // never both at once.
  EXPECT_TRUE(a.exit_code == 0 || a.exit_code == 2) << a.output;
  EXPECT_TRUE(b.exit_code == 0 || b.exit_code == 2) << b.output;
  EXPECT_TRUE(a.exit_code == 0 || b.exit_code == 0);
  EXPECT_EQ(SummaryTrials(out), 4);
  EXPECT_EQ(CountTrialFiles(out), 4);
  for (const auto& entry : fs::directory_iterator(out)) {
    EXPECT_THAT(entry.path().string(), Not(HasSubstr(".tmp"))) << entry.path();
  }
}

TEST_F(OutputSafetyTest, AFailedRunKeepsAndARerunMovesAsideEarlierResults) {
  const fs::path out = root_ / "results";
  const fs::path scenario = WriteScenario("keep", "");
  ASSERT_EQ(RunHbirdArgs({"run", scenario.string(), "-q", "--no-plots", "--out",
                          out.string()})
                .exit_code,
            0);
  std::ofstream(out / "notes.txt") << "mine\n";
  const std::string first_summary = testing::FileText(out / "summary.json");

  // A model without the expected body: bad input, found before any trial.
  std::string model = testing::FileText(ShippedModel());
  model.replace(model.find("<body name=\"hummingbird\""), 24,
                "<body name=\"hummingbirb\"");
  std::ofstream(root_ / "bad.xml") << model;
  const auto failed = RunHbirdArgs(
      {"run", scenario.string(), "-q", "--out", out.string(), "--set",
       "plant.model_file=" + (root_ / "bad.xml").string()});
  EXPECT_EQ(failed.exit_code, 1) << failed.output;
  EXPECT_THAT(failed.output, HasSubstr("body named 'hummingbird'"))
      << failed.output;
  EXPECT_EQ(testing::FileText(out / "summary.json"), first_summary);
  EXPECT_EQ(CountTrialFiles(out), 2);

  // A rerun with 3 trials: the 2-trial run is kept beside it.
  const auto rerun = RunHbirdArgs({"run", scenario.string(), "--no-plots",
                                   "--out", out.string(), "--set", "trials=3"});
  ASSERT_EQ(rerun.exit_code, 0) << rerun.output;
  EXPECT_EQ(CountTrialFiles(out), 3);
  EXPECT_EQ(testing::FileText(out / "notes.txt"), "mine\n");  // not ours: stays
  std::vector<fs::path> kept;
  for (const auto& entry : fs::directory_iterator(root_)) {
    if (entry.path().filename().string().starts_with("results.prev-")) {
      kept.push_back(entry.path());
    }
  }
  ASSERT_EQ(kept.size(), 1u) << rerun.output;
  EXPECT_EQ(testing::FileText(kept[0] / "summary.json"), first_summary);
  EXPECT_EQ(CountTrialFiles(kept[0]), 2);
  EXPECT_THAT(rerun.output, HasSubstr(kept[0].string())) << rerun.output;
}

TEST_F(OutputSafetyTest, SweepResumeKeepsItsCasesAndARerunMovesThemAside) {
  const fs::path sweep = WriteScenario(
      "resume", "sweep:\n  grid:\n    perturbation.mass_scale: [0.9, 1.1]\n");
  const fs::path out = root_ / "sweep";
  ASSERT_EQ(RunHbirdArgs({"sweep", sweep.string(), "-q", "--out", out.string(),
                          "--shard", "1/2"})
                .exit_code,
            0);
  const std::string case0 = testing::FileText(out / "cases/case_00000.json");
  const auto resumed = RunHbirdArgs(
      {"sweep", sweep.string(), "--resume", "--out", out.string()});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_THAT(resumed.output, HasSubstr("1 to run, 1 already done"))
      << resumed.output;
  EXPECT_EQ(testing::FileText(out / "cases/case_00000.json"), case0);
  EXPECT_TRUE(fs::exists(out / "cases/case_00001.json"));
  for (const auto& entry : fs::directory_iterator(root_)) {
    EXPECT_FALSE(entry.path().filename().string().starts_with("sweep.prev-"));
  }
  const auto rerun =
      RunHbirdArgs({"sweep", sweep.string(), "-q", "--out", out.string()});
  ASSERT_EQ(rerun.exit_code, 0) << rerun.output;
  int kept = 0;
  for (const auto& entry : fs::directory_iterator(root_)) {
    if (entry.path().filename().string().starts_with("sweep.prev-")) {
      ++kept;
      EXPECT_EQ(testing::FileText(entry.path() / "cases/case_00000.json"),
                case0);
    }
  }
  EXPECT_EQ(kept, 1);
}

TEST_F(OutputSafetyTest, RunWithoutTimeSeriesStillDrawsConvergence) {
  const fs::path scenario =
      WriteScenario("no_series", "output: {time_series: false}\n");
  const fs::path out = root_ / "no_series";
  const auto result =
      RunHbirdArgs({"run", scenario.string(), "-q", "--out", out.string()});
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_EQ(PngDefect((out / "convergence.png").string()), "");
  EXPECT_FALSE(fs::exists(out / "tracking.png"));
  EXPECT_FALSE(fs::exists(out / "input.png"));
  EXPECT_THAT(result.output,
              HasSubstr("note: tracking.png and input.png skipped"))
      << result.output;
  EXPECT_THAT(result.output, Not(HasSubstr("warning"))) << result.output;
}

// --- validate goes as deep as run and sweep ------------------------------

TEST_F(OutputSafetyTest, ValidateAndRunRefuseABadModelWithExitOne) {
  std::string model = testing::FileText(ShippedModel());
  model.replace(model.find("<body name=\"hummingbird\""), 24,
                "<body name=\"hummingbirb\"");
  std::ofstream(root_ / "bad.xml") << model;
  const fs::path scenario = WriteScenario("bad_model", "", "bad_model.yaml");
  const std::string set = "plant.model_file=" + (root_ / "bad.xml").string();
  const auto run = RunHbirdArgs({"run", scenario.string(), "-q", "--set", set,
                                 "--out", (root_ / "x").string()});
  EXPECT_EQ(run.exit_code, 1) << run.output;
  const auto validate =
      RunHbirdArgs({"validate", scenario.string(), "--set", set});
  EXPECT_EQ(validate.exit_code, 1) << validate.output;
  EXPECT_THAT(validate.output, HasSubstr("no body named 'hummingbird'"))
      << validate.output;
  EXPECT_FALSE(fs::exists(root_ / "x/summary.json"));
}

TEST_F(OutputSafetyTest, ValidateChecksTheCameraAndReportsLawWarnings) {
  const fs::path scenario = WriteScenario("camera", "");
  const auto camera = RunHbirdArgs(
      {"validate", scenario.string(), "--set", "render.camera=nosuch"});
  EXPECT_EQ(camera.exit_code, 1) << camera.output;
  EXPECT_THAT(camera.output, HasSubstr("render.camera: no camera 'nosuch'"))
      << camera.output;
  const auto warned = RunHbirdArgs({"validate", scenario.string(), "--set",
                                    "law={name: gradient, settings: {beta: "
                                    "1.0e+9}}"});
  EXPECT_EQ(warned.exit_code, 0) << warned.output;
  EXPECT_THAT(warned.output,
              HasSubstr("warning: " + scenario.string() +
                        ": gradient: beta = 1e+09 is at or above"))
      << warned.output;
}

TEST_F(OutputSafetyTest, ValidateExpandsSweepsAndRunRefusesThem) {
  const fs::path sweep = WriteScenario(
      "typo", "sweep:\n  grid:\n    perturbation.mass_scael: [0.9, 1.1]\n");
  const auto validate = RunHbirdArgs({"validate", sweep.string()});
  EXPECT_EQ(validate.exit_code, 1) << validate.output;
  EXPECT_THAT(validate.output, HasSubstr("mass_scael")) << validate.output;
  const fs::path count = WriteScenario(
      "count",
      "sweep:\n  grid:\n    perturbation.mass_scale: {logspace: [0.5, 2, "
      "-3]}\n",
      "count.yaml");
  EXPECT_EQ(RunHbirdArgs({"validate", count.string()}).exit_code, 1);
  const fs::path format = WriteScenario(
      "format",
      "sweep:\n  grid:\n    perturbation.inertia_scale: {linspace: [0.5, 2, "
      "2], format: \"[{}, {}]\"}\n",
      "format.yaml");
  EXPECT_EQ(RunHbirdArgs({"validate", format.string()}).exit_code, 1);

  const fs::path good = WriteScenario(
      "good_sweep",
      "sweep:\n  grid:\n    perturbation.mass_scale: [0.9, 1.1]\n",
      "good.yaml");
  const auto ok = RunHbirdArgs({"validate", good.string()});
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_THAT(ok.output, HasSubstr("sweep of 2 cases")) << ok.output;
  const auto run = RunHbirdArgs(
      {"run", good.string(), "-q", "--out", (root_ / "r").string()});
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_THAT(run.output, HasSubstr("hbird sweep")) << run.output;
  EXPECT_FALSE(fs::exists(root_ / "r"));
}

TEST_F(OutputSafetyTest, SizesThatWouldOverflowOrExhaustMemoryAreRefused) {
  const fs::path scenario = WriteScenario("sizes", "");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"timing.trial_length_s=3e7", "timing.trial_length_s"},
      {"timing.trial_length_s=2e7", "timing.trial_length_s"},
      {"plant.timestep_s=1e-300", "plant.timestep_s"},
      {"timing.trial_length_s=100", "Riccati"},  // N = 10,000, dense solver
  };
  for (const auto& [set, expected] : cases) {
    for (const char* command : {"validate", "run"}) {
      std::vector<std::string> args = {command, scenario.string(), "--set",
                                       set};
      if (std::string(command) == "run") {
        args.insert(args.end(), {"-q", "--out", (root_ / "n").string()});
      }
      const auto result = RunHbirdArgs(args);
      EXPECT_EQ(result.exit_code, 1) << set << ": " << result.output;
      EXPECT_THAT(result.output, HasSubstr(expected))
          << set << ": " << result.output;
      EXPECT_EQ(std::count(result.output.begin(), result.output.end(), '\n'), 1)
          << result.output;
    }
  }
  EXPECT_FALSE(fs::exists(root_ / "n/summary.json"));
}

}  // namespace
}  // namespace hbird
